#include "core/mesh/radial_bottom.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace bitsim::core {
namespace {

constexpr double unreached = std::numeric_limits<double>::infinity();

}  // namespace

RadialBottom::RadialBottom(double bin_mm, double reach_mm)
    : bin_(bin_mm), lowest_(std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(reach_mm / bin_mm))), unreached) {}

void RadialBottom::lower(double x, double y, double z) {
  const auto k = std::min(lowest_.size() - 1, static_cast<std::size_t>(std::sqrt(x * x + y * y) / bin_));
  lowest_[k] = std::min(lowest_[k], z);
}

void RadialBottom::add_triangle(const Vec3& a, const Vec3& b, const Vec3& c) {
  // z is linear over a triangle, so over the triangle's part in an annulus it is least on that
  // part's boundary: along the triangle's edges (sampled one bin apart, vertices included) or
  // on a circle, where the least point of the whole circle is the one down the triangle's
  // horizontal gradient (taken at each bin's centre radius, when it falls inside the triangle).
  double r_min = 1e300, r_max = 0;
  for_each_edge_point(a, b, c, bin_, [&](const Vec3& p) {
    lower(p.x(), p.y(), p.z());
    const double r = std::sqrt(p.x() * p.x() + p.y() * p.y());
    r_min = std::min(r_min, r);
    r_max = std::max(r_max, r);
  });
  const Vec3 normal = (b - a).cross(c - a);
  const Vec2 gradient(-normal.x() / normal.z(), -normal.y() / normal.z());  // of z over (x, y)
  if (!(std::abs(normal.z()) > 1e-9 * normal.norm()) || gradient.norm() <= 0) return;  // upright or level: edges suffice
  const Vec2 down = -gradient.normalized();
  const double area2 = (b.x() - a.x()) * (c.y() - a.y()) - (c.x() - a.x()) * (b.y() - a.y());
  const std::size_t bins = lowest_.size();
  for (auto k = static_cast<std::size_t>(r_min / bin_); k < bins && (k + 0.5) * bin_ <= r_max; ++k) {
    const double r = (k + 0.5) * bin_;
    const Vec2 p = r * down;
    // Barycentric coordinates of p in the triangle's projection.
    const double u = ((b.x() - p.x()) * (c.y() - p.y()) - (c.x() - p.x()) * (b.y() - p.y())) / area2;
    const double v = ((c.x() - p.x()) * (a.y() - p.y()) - (a.x() - p.x()) * (c.y() - p.y())) / area2;
    if (u < 0 || v < 0 || u + v > 1) continue;
    lower(p.x(), p.y(), u * a.z() + v * b.z() + (1 - u - v) * c.z());
  }
}

void RadialBottom::add_mesh(const TriangleMesh& mesh) {
  for (const auto& t : mesh.triangles) add_triangle(mesh.vertices[t[0]], mesh.vertices[t[1]], mesh.vertices[t[2]]);
}

void RadialBottom::add_segment(const Vec2& a, const Vec2& b) {
  // Within an annulus the segment's piece is straight, so its lowest point is one of the
  // piece's ends: where the segment enters or leaves the annulus, or one of its own ends.
  const Vec2& lo = a.x() <= b.x() ? a : b;
  const Vec2& hi = a.x() <= b.x() ? b : a;
  const auto z_at = [&](double r) {
    return hi.x() > lo.x() ? lo.y() + (hi.y() - lo.y()) * (r - lo.x()) / (hi.x() - lo.x()) : std::min(lo.y(), hi.y());
  };
  const std::size_t last = lowest_.size() - 1;
  const auto k0 = std::min(last, static_cast<std::size_t>(std::max(0.0, lo.x()) / bin_));
  const auto k1 = std::min(last, static_cast<std::size_t>(std::max(0.0, hi.x()) / bin_));
  for (std::size_t k = k0; k <= k1; ++k) {
    const double r0 = std::max(lo.x(), k * bin_);
    const double r1 = k == last ? hi.x() : std::min(hi.x(), (k + 1) * bin_);
    lowest_[k] = std::min({lowest_[k], z_at(r0), z_at(r1)});
  }
}

double RadialBottom::lowest_z(double r_mm) const {
  if (!(r_mm >= 0)) return unreached;
  const auto k = static_cast<std::size_t>(r_mm / bin_);
  return k < lowest_.size() ? lowest_[k] : unreached;
}

}  // namespace bitsim::core
