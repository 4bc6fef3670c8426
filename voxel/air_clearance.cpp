#include "voxel/air_clearance.hpp"

#include <algorithm>
#include <cmath>

#include "voxel/rock_cells.hpp"

namespace bitsim::voxel {
namespace {

constexpr int cell_voxels = static_cast<int>(Leaf::DIM);
constexpr int log2_cell = static_cast<int>(Leaf::LOG2DIM);
constexpr int margin_cells = 4;
constexpr double max_cells = 16e6;  // 128 MB of squared distances while building, 64 MB kept
constexpr double unreached = 1e12;  // squared cell distance standing for "no rock": above any real one

// Exact squared Euclidean distance transform of one line of samples, in place: f[q] becomes
// min over p of (q - p)^2 + f[p]. The lower envelope of parabolas of Felzenszwalb and
// Huttenlocher, "Distance Transforms of Sampled Functions" (Theory of Computing 8, 2012).
void distance_transform_line(std::vector<double>& f, std::vector<int>& v, std::vector<double>& z,
                             std::vector<double>& out) {
  const int n = static_cast<int>(f.size());
  v.assign(n, 0);
  z.assign(n + 1, 0.0);
  out.resize(n);
  int k = 0;
  z[0] = -1e300;
  z[1] = 1e300;
  const auto meet = [&](int q, int p) { return ((f[q] + double(q) * q) - (f[p] + double(p) * p)) / (2.0 * (q - p)); };
  for (int q = 1; q < n; ++q) {
    double s = meet(q, v[k]);
    while (s <= z[k]) s = meet(q, v[--k]);
    ++k;
    v[k] = q;
    z[k] = s;
    z[k + 1] = 1e300;
  }
  k = 0;
  for (int q = 0; q < n; ++q) {
    while (z[k + 1] < q) ++k;
    out[q] = double(q - v[k]) * (q - v[k]) + f[v[k]];
  }
  f.swap(out);
}

}  // namespace

AirClearance::AirClearance(const Grid& rock, const VoxelFrame& frame)
    : cell_mm_(cell_voxels * frame.h),
      // The rock's interpolated distance can be <= 0 only within a voxel of a voxel that holds
      // rock, so a cell's rock lies in a cube of cell_voxels + 1 voxels a side about its centre.
      reach_mm_(0.5 * std::sqrt(3.0) * (cell_voxels + 1) * frame.h), h_(frame.h) {
  const RockCells rock_at = rock_cells(rock);
  if (rock_at.box.empty()) {
    no_rock_ = true;
    return;
  }
  openvdb::CoordBBox box = rock_at.box;
  // Every rock point lies in the box of the rock's cells, grown by the voxel of reach.
  for (int axis = 0; axis < 3; ++axis) {
    rock_lo_[axis] = (box.min()[axis] * cell_voxels - 1) * h_;
    rock_hi_[axis] = ((box.max()[axis] + 1) * cell_voxels) * h_;
  }
  // A margin of cells: the rock's reach beyond its cells stays inside the table's box, and
  // points near the rock get the table's bound rather than the looser one from the box.
  box.expand(margin_cells);
  // A rock so large that the table would take hundreds of MB gets none: the default bounds
  // nothing, which is always right, only slower.
  if (static_cast<double>(box.dim().x()) * box.dim().y() * box.dim().z() > max_cells) return;
  lo_ = box.min();
  dims_ = box.dim();
  inverse_h_ = 1.0 / h_;
  for (int axis = 0; axis < 3; ++axis) {
    table_lo_[axis] = (lo_[axis] * cell_voxels - 0.5) * h_;
    table_hi_[axis] = ((lo_[axis] + dims_[axis]) * cell_voxels - 0.5) * h_;
  }
  const std::size_t nx = dims_.x(), ny = dims_.y(), nz = dims_.z();
  const auto index = [&](std::size_t x, std::size_t y, std::size_t z) { return (x * ny + y) * nz + z; };
  std::vector<double> squared(nx * ny * nz, unreached);
  const auto mark = [&](const Coord& c) { squared[index(c.x() - lo_.x(), c.y() - lo_.y(), c.z() - lo_.z())] = 0; };
  for (const Coord& c : rock_at.leaves) mark(c);
  for (const openvdb::CoordBBox& t : rock_at.rock_tiles) {
    const openvdb::CoordBBox tile_cells(leaf_cell(t.min()), leaf_cell(t.max()));
    for (auto c = tile_cells.begin(); c; ++c) mark(*c);
  }

  // Separable: one pass of line transforms along each axis.
  std::vector<double> line, out, z_buffer;
  std::vector<int> v_buffer;
  const auto pass = [&](std::size_t n, std::size_t outer_a, std::size_t outer_b, auto at) {
    line.resize(n);
    for (std::size_t a = 0; a < outer_a; ++a)
      for (std::size_t b = 0; b < outer_b; ++b) {
        for (std::size_t q = 0; q < n; ++q) line[q] = squared[at(a, b, q)];
        distance_transform_line(line, v_buffer, z_buffer, out);
        for (std::size_t q = 0; q < n; ++q) squared[at(a, b, q)] = line[q];
      }
  };
  pass(nz, nx, ny, [&](std::size_t x, std::size_t y, std::size_t q) { return index(x, y, q); });
  pass(ny, nx, nz, [&](std::size_t x, std::size_t z, std::size_t q) { return index(x, q, z); });
  pass(nx, ny, nz, [&](std::size_t y, std::size_t z, std::size_t q) { return index(q, y, z); });
  distance_.resize(squared.size());
  for (std::size_t i = 0; i < squared.size(); ++i) distance_[i] = static_cast<float>(std::sqrt(squared[i]));
}

double AirClearance::operator()(const core::Vec3& world) const {
  if (no_rock_) return 1e300;
  if (distance_.empty()) return 0.0;  // default-constructed
  // Outside the table's box, the nearest point q of the box: every rock point r lies in the
  // box, so |p - r|^2 >= |p - q|^2 + |q - r|^2.
  const core::Vec3 q = world.cwiseMax(table_lo_).cwiseMin(table_hi_);
  const double outside2 = (world - q).squaredNorm();
  // q's cell, the distance to the nearest rock cell's centre from there, less q's offset from its
  // cell centre and the reach of that cell's rock.
  Coord c;
  for (int axis = 0; axis < 3; ++axis) {
    const int voxel = static_cast<int>(std::floor(q[axis] * inverse_h_ + 0.5));
    c[axis] = std::clamp(voxel >> log2_cell, lo_[axis], lo_[axis] + dims_[axis] - 1);
  }
  const core::Vec3 centre = (core::Vec3(c.x(), c.y(), c.z()) * cell_voxels +
                             core::Vec3::Constant(0.5 * (cell_voxels - 1))) * h_;
  const std::size_t i = (std::size_t(c.x() - lo_.x()) * dims_.y() + std::size_t(c.y() - lo_.y())) * dims_.z() +
                        std::size_t(c.z() - lo_.z());
  const double inside = std::max(0.0, distance_[i] * cell_mm_ - (q - centre).norm() - reach_mm_);
  const double off_rock_box2 =
      (rock_lo_ - world).cwiseMax(world - rock_hi_).cwiseMax(core::Vec3::Zero()).squaredNorm();
  return std::sqrt(std::max(outside2 + inside * inside, off_rock_box2));
}

}  // namespace bitsim::voxel
