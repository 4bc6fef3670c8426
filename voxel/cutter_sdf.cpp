#include "voxel/cutter_sdf.hpp"

namespace bitsim::voxel {

namespace {

// Three builds of one loop, picked at load time by the CPU: AVX-512 does sixteen points per
// instruction, AVX2 eight, the baseline (SSE2) four. All run the same IEEE operations in the
// same order, so they give the same bits. This file is compiled with -fno-trapping-math (see
// voxel/CMakeLists.txt): without it GCC keeps the selects of table_distance as branches and
// does not vectorise. Every array a restrict parameter: GCC proves no aliasing only so.
__attribute__((target_clones("avx512f", "avx2", "default")))
void distance_loop(const TableSection<float>& section, const float (&rotation)[9], const float (&origin)[3],
                   std::size_t count, const float* __restrict dx, const float* __restrict dy,
                   const float* __restrict dz, float* __restrict lx, float* __restrict ly, float* __restrict lz,
                   float* __restrict phi, float* __restrict gx, float* __restrict gy, float* __restrict gz,
                   int* __restrict segment) {
  const float r00 = rotation[0], r01 = rotation[1], r02 = rotation[2];
  const float r10 = rotation[3], r11 = rotation[4], r12 = rotation[5];
  const float r20 = rotation[6], r21 = rotation[7], r22 = rotation[8];
  const float o0 = origin[0], o1 = origin[1], o2 = origin[2];
  // A local copy: GCC treats reads of a local as safe to hoist, reads through a reference not.
  const TableSection<float> local = section;
  for (std::size_t n = 0; n < count; ++n) {
    const float px = r00 * dx[n] + r01 * dy[n] + r02 * dz[n] + o0;
    const float py = r10 * dx[n] + r11 * dy[n] + r12 * dz[n] + o1;
    const float pz = r20 * dx[n] + r21 * dy[n] + r22 * dz[n] + o2;
    lx[n] = px;
    ly[n] = py;
    lz[n] = pz;
    table_distance(local, px, py, pz, phi[n], gx[n], gy[n], gz[n], segment[n]);
  }
}

}  // namespace

void CutterSdf::evaluate_batch(const core::Mat3& rotation, const core::Vec3& origin_local, std::size_t count,
                               const float* dx, const float* dy, const float* dz, TableBatch& out) const {
  out.resize(count);
  float r[9], o[3];
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) r[3 * i + j] = static_cast<float>(rotation(i, j));
    o[i] = static_cast<float>(origin_local[i]);
  }
  distance_loop(fast_, r, o, count, dx, dy, dz, out.x.data(), out.y.data(), out.z.data(), out.phi.data(),
                out.gx.data(), out.gy.data(), out.gz.data(), out.segment.data());
}

}  // namespace bitsim::voxel
