#include "voxel/part_surface.hpp"

#include <algorithm>
#include <array>
#include <cmath>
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
  // bounding sphere about the mean of the samples it holds.
  using Key = std::array<int, 6>;  // block cell, sub-block cell
  const auto key_of = [&](const core::Vec3& p) {
    Key key{};
    for (int axis = 0; axis < 3; ++axis) {
      const int sub = static_cast<int>(std::floor(p[axis] / sub_block_mm));
      key[axis] = sub >= 0 ? sub / per_side : -((-sub - 1) / per_side) - 1;  // floor division
      key[axis + 3] = sub;
    }
    return key;
  };
  std::vector<std::pair<Key, std::uint32_t>> order(samples.size());
  for (std::uint32_t i = 0; i < samples.size(); ++i) order[i] = {key_of(samples[i].point), i};
  std::sort(order.begin(), order.end());

  PartSurface surface;
  surface.spacing_mm = spacing_mm;
  surface.samples.reserve(samples.size());
  for (std::size_t first = 0; first < order.size();) {
    std::size_t last = first;
    while (last < order.size() && order[last].first == order[first].first) ++last;
    const bool new_block = first == 0 || !std::equal(order[first].first.begin(), order[first].first.begin() + 3,
                                                     order[first - 1].first.begin());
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
