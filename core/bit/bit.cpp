#include "core/bit/bit.hpp"

#include <algorithm>
#include <cmath>

namespace bitsim::core {
namespace {

struct RoleName {
  PartRole role;
  const char* name;
};
constexpr RoleName role_names[] = {
    {PartRole::cutter, "cutter"}, {PartRole::substrate, "substrate"}, {PartRole::blade, "blade"},
    {PartRole::gauge, "gauge"},   {PartRole::body, "body"},
};

using Point2 = Eigen::Vector2d;

double cross2(const Point2& a, const Point2& b) { return a.x() * b.y() - a.y() * b.x(); }

// Distance from the origin to the segment ab.
double origin_to_segment(const Point2& a, const Point2& b) {
  const Point2 ab = b - a;
  const double len2 = ab.squaredNorm();
  const double u = len2 > 0 ? std::clamp(-a.dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + u * ab).norm();
}

// Distance from the origin to the (filled) triangle abc; 0 when the triangle covers it.
double origin_to_triangle(const Point2& a, const Point2& b, const Point2& c) {
  const double edges = std::min({origin_to_segment(a, b), origin_to_segment(b, c), origin_to_segment(c, a)});
  // Triangles parallel to the axis project to (rounded) slivers whose inside test is noise:
  // their distance is that of their edges.
  const double area2 = cross2(b - a, c - a);
  if (std::abs(area2) <= 1e-12 * (b - a).norm() * (c - a).norm()) return edges;
  const double s1 = cross2(a, b), s2 = cross2(b, c), s3 = cross2(c, a);
  const bool inside = (s1 >= 0 && s2 >= 0 && s3 >= 0) || (s1 <= 0 && s2 <= 0 && s3 <= 0);
  return inside ? 0.0 : edges;
}

}  // namespace

const char* to_string(PartRole role) {
  for (const RoleName& r : role_names)
    if (r.role == role) return r.name;
  return "unknown";
}

std::optional<PartRole> part_role_from_string(const std::string& name) {
  for (const RoleName& r : role_names)
    if (name == r.name) return r.role;
  return std::nullopt;
}

double Bit::reach_radius_mm() const {
  double reach = 0;
  for (const Part& part : parts)
    if (removes_rock(part.role)) reach = std::max(reach, radial_extent(part.mesh).second);
  return reach;
}

RadialBottom Bit::cutting_bottom(double bin_mm) const {
  RadialBottom bottom(bin_mm, reach_radius_mm());
  for (const Part& part : parts)
    if (removes_rock(part.role)) bottom.add_mesh(part.mesh);
  return bottom;
}

int Bit::cutter_part(int cutter_index) const {
  for (std::size_t i = 0; i < parts.size(); ++i)
    if (parts[i].role == PartRole::cutter && parts[i].cutter == cutter_index) return static_cast<int>(i);
  return -1;
}

// The outer bound is attained at a vertex (the radius is convex). The inner bound of a solid
// polyhedron is attained on its surface, and the distance from the z axis to a triangle is the
// planar distance from the origin to the triangle's projection on the xy plane.
std::vector<NamedMesh> part_meshes(const Bit& bit) {
  std::vector<NamedMesh> parts;
  parts.reserve(bit.parts.size());
  for (const Part& part : bit.parts) parts.push_back({part.name, part.mesh});
  return parts;
}

std::pair<double, double> radial_extent(const TriangleMesh& mesh) {
  if (mesh.vertices.empty()) return {0.0, 0.0};
  double outer = 0;
  for (const Vec3& v : mesh.vertices) outer = std::max(outer, std::hypot(v.x(), v.y()));
  double inner = outer;
  for (const auto& t : mesh.triangles) {
    const Vec3& a = mesh.vertices[t[0]];
    const Vec3& b = mesh.vertices[t[1]];
    const Vec3& c = mesh.vertices[t[2]];
    inner = std::min(inner, origin_to_triangle(a.head<2>(), b.head<2>(), c.head<2>()));
  }
  return {inner, outer};
}

}  // namespace bitsim::core
