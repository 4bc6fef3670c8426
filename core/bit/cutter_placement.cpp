#include "core/bit/cutter_placement.hpp"

#include "core/base/units.hpp"
#include "core/bit/cutter_orientation.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace bitsim::core {
namespace {

constexpr double two_pi = 2 * pi;
constexpr double depth_tolerance_mm = 1e-11;  // far below any mesh or engine tolerance

// The angle in [0, 2 pi) (a tiny negative angle would otherwise round up to 2 pi itself).
double wrapped(double a) {
  const double w = a - two_pi * std::floor(a / two_pi);
  return w < two_pi ? w : 0.0;
}

Vec3 radial_direction(double azimuth_rad) { return {std::cos(azimuth_rad), std::sin(azimuth_rad), 0.0}; }

// Largest signed distance from the profile of the vertices `offsets` shifted by `origin`.
double meridian_excess(const std::vector<Vec3>& offsets, const Vec3& origin, const Profile& profile) {
  double excess = -1e300;
  for (const Vec3& w : offsets) {
    const Vec3 v = origin + w;
    excess = std::max(excess, profile.signed_distance(Vec2(std::hypot(v.x(), v.y()), v.z())));
  }
  return excess;
}

// Closest distance between segments [p0, p1] and [q0, q1].
double segment_distance(const Vec3& p0, const Vec3& p1, const Vec3& q0, const Vec3& q1) {
  const Vec3 d1 = p1 - p0, d2 = q1 - q0, r = p0 - q0;
  const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
  assert(a > 0 && e > 0);
  const double b = d1.dot(d2), c = d1.dot(r);
  const double denom = a * e - b * b;
  // Parallel segments: any s works; take the start and clamp t.
  double s = denom > 1e-12 * a * e ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
  double t = (b * s + f) / e;
  if (t < 0) {
    t = 0;
    s = std::clamp(-c / a, 0.0, 1.0);
  } else if (t > 1) {
    t = 1;
    s = std::clamp((b - c) / a, 0.0, 1.0);
  }
  return ((p0 + s * d1) - (q0 + t * d2)).norm();
}

}  // namespace

Vec3 cutting_direction(double azimuth_rad) { return {std::sin(azimuth_rad), -std::cos(azimuth_rad), 0.0}; }

Vec3 profile_point_3d(const Profile& profile, double arc_mm, double azimuth_rad) {
  const Vec2 p = profile.point(arc_mm);
  return p.x() * radial_direction(azimuth_rad) + Vec3(0, 0, p.y());
}

Vec3 profile_normal_3d(const Profile& profile, double arc_mm, double azimuth_rad) {
  const Vec2 m = profile.normal(arc_mm);
  return m.x() * radial_direction(azimuth_rad) + Vec3(0, 0, m.y());
}

PlacedCutter place_cutter(const Profile& profile, const CutterDesign& design, const CutterMeshes& local, int blade,
                          double azimuth_rad, double arc_mm, const PlacementOffset& offset) {
  const Vec3 p3 = profile_point_3d(profile, arc_mm, azimuth_rad);
  const double profile_angle = offset.turned ? offset.profile_angle_rad : profile.angle(arc_mm);
  const Vec3 m3 = offset.turned ? profile_normal_on(azimuth_rad, profile_angle)
                                : profile_normal_3d(profile, arc_mm, azimuth_rad);
  const Vec3 c = cutting_direction(azimuth_rad);
  const Vec3 raked = std::cos(design.back_rake_rad) * c + std::sin(design.back_rake_rad) * m3;
  const Vec3 axis = (axis_angle(m3, design.side_rake_rad) * raked).normalized();

  // Table vertices relative to the face centre; the face centre slides along -m from P.
  const Mat3 rotation = cutter_frame(Vec3::Zero(), axis, m3).matrix();
  std::vector<Vec3> offsets;
  offsets.reserve(local.table.vertices.size());
  for (const Vec3& v : local.table.vertices) offsets.push_back(rotation * v);
  auto excess = [&](double depth) { return meridian_excess(offsets, p3 - depth * m3, profile); };

  // The excess falls as the cutter sinks along -m. Start from the depth that is exact in the
  // blade plane, bracket the root, then regula falsi (Illinois) to the tolerance.
  double depth0 = -1e300;
  for (const Vec3& w : offsets) depth0 = std::max(depth0, w.dot(m3));
  const double step = design.diameter_mm / 4;
  double lo = depth0 - step, hi = depth0 + step;
  double f_lo = excess(lo), f_hi = excess(hi);
  for (int i = 0; f_lo < 0 && i < 60; ++i) f_lo = excess(lo -= step);
  for (int i = 0; f_hi > 0 && i < 60; ++i) f_hi = excess(hi += step);
  assert(f_lo >= 0 && f_hi <= 0);
  double depth = hi;
  int kept_side = 0;
  for (int i = 0; i < 200 && hi - lo > depth_tolerance_mm; ++i) {
    depth = f_lo == f_hi ? 0.5 * (lo + hi) : (lo * f_hi - hi * f_lo) / (f_hi - f_lo);
    depth = std::clamp(depth, lo, hi);
    const double f = excess(depth);
    if (std::abs(f) <= depth_tolerance_mm) break;
    if (f > 0) {
      lo = depth, f_lo = f;
      if (kept_side == -1) f_hi /= 2;
      kept_side = -1;
    } else {
      hi = depth, f_hi = f;
      if (kept_side == 1) f_lo /= 2;
      kept_side = 1;
    }
  }

  const Vec3 face_centre = p3 - (depth - offset.outward_mm) * m3;
  PlacedCutter out;
  out.arc_mm = arc_mm;
  out.meshes = placed(local, cutter_frame(face_centre, axis, m3));
  Cutter& r = out.record;
  r.blade = blade;
  r.radius_mm = std::hypot(face_centre.x(), face_centre.y());
  r.height_mm = face_centre.z();
  const Vec3 e_r = Vec3(std::cos(azimuth_rad), std::sin(azimuth_rad), 0);
  r.angular_position_rad = wrapped(azimuth_rad + std::atan2(-face_centre.dot(c), face_centre.dot(e_r)));
  r.profile_angle_rad = profile_angle;
  r.design = design;
  r.design.exposure_mm = design.exposure_mm + offset.outward_mm;
  r.cylindrical = true;
  r.face_centre = face_centre;
  r.axis = axis;
  const auto [reach_min, reach_max] = radial_extent(out.meshes.table);
  r.reach_min_mm = reach_min;
  r.reach_max_mm = reach_max;
  return out;
}

Cutter turned_about_axis(const Cutter& cutter, double angle_rad, int blade) {
  const Eigen::Quaterniond turn = axis_angle(Vec3::UnitZ(), angle_rad);
  Cutter out = cutter;
  out.blade = blade;
  out.face_centre = turn * cutter.face_centre;
  out.axis = turn * cutter.axis;
  out.angular_position_rad = wrapped(cutter.angular_position_rad + angle_rad);
  return out;
}

PlacedCutter turned_about_axis(const PlacedCutter& cutter, double angle_rad, int blade) {
  PlacedCutter out;
  out.arc_mm = cutter.arc_mm;
  out.record = turned_about_axis(cutter.record, angle_rad, blade);
  Pose turn;
  turn.rotation = axis_angle(Vec3::UnitZ(), angle_rad);
  out.meshes = placed(cutter.meshes, turn);
  const auto [reach_min, reach_max] = radial_extent(out.meshes.table);
  out.record.reach_min_mm = reach_min;
  out.record.reach_max_mm = reach_max;
  return out;
}

bool cutters_clash(const Cutter& a, const Cutter& b, double clearance_mm) {
  const double length_a = a.design.table_thickness_mm + a.design.substrate_length_mm;
  const double length_b = b.design.table_thickness_mm + b.design.substrate_length_mm;
  const double distance = segment_distance(a.face_centre, a.face_centre - length_a * a.axis, b.face_centre,
                                           b.face_centre - length_b * b.axis);
  return distance < (a.design.diameter_mm + b.design.diameter_mm) / 2 + clearance_mm;
}

}  // namespace bitsim::core
