#include "voxel/part_surface.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <utility>

namespace bitsim::voxel {
namespace {

// Places points on triangle (a, b, c) on rows parallel to its longest edge, `spacing` apart
// both ways, each carrying the area of its share of its row, so the weights sum to the
// triangle's area exactly. Rows rather than a subdivision keep long slivers (cylinder-side
// facets) at about one point per spacing squared.
void sample_triangle(const core::Vec3& a, const core::Vec3& b, const core::Vec3& c, double spacing,
                     const core::Vec3& normal, std::vector<SurfaceSample>& out) {
  // Base p0 -> p1 the longest edge, apex p2.
  core::Vec3 p0 = a, p1 = b, p2 = c;
  const double ab = (b - a).squaredNorm(), bc = (c - b).squaredNorm(), ca = (a - c).squaredNorm();
  if (bc >= ab && bc >= ca) { p0 = b; p1 = c; p2 = a; }
  else if (ca >= ab && ca >= bc) { p0 = c; p1 = a; p2 = b; }
  const core::Vec3 base = p1 - p0;
  const double length = base.norm();
  const double area = 0.5 * base.cross(p2 - p0).norm();
  if (length <= 0 || area <= 0) return;
  const double height = 2 * area / length;
  const int rows = std::max(1, static_cast<int>(std::ceil(height / spacing)));
  for (int j = 0; j < rows; ++j) {
    // Row between heights v0 and v1 (fractions of the height): the chord at fraction v runs
    // from p0 + v (p2 - p0) to p1 + v (p2 - p1), of length (1 - v) * length.
    const double v0 = double(j) / rows, v1 = double(j + 1) / rows, v = 0.5 * (v0 + v1);
    const double row_area = area * ((1 - v0) * (1 - v0) - (1 - v1) * (1 - v1));
    const core::Vec3 from = p0 + v * (p2 - p0), to = p1 + v * (p2 - p1);
    const int count = std::max(1, static_cast<int>(std::ceil((1 - v) * length / spacing)));
    for (int i = 0; i < count; ++i) {
      const double u = (i + 0.5) / count;
      out.push_back({from + u * (to - from), normal, row_area / count});
    }
  }
}

}  // namespace

PartSurface make_part_surface(const core::TriangleMesh& mesh_b, double spacing_mm, double sub_block_mm,
                              int per_side) {
  std::vector<SurfaceSample> samples;
  for (std::size_t t = 0; t < mesh_b.triangles.size(); ++t) {
    const core::Vec3 n = core::triangle_normal(mesh_b, t);
    if (n.norm() <= 0) continue;  // degenerate: no area to carry
    const auto& tri = mesh_b.triangles[t];
    sample_triangle(mesh_b.vertices[tri[0]], mesh_b.vertices[tri[1]], mesh_b.vertices[tri[2]], spacing_mm,
                    n.normalized(), samples);
  }

  // Order the samples by block cell and sub-block cell, then give each sub-block and block its
  // bounding sphere about the mean of the samples it holds. The order is that of one integer
  // key: the block's index in the part's box of blocks, then the sub-block's within the block.
  const auto floor_div = [](int a, int b) { return a >= 0 ? a / b : -((-a - 1) / b) - 1; };
  std::vector<std::array<int, 3>> subs(samples.size());
  std::array<int, 3> lo{{std::numeric_limits<int>::max(), std::numeric_limits<int>::max(),
                         std::numeric_limits<int>::max()}};
  std::array<int, 3> hi{{std::numeric_limits<int>::min(), std::numeric_limits<int>::min(),
                         std::numeric_limits<int>::min()}};
  for (std::size_t i = 0; i < samples.size(); ++i)
    for (int axis = 0; axis < 3; ++axis) {
      subs[i][axis] = static_cast<int>(std::floor(samples[i].point[axis] / sub_block_mm));
      const int block = floor_div(subs[i][axis], per_side);
      lo[axis] = std::min(lo[axis], block);
      hi[axis] = std::max(hi[axis], block);
    }
  const std::uint64_t per_block = static_cast<std::uint64_t>(per_side) * per_side * per_side;
  const auto key_of = [&](const std::array<int, 3>& sub) {
    std::uint64_t block = 0, within = 0;
    for (int axis = 0; axis < 3; ++axis) {
      const int b = floor_div(sub[axis], per_side);
      block = block * static_cast<std::uint64_t>(hi[axis] - lo[axis] + 1) + static_cast<std::uint64_t>(b - lo[axis]);
      within = within * per_side + static_cast<std::uint64_t>(sub[axis] - b * per_side);
    }
    return block * per_block + within;
  };
  std::vector<std::pair<std::uint64_t, std::uint32_t>> order(samples.size());
  for (std::uint32_t i = 0; i < samples.size(); ++i) order[i] = {key_of(subs[i]), i};
  std::sort(order.begin(), order.end());

  PartSurface surface;
  surface.spacing_mm = spacing_mm;
  surface.samples.reserve(samples.size());
  for (std::size_t first = 0; first < order.size();) {
    std::size_t last = first;
    while (last < order.size() && order[last].first == order[first].first) ++last;
    const bool new_block = first == 0 || order[first].first / per_block != order[first - 1].first / per_block;
    if (new_block) {
      const auto at = static_cast<std::uint32_t>(surface.sub_blocks.size());
      surface.blocks.push_back({core::Vec3::Zero(), 0, at, at});
    }
    SampleBlock sub;
    sub.begin = static_cast<std::uint32_t>(surface.samples.size());
    for (std::size_t k = first; k < last; ++k) surface.samples.push_back(samples[order[k].second]);
    sub.end = static_cast<std::uint32_t>(surface.samples.size());
    surface.sub_blocks.push_back(sub);
    ++surface.blocks.back().end;
    first = last;
  }
  const auto bound = [&](SampleBlock& group, std::uint32_t begin, std::uint32_t end) {
    core::Vec3 sum = core::Vec3::Zero();
    for (std::uint32_t i = begin; i < end; ++i) sum += surface.samples[i].point;
    group.centre = sum / static_cast<double>(end - begin);
    for (std::uint32_t i = begin; i < end; ++i)
      group.radius_mm = std::max(group.radius_mm, (surface.samples[i].point - group.centre).norm());
  };
  for (SampleBlock& sub : surface.sub_blocks) bound(sub, sub.begin, sub.end);
  for (SampleBlock& block : surface.blocks)
    bound(block, surface.sub_blocks[block.begin].begin, surface.sub_blocks[block.end - 1].end);
  return surface;
}

}  // namespace bitsim::voxel
