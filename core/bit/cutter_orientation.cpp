#include "core/bit/cutter_orientation.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/base/units.hpp"
#include "core/bit/cutter_placement.hpp"

namespace bitsim::core {
namespace {

constexpr double blade_sample_mm = 0.05;     // edge samples of the blade's surface
constexpr double normal_line_band_mm = 0.25;  // how close to the normal line a blade point counts
constexpr double face_plane_mm = 1e-6;        // vertices this close to the face plane lie on it

double azimuth(const Vec3& p) { return std::atan2(p.y(), p.x()); }
Vec3 cutting_at(const Vec3& p) { return cutting_direction(azimuth(p)); }
Vec2 meridian(const Vec3& p) { return {std::hypot(p.x(), p.y()), p.z()}; }

}  // namespace

Vec3 profile_normal_on(double azimuth_rad, double angle_rad) {
  return {std::sin(angle_rad) * std::cos(azimuth_rad), std::sin(angle_rad) * std::sin(azimuth_rad), -std::cos(angle_rad)};
}

Vec3 profile_normal_at(const Vec3& point, double angle_rad) { return profile_normal_on(azimuth(point), angle_rad); }

CutterOrientation orientation_on(const Vec3& face_centre, const Vec3& unit_axis, double profile_angle_rad) {
  const Vec3 c = cutting_at(face_centre);
  const Vec3 m = profile_normal_at(face_centre, profile_angle_rad);
  CutterOrientation o;
  o.profile_angle_rad = profile_angle_rad;
  o.back_rake_rad = std::asin(std::clamp(unit_axis.dot(m), -1.0, 1.0));
  o.side_rake_rad = std::atan2(unit_axis.dot(m.cross(c)), unit_axis.dot(c));
  return o;
}

CutterOrientation orientation_without_side_rake(const Vec3& face_centre, const Vec3& unit_axis) {
  const Vec3 c = cutting_at(face_centre);
  const Vec3 radial(std::cos(azimuth(face_centre)), std::sin(azimuth(face_centre)), 0.0);
  // What of the axis is not along c is sin(back rake) m: with a negative back rake it points
  // into the bit, and the outward normal (down, or out on the gauge) is its opposite.
  Vec3 normal = unit_axis - unit_axis.dot(c) * c;
  if (normal.z() > 0 || (normal.z() == 0 && normal.dot(radial) < 0)) normal = -normal;
  const double angle = normal.norm() > 1e-9 ? std::atan2(normal.dot(radial), -normal.z()) : 0.0;
  return orientation_on(face_centre, unit_axis, angle);
}

std::optional<double> exposure_above_blade(const TriangleMesh& table, const Vec3& face_centre, const Vec3& unit_normal,
                                           const TriangleMesh& blade) {
  const Vec2 origin = meridian(face_centre);
  const double phi = azimuth(face_centre);
  const Vec2 along(unit_normal.x() * std::cos(phi) + unit_normal.y() * std::sin(phi), unit_normal.z());
  const Vec2 n = along.normalized();
  double edge = -1e300, table_size = 0;
  for (const Vec3& v : table.vertices) {
    edge = std::max(edge, (meridian(v) - origin).dot(n));
    table_size = std::max(table_size, (v - face_centre).norm());
  }
  // The blade's top on the normal line lies within a few table sizes of the face centre. A
  // triangle's points turn into the meridian plane no farther from its first vertex's image than
  // its longest edge, so a triangle whose first vertex lands farther than that is left out.
  const double reach = 2 * table_size + 10;
  double top = -1e300;
  for (const auto& t : blade.triangles) {
    const Vec3 &a = blade.vertices[t[0]], &b = blade.vertices[t[1]], &c = blade.vertices[t[2]];
    const double longest = std::max({(b - a).norm(), (c - b).norm(), (a - c).norm()});
    if ((meridian(a) - origin).norm() > reach + longest) continue;
    for_each_edge_point(a, b, c, blade_sample_mm, [&](const Vec3& p) {
      const Vec2 d = meridian(p) - origin;
      if (std::abs(d.x() * n.y() - d.y() * n.x()) <= normal_line_band_mm) top = std::max(top, d.dot(n));
    });
  }
  if (top == -1e300) return std::nullopt;
  return edge - top;
}

std::optional<std::pair<Vec3, Vec3>> table_face(const TriangleMesh& table, const Vec3& axis_hint) {
  // Facets grouped by their unit normal (flipped toward the hint) when nearly parallel to it.
  struct Plane {
    Vec3 normal;
    double area = 0;
  };
  std::vector<Plane> planes;
  const Vec3 hint = axis_hint.normalized();
  for (const auto& t : table.triangles) {
    const Vec3 cross = (table.vertices[t[1]] - table.vertices[t[0]]).cross(table.vertices[t[2]] - table.vertices[t[0]]);
    const double area = cross.norm() / 2;
    if (!(area > 0)) continue;
    Vec3 normal = cross.normalized();
    if (std::abs(normal.dot(hint)) < std::cos(30 * deg)) continue;
    if (normal.dot(hint) < 0) normal = -normal;
    auto same = std::find_if(planes.begin(), planes.end(), [&](const Plane& p) { return p.normal.dot(normal) > 1 - 1e-9; });
    if (same == planes.end()) planes.push_back({normal, area});
    else same->area += area;
  }
  if (planes.empty()) return std::nullopt;
  const Vec3 axis = std::max_element(planes.begin(), planes.end(), [](const Plane& a, const Plane& b) {
                      return a.area < b.area;
                    })->normal;
  double front = -1e300;
  for (const Vec3& v : table.vertices) front = std::max(front, v.dot(axis));
  Vec3 sum = Vec3::Zero();
  int count = 0;
  for (const Vec3& v : table.vertices)
    if (front - v.dot(axis) <= face_plane_mm * std::max(1.0, std::abs(front))) sum += v, ++count;
  return std::make_pair(Vec3(sum / count), axis);
}

}  // namespace bitsim::core
