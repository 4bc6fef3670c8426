#include "voxel/cylinder_sdf.hpp"

#include "voxel/chord_search.hpp"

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

void CylinderSdf::evaluate_batch(const core::Mat3& rotation, const core::Vec3& origin_local, std::size_t count,
                                 const float* dx, const float* dy, const float* dz, TableBatch& out) const {
  out.resize(count);
  const SingleMap map(rotation, origin_local);
  distance_loop(fast_, map.rotation, map.origin, count, dx, dy, dz, out.x.data(), out.y.data(), out.z.data(),
                out.phi.data(), out.gx.data(), out.gy.data(), out.gz.data(), out.segment.data());
}

namespace {

// The rounds of the chord search (chord_search.hpp) unrolled inside the loop over chords, the
// table's distance inlined, so that GCC vectorises it like distance_loop.
__attribute__((target_clones("avx512f", "avx2", "default")))
void search_chord_loop(const TableSection<float>& section, float floor, float tolerance, std::size_t count,
                       const float* __restrict ax, const float* __restrict ay, const float* __restrict az,
                       const float* __restrict dx, const float* __restrict dy, const float* __restrict dz,
                       const float* __restrict flo, const float* __restrict glo,
                       const float* __restrict fhi, const float* __restrict ghi, const float* __restrict stop,
                       float* __restrict best_phi, float* __restrict best_s, float* __restrict best_gx,
                       float* __restrict best_gy, float* __restrict best_gz, int* __restrict best_where,
                       int* __restrict best_segment, int* __restrict state, int* __restrict evaluations) {
  const TableSection<float> local = section;  // a local: its reads are safe to hoist
  for (std::size_t n = 0; n < count; ++n) {
    ChordLane lane = start_chord(flo[n], glo[n], fhi[n], ghi[n]);
#pragma GCC unroll 6
    for (int round = 0; round < chord_search_rounds; ++round) {
      float s;
      const int go = next_point(lane, stop[n], floor, tolerance, s);
      float phi, gx, gy, gz;
      int segment;
      table_distance(local, ax[n] + s * dx[n], ay[n] + s * dy[n], az[n] + s * dz[n], phi, gx, gy, gz, segment);
      take_point(lane, go, s, phi, gx, gy, gz, segment, gx * dx[n] + gy * dy[n] + gz * dz[n], stop[n]);
    }
    best_phi[n] = lane.best;
    best_s[n] = lane.best_s;
    best_gx[n] = lane.best_gx;
    best_gy[n] = lane.best_gy;
    best_gz[n] = lane.best_gz;
    best_where[n] = lane.where;
    best_segment[n] = lane.segment;
    state[n] = lane.state;
    evaluations[n] = lane.evaluated;
  }
}

}  // namespace

void CylinderSdf::search_chords(float floor, float tolerance, ChordSearch& c) const {
  search_chord_loop(fast_, floor, tolerance, c.lanes.size(), c.ax.data(), c.ay.data(), c.az.data(), c.dx.data(),
                    c.dy.data(), c.dz.data(), c.flo.data(), c.glo.data(), c.fhi.data(), c.ghi.data(), c.stop.data(),
                    c.phi.data(), c.s.data(), c.gx.data(), c.gy.data(), c.gz.data(), c.where.data(),
                    c.segment.data(), c.state.data(), c.evaluations.data());
}

}  // namespace bitsim::voxel
