#include "voxel/part_surface.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <utility>

namespace bitsim::voxel {
namespace {

// The part of convex `polygon` [0, n) (in a plane holding `keep` and `other`) no farther from
// `keep` than from `other`; returns its corner count, at most one more than before. Should
// rounding ever make it more than the outline holds, the polygon is left as it was: a larger
// region only makes the near-miss test more careful.
int clip_nearer(Outline& polygon, int n, const core::Vec3& keep, const core::Vec3& other) {
  const core::Vec3 normal = other - keep, middle = 0.5 * (keep + other);
  Outline out;
  int m = 0;
  for (int k = 0; k < n; ++k) {
    const core::Vec3& p = polygon[k];
    const core::Vec3& q = polygon[(k + 1) % n];
    const double sp = (p - middle).dot(normal), sq = (q - middle).dot(normal);
    const bool p_kept = sp <= 0, q_kept = sq <= 0;
    if (m + (p_kept ? 1 : 0) + (p_kept != q_kept ? 1 : 0) > static_cast<int>(out.size())) return n;
    if (p_kept) out[m++] = p;
    if (p_kept != q_kept) out[m++] = p + (sp / (sp - sq)) * (q - p);  // one side <= 0 < the other: sp != sq
  }
  polygon = out;
  return m;
}

// The sample points of triangle (a, b, c): on rows parallel to its longest edge, `spacing`
// apart both ways.
class TriangleRows {
public:
  TriangleRows(const core::Vec3& a, const core::Vec3& b, const core::Vec3& c, double spacing) : spacing_(spacing) {
    // Base p0 -> p1 the longest edge, apex p2.
    p0_ = a, p1_ = b, p2_ = c;
    const double ab = (b - a).squaredNorm(), bc = (c - b).squaredNorm(), ca = (a - c).squaredNorm();
    if (bc >= ab && bc >= ca) { p0_ = b; p1_ = c; p2_ = a; }
    else if (ca >= ab && ca >= bc) { p0_ = c; p1_ = a; p2_ = b; }
    const core::Vec3 base = p1_ - p0_;
    length_ = base.norm();
    area_ = 0.5 * base.cross(p2_ - p0_).norm();
    if (length_ <= 0 || area_ <= 0) return;
    rows_ = std::max(1, static_cast<int>(std::ceil(2 * area_ / length_ / spacing)));
  }

  std::size_t count() const {
    std::size_t n = 0;
    for (int j = 0; j < rows_; ++j) n += row_count(j);
    return n;
  }

  // Each point carries the area of its share of its row (its cell), so the weights sum to the
  // triangle's area exactly. Rows rather than a subdivision keep long slivers (cylinder-side
  // facets) at about one point per spacing squared.
  template <class Emit>
  void emit(const Emit& point) const {
    for (int j = 0; j < rows_; ++j) {
      const double v0 = double(j) / rows_, v1 = double(j + 1) / rows_, v = middle(j);
      const double row_area = area_ * ((1 - v0) * (1 - v0) - (1 - v1) * (1 - v1));
      const int count = row_count(j);
      for (int i = 0; i < count; ++i) point(at((i + 0.5) / count, v), row_area / count);
    }
  }

  // The part of the triangle nearer the sample at `point` than its neighbours on its row and the
  // rows either side (three each), as a convex polygon; returns its corner count. It holds the
  // part nearer the sample than any other sample of the triangle, so the regions of the
  // triangle's samples cover it.
  int nearest_region(const core::Vec3& point, Outline& corners) const {
    // point - p0 = a (p1 - p0) + b (p2 - p0): the sample is at fraction a / (1 - b) of the chord
    // at fraction b, the middle of its share of its row both ways.
    const core::Vec3 e1 = p1_ - p0_, e2 = p2_ - p0_, d = point - p0_;
    const double e11 = e1.dot(e1), e12 = e1.dot(e2), e22 = e2.dot(e2), d1 = d.dot(e1), d2 = d.dot(e2);
    const double det = e11 * e22 - e12 * e12;
    const double a = (d1 * e22 - d2 * e12) / det, b = (d2 * e11 - d1 * e12) / det;
    const int j = std::clamp(static_cast<int>(std::floor(b * rows_)), 0, rows_ - 1);
    const double t = a / (1 - b);
    int n = 3;
    corners[0] = p0_, corners[1] = p1_, corners[2] = p2_;
    for (int row = std::max(0, j - 1); row <= std::min(rows_ - 1, j + 1); ++row) {
      const int count = row_count(row);
      const int nearest = std::clamp(static_cast<int>(std::floor(t * count)), 0, count - 1);
      for (int k = std::max(0, nearest - 1); k <= std::min(count - 1, nearest + 1); ++k) {
        const core::Vec3 other = at((k + 0.5) / count, middle(row));
        if ((other - point).squaredNorm() < 1e-18) continue;  // the sample itself
        n = clip_nearer(corners, n, point, other);
      }
    }
    return n;
  }

private:
  // The point at fraction t of the chord at fraction v, which runs from p0 + v (p2 - p0) to
  // p1 + v (p2 - p1).
  core::Vec3 at(double t, double v) const {
    const core::Vec3 from = p0_ + v * (p2_ - p0_), to = p1_ + v * (p2_ - p1_);
    return from + t * (to - from);
  }
  double middle(int j) const { return 0.5 * (double(j) / rows_ + double(j + 1) / rows_); }
  int row_count(int j) const {
    const double v = middle(j);  // the chord there is (1 - v) * length long
    return std::max(1, static_cast<int>(std::ceil((1 - v) * length_ / spacing_)));
  }

  core::Vec3 p0_, p1_, p2_;
  double spacing_, length_ = 0, area_ = 0;
  int rows_ = 0;  ///< 0: a degenerate triangle, no points
};

int floor_div(int a, int b) { return a >= 0 ? a / b : -((-a - 1) / b) - 1; }

}  // namespace

PartSurface make_part_surface(const core::TriangleMesh& mesh_b, double spacing_mm, double sub_block_mm,
                              int per_side) {
  // Counted first, so that each array is allocated once at its size (the body of a bit has
  // hundreds of thousands of samples).
  std::vector<TriangleRows> rows;
  std::vector<core::Vec3> normals;
  std::vector<std::uint32_t> facets;
  rows.reserve(mesh_b.triangles.size());
  normals.reserve(mesh_b.triangles.size());
  facets.reserve(mesh_b.triangles.size());
  std::size_t total = 0;
  for (std::size_t t = 0; t < mesh_b.triangles.size(); ++t) {
    const core::Vec3 n = core::triangle_normal(mesh_b, t);
    if (n.norm() <= 0) continue;  // degenerate: no area to carry
    const auto& tri = mesh_b.triangles[t];
    rows.emplace_back(mesh_b.vertices[tri[0]], mesh_b.vertices[tri[1]], mesh_b.vertices[tri[2]], spacing_mm);
    normals.push_back(n.normalized());
    facets.push_back(static_cast<std::uint32_t>(t));
    total += rows.back().count();
  }
  PartSurface surface;
  surface.spacing_mm = spacing_mm;
  surface.triangles.reserve(mesh_b.triangles.size());
  for (const auto& tri : mesh_b.triangles)
    surface.triangles.push_back({mesh_b.vertices[tri[0]], mesh_b.vertices[tri[1]], mesh_b.vertices[tri[2]]});
  if (total == 0) return surface;

  // Samples are ordered by block cell and sub-block cell: one integer key, the block's index in
  // the box of blocks the mesh spans, then the sub-block's within the block.
  std::array<int, 3> lo{}, hi{};
  for (int axis = 0; axis < 3; ++axis) {
    double min = std::numeric_limits<double>::max(), max = std::numeric_limits<double>::lowest();
    for (const core::Vec3& v : mesh_b.vertices) {
      min = std::min(min, v[axis]);
      max = std::max(max, v[axis]);
    }
    lo[axis] = floor_div(static_cast<int>(std::floor(min / sub_block_mm)), per_side);
    hi[axis] = floor_div(static_cast<int>(std::floor(max / sub_block_mm)), per_side);
  }
  const std::uint64_t per_block = static_cast<std::uint64_t>(per_side) * per_side * per_side;
  const auto key_of = [&](const core::Vec3& point) {
    std::uint64_t block = 0, within = 0;
    for (int axis = 0; axis < 3; ++axis) {
      // Clamped: a point rounded a hair past the mesh's box stays in its outermost block.
      const int sub = static_cast<int>(std::floor(point[axis] / sub_block_mm));
      const int b = std::clamp(floor_div(sub, per_side), lo[axis], hi[axis]);
      block = block * static_cast<std::uint64_t>(hi[axis] - lo[axis] + 1) + static_cast<std::uint64_t>(b - lo[axis]);
      within = within * per_side + static_cast<std::uint64_t>(std::clamp(sub - b * per_side, 0, per_side - 1));
    }
    return block * per_block + within;
  };

  // The keys first, then the samples made again straight into their places in key order: the
  // samples are not held twice.
  std::vector<std::pair<std::uint64_t, std::uint32_t>> order;
  order.reserve(total);
  for (const TriangleRows& triangle : rows)
    triangle.emit([&](const core::Vec3& point, double) {
      order.emplace_back(key_of(point), static_cast<std::uint32_t>(order.size()));
    });
  std::sort(order.begin(), order.end());
  std::vector<std::uint32_t> place(total);
  for (std::size_t k = 0; k < total; ++k) place[order[k].second] = static_cast<std::uint32_t>(k);
  surface.samples.resize(total);
  std::size_t made = 0;
  for (std::size_t t = 0; t < rows.size(); ++t)
    rows[t].emit([&](const core::Vec3& point, double area) { surface.samples[place[made++]] = {point, normals[t], area, facets[t]}; });

  // Sub-blocks are the runs of equal keys, blocks the runs of equal block parts; each gets its
  // bounding sphere about the mean of the samples it holds.
  for (std::size_t first = 0; first < total;) {
    std::size_t last = first;
    while (last < total && order[last].first == order[first].first) ++last;
    const bool new_block = first == 0 || order[first].first / per_block != order[first - 1].first / per_block;
    if (new_block) {
      const auto at = static_cast<std::uint32_t>(surface.sub_blocks.size());
      surface.blocks.push_back({core::Vec3::Zero(), 0, core::Vec3::Zero(), at, at});
    }
    surface.sub_blocks.push_back(
        {core::Vec3::Zero(), 0, core::Vec3::Zero(), static_cast<std::uint32_t>(first), static_cast<std::uint32_t>(last)});
    ++surface.blocks.back().end;
    first = last;
  }
  const auto bound = [&](SampleBlock& group, std::uint32_t begin, std::uint32_t end) {
    core::Vec3 sum = core::Vec3::Zero();
    for (std::uint32_t i = begin; i < end; ++i) sum += surface.samples[i].point;
    group.centre = sum / static_cast<double>(end - begin);
    for (std::uint32_t i = begin; i < end; ++i) {
      const core::Vec3 offset = surface.samples[i].point - group.centre;
      group.radius_mm = std::max(group.radius_mm, offset.norm());
      group.half_extent_mm = group.half_extent_mm.cwiseMax(offset.cwiseAbs());
    }
  };
  for (SampleBlock& sub : surface.sub_blocks) bound(sub, sub.begin, sub.end);
  for (SampleBlock& block : surface.blocks)
    bound(block, surface.sub_blocks[block.begin].begin, surface.sub_blocks[block.end - 1].end);
  return surface;
}

int nearest_region(const PartSurface& surface, const SurfaceSample& sample, Outline& corners) {
  const std::array<core::Vec3, 3>& t = surface.triangles[sample.facet];
  return TriangleRows(t[0], t[1], t[2], surface.spacing_mm).nearest_region(sample.point, corners);
}

}  // namespace bitsim::voxel
