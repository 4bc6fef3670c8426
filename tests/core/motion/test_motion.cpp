// Tests for core/motion/motion.hpp: every motion against its geometric definition (checked through
// quantities computed independently of the implementation's formulas), every twist against a
// finite difference of the pose, and the boundary checks of read_pose_table.

#include "core/motion/motion.hpp"

#include <gtest/gtest.h>

#include "core/base/units.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <string>

#include "core/base/error.hpp"
#include "core/mesh/mesh.hpp"

namespace bitsim::core {
namespace {

constexpr double rpm = 2.0 * pi / 60.0;

// ---- a one-cutter bit ----------------------------------------------------------------------

/// Closed outward prism approximating a cylinder: front face centred at `face_centre` with
/// normal `axis`, extending `thickness` behind it. Ring vertex 0 of the front face is its
/// lowest point (the ring starts from "down" in the face plane), so the lowest vertex is unique.
TriangleMesh cylinder(const Vec3& face_centre, const Vec3& axis, double radius, double thickness,
                      int segments) {
  const Vec3 n = axis.normalized();
  const Vec3 down = -Vec3::UnitZ() + n.z() * n;  // -Z projected onto the face plane
  const Vec3 u = down.norm() > 1e-9 ? down.normalized() : Vec3(Vec3::UnitX());
  const Vec3 v = n.cross(u);
  TriangleMesh m;
  const std::uint32_t k = static_cast<std::uint32_t>(segments);
  for (int side = 0; side < 2; ++side) {
    const Vec3 centre = face_centre - side * thickness * n;
    for (int i = 0; i < segments; ++i) {
      const double a = 2 * pi * i / segments;
      m.vertices.push_back(centre + radius * (std::cos(a) * u + std::sin(a) * v));
    }
  }
  m.vertices.push_back(face_centre);
  m.vertices.push_back(face_centre - thickness * n);
  const std::uint32_t front_centre = 2 * k;
  const std::uint32_t back_centre = 2 * k + 1;
  for (std::uint32_t i = 0; i < k; ++i) {
    const std::uint32_t j = (i + 1) % k;
    m.triangles.push_back({front_centre, i, j});
    m.triangles.push_back({back_centre, k + j, k + i});
    m.triangles.push_back({i, k + i, k + j});
    m.triangles.push_back({i, k + j, j});
  }
  return m;
}

struct TestCutter {
  double radius_mm = 30;
  double azimuth_rad = 0.7;
  double height_mm = 4;
  double back_rake_rad = 20 * deg;
  double table_radius_mm = 6.5;
  double thickness_mm = 2.5;
};

/// A bit whose body part comes first and whose only cutter's table is a 48-sided cylinder.
Bit one_cutter_bit(const TestCutter& tc = {}) {
  Cutter c;
  c.id = 1;
  c.radius_mm = tc.radius_mm;
  c.height_mm = tc.height_mm;
  c.angular_position_rad = tc.azimuth_rad;
  c.design.back_rake_rad = tc.back_rake_rad;
  c.design.diameter_mm = 2 * tc.table_radius_mm;
  c.design.table_thickness_mm = tc.thickness_mm;
  c.face_centre = Vec3(tc.radius_mm * std::cos(tc.azimuth_rad), tc.radius_mm * std::sin(tc.azimuth_rad), tc.height_mm);
  // A right-turning bit moves this cutter along (sin a, -cos a, 0); back rake tips the face
  // forward, so the axis (out of the face) points forward and down.
  const Vec3 travel(std::sin(tc.azimuth_rad), -std::cos(tc.azimuth_rad), 0);
  c.axis = std::cos(tc.back_rake_rad) * travel - std::sin(tc.back_rake_rad) * Vec3::UnitZ();

  Part body;
  body.name = "body";
  body.role = PartRole::body;
  body.mesh = cylinder(Vec3(0, 0, 50), Vec3::UnitZ(), 40, 60, 16);
  Part table;
  table.name = "cutter_b1_01";
  table.role = PartRole::cutter;
  table.cutter = 0;
  table.blade = 1;
  table.mesh = cylinder(c.face_centre, c.axis, tc.table_radius_mm, tc.thickness_mm, 48);

  Bit bit;
  bit.name = "test_bit";
  bit.diameter_mm = 80;
  bit.blade_count = 1;
  bit.cutters.push_back(c);
  bit.parts.push_back(body);
  bit.parts.push_back(table);
  return bit;
}

const TriangleMesh& table_mesh(const Bit& bit) { return bit.parts[1].mesh; }

Box box_at(const TriangleMesh& mesh, const Pose& pose) { return bounding_box(transformed(mesh, pose)); }

/// Lowest vertex of `mesh` placed by `pose` (ring vertex 0 of the test cylinder's front face).
Vec3 lowest_vertex(const TriangleMesh& mesh, const Pose& pose) {
  Vec3 best = pose.apply(mesh.vertices.front());
  for (const Vec3& v : mesh.vertices) {
    const Vec3 w = pose.apply(v);
    if (w.z() < best.z()) best = w;
  }
  return best;
}

/// Total signed change of the horizontal azimuth of f(t) over [0, t_end], followed in small
/// steps so that full turns are counted.
double unwrapped_azimuth_change(const std::function<Vec3(double)>& f, double t_end, int steps = 2000) {
  double total = 0;
  Vec3 previous = f(0);
  for (int i = 1; i <= steps; ++i) {
    const Vec3 now = f(t_end * i / steps);
    total += std::atan2(previous.x() * now.y() - previous.y() * now.x(),
                        previous.x() * now.x() + previous.y() * now.y());
    previous = now;
  }
  return total;
}

double angle_between(const Vec3& a, const Vec3& b) { return std::atan2(a.cross(b).norm(), a.dot(b)); }

// ---- helix ---------------------------------------------------------------------------------

TEST(HelixMotion, DropsRopOverRpmPerRevolution) {
  HelixOptions o;
  o.rop_mm_s = 30.0 / 3.6;  // 30 m/h
  o.rotation_rate_rad_s = 90 * rpm;
  const Bit bit = one_cutter_bit();
  const auto m = make_motion(o, bit);
  const double revolution_s = 2 * pi / o.rotation_rate_rad_s;
  const double t0 = 0.37;
  const Vec3 cutter = bit.cutters[0].face_centre;
  const Vec3 before = m->pose(t0).apply(cutter);
  const Vec3 after = m->pose(t0 + revolution_s).apply(cutter);
  // After a full turn the cutter is back above itself, one pitch ROP/RPM lower.
  EXPECT_NEAR(before.z() - after.z(), o.rop_mm_s * revolution_s, 1e-10);
  EXPECT_NEAR((after - before).head<2>().norm(), 0, 1e-10);
  EXPECT_DOUBLE_EQ(m->spin_rate_rad_s(), o.rotation_rate_rad_s);
  EXPECT_DOUBLE_EQ(m->rop_mm_s(), o.rop_mm_s);
  EXPECT_TRUE(std::isinf(m->duration_s()));
  EXPECT_EQ(m->type(), MotionType::helix);
}

TEST(HelixMotion, TurnsClockwiseSeenFromAbove) {
  const HelixOptions o;
  const auto m = make_motion(o, one_cutter_bit());
  for (double t : {0.0, 0.4, 3.1}) {
    const Twist v = m->twist(t);
    EXPECT_NEAR((v.angular_rad_s - Vec3(0, 0, -o.rotation_rate_rad_s)).norm(), 0, 1e-12);
    EXPECT_NEAR((v.linear_mm_s - Vec3(0, 0, -o.rop_mm_s)).norm(), 0, 1e-12);
  }
  // Blade 1 (+x_B) heads toward -Y a moment later: clockwise from above.
  EXPECT_LT(m->pose(0.01).rotate(Vec3::UnitX()).y(), 0);
  EXPECT_NEAR((m->pose(0).translation).norm(), 0, 1e-15);
}

// ---- build and kickoff ---------------------------------------------------------------------

BuildOptions build_options() {
  BuildOptions o;
  o.rop_mm_s = 10;
  o.rotation_rate_rad_s = 120 * rpm;
  o.build_rate_rad_per_mm = 1.0 / 500;
  o.tilt_rad = 2 * deg;
  o.build_direction_rad = 30 * deg;
  return o;
}

/// Unit tangent of the face-centre path, by central difference.
Vec3 path_tangent(const Motion& m, double t) {
  const double h = 1e-4;
  return (m.pose(t + h).translation - m.pose(t - h).translation).normalized();
}

TEST(BuildMotion, FaceCentreFollowsTheBuildCircle) {
  const BuildOptions o = build_options();
  const auto m = make_motion(o, one_cutter_bit());
  const double radius = 1 / o.build_rate_rad_per_mm;
  const Vec3 d(std::cos(o.build_direction_rad), std::sin(o.build_direction_rad), 0);
  const Vec3 centre = radius * d;  // the circle starts at the origin heading down, bending toward d
  for (double t : {0.0, 5.0, 20.0, 60.0, 150.0}) {
    const Vec3 p = m->pose(t).translation;
    EXPECT_NEAR((p - centre).norm(), radius, 1e-9) << t;
    EXPECT_NEAR(p.dot(Vec3::UnitZ().cross(d)), 0, 1e-9) << t;  // in the vertical plane of d
    // Chord from the start matches the arc length rop t drilled along the circle.
    const double arc = o.rop_mm_s * t;
    EXPECT_NEAR(p.norm(), 2 * radius * std::sin(arc / (2 * radius)), 1e-9) << t;
  }
}

TEST(BuildMotion, BitAxisLeansFromTheTangentByTheTiltTowardTheBuild) {
  const BuildOptions o = build_options();
  const auto m = make_motion(o, one_cutter_bit());
  const Vec3 d(std::cos(o.build_direction_rad), std::sin(o.build_direction_rad), 0);
  const Vec3 lean_axis = (-Vec3::UnitZ()).cross(d);
  for (double t : {1.0, 20.0, 60.0}) {
    const Vec3 tangent = path_tangent(*m, t);
    const Vec3 face_direction = -m->pose(t).rotate(Vec3::UnitZ());
    EXPECT_NEAR(angle_between(tangent, face_direction), o.tilt_rad, 1e-7) << t;
    EXPECT_GT(tangent.cross(face_direction).dot(lean_axis), 0) << t;
  }
}

TEST(BuildMotion, ZeroBuildRateDrillsAStraightTiltedHole) {
  BuildOptions o = build_options();
  o.build_rate_rad_per_mm = 0;
  const auto m = make_motion(o, one_cutter_bit());
  for (double t : {0.0, 3.0, 40.0}) {
    const Pose p = m->pose(t);
    EXPECT_NEAR((p.translation - Vec3(0, 0, -o.rop_mm_s * t)).norm(), 0, 1e-12);
    EXPECT_NEAR(angle_between(-p.rotate(Vec3::UnitZ()), -Vec3::UnitZ()), o.tilt_rad, 1e-12);
  }
}

TEST(KickoffMotion, StraightBeforeTheKickoffPointThenOnTheCurve) {
  KickoffOptions o;
  static_cast<BuildOptions&>(o) = build_options();
  o.straight_length_mm = 100;
  const auto m = make_motion(o, one_cutter_bit());
  const double t_kick = o.straight_length_mm / o.rop_mm_s;
  const Vec3 d(std::cos(o.build_direction_rad), std::sin(o.build_direction_rad), 0);
  for (double t : {0.0, 2.0, 7.0, t_kick - 1e-3}) {
    const Pose p = m->pose(t);
    EXPECT_NEAR((p.translation - Vec3(0, 0, -o.rop_mm_s * t)).norm(), 0, 1e-12) << t;
    EXPECT_NEAR(angle_between(-p.rotate(Vec3::UnitZ()), -Vec3::UnitZ()), o.tilt_rad, 1e-12) << t;
  }
  // Pose and origin velocity do not jump at the kickoff point.
  const double e = 1e-7;
  const Pose before = m->pose(t_kick - e);
  const Pose after = m->pose(t_kick + e);
  EXPECT_NEAR((after.translation - before.translation).norm(), 2 * e * o.rop_mm_s, 1e-9);
  EXPECT_LT(rotation_angle_between(after.rotation, before.rotation), 3 * e * o.rotation_rate_rad_s);
  EXPECT_NEAR((m->twist(t_kick + e).linear_mm_s - m->twist(t_kick - e).linear_mm_s).norm(), 0, 1e-7);
  // Beyond it, on the circle that leaves (0, 0, -L) heading down.
  const double radius = 1 / o.build_rate_rad_per_mm;
  const Vec3 centre = Vec3(0, 0, -o.straight_length_mm) + radius * d;
  for (double t : {t_kick + 1, t_kick + 30}) {
    EXPECT_NEAR((m->pose(t).translation - centre).norm(), radius, 1e-9) << t;
    EXPECT_NEAR(angle_between(path_tangent(*m, t), -m->pose(t).rotate(Vec3::UnitZ())), o.tilt_rad, 1e-7);
  }
  EXPECT_EQ(m->type(), MotionType::kickoff);
}

// ---- motor ---------------------------------------------------------------------------------

MotorOptions motor_options() {
  MotorOptions o;
  o.rop_mm_s = 10;
  o.string_rate_rad_s = 40 * rpm;
  o.motor_rate_rad_s = 150 * rpm;  // 3.75 rotor turns per string turn
  o.bend_angle_rad = 1.5 * deg;
  o.bend_distance_mm = 1500;
  return o;
}

TEST(MotorMotion, FaceCentreOrbitsAtTheEccentricityWithTheString) {
  const MotorOptions o = motor_options();
  const auto m = make_motion(o, one_cutter_bit());
  const double eccentricity = o.bend_distance_mm * std::sin(o.bend_angle_rad);
  for (double t : {0.0, 0.3, 1.1, 4.0}) {
    const Pose p = m->pose(t);
    EXPECT_NEAR(p.translation.head<2>().norm(), eccentricity, 1e-9) << t;
    EXPECT_NEAR(p.translation.z(), -o.rop_mm_s * t, 1e-9) << t;
    // The bend point stays on the hole axis, H cos(beta) above the face centre's depth.
    const Vec3 bend = p.apply(Vec3(0, 0, o.bend_distance_mm));
    EXPECT_NEAR(bend.head<2>().norm(), 0, 1e-9) << t;
    EXPECT_NEAR(bend.z(), o.bend_distance_mm * std::cos(o.bend_angle_rad) - o.rop_mm_s * t, 1e-9) << t;
    EXPECT_NEAR(angle_between(p.rotate(Vec3::UnitZ()), Vec3::UnitZ()), o.bend_angle_rad, 1e-12) << t;
  }
  EXPECT_NEAR(m->pose(0).translation.x(), eccentricity, 1e-9);  // starts on +X
  const double string_turn_s = 2 * pi / o.string_rate_rad_s;
  const double orbit = unwrapped_azimuth_change([&](double t) { return m->pose(t).translation; }, string_turn_s);
  EXPECT_NEAR(orbit, -2 * pi, 1e-9);
}

TEST(MotorMotion, BitTurnsAtStringPlusMotorRate) {
  const MotorOptions o = motor_options();
  const auto m = make_motion(o, one_cutter_bit());
  // Over one string turn the rotor makes 3.75 turns; at a quarter-turn multiple the wobble of
  // the projected blade direction vanishes, so its azimuth has turned by exactly the total.
  const double string_turn_s = 2 * pi / o.string_rate_rad_s;
  const double blade_turn =
      unwrapped_azimuth_change([&](double t) { return m->pose(t).rotate(Vec3::UnitX()); }, string_turn_s, 20000);
  EXPECT_NEAR(blade_turn, -(o.string_rate_rad_s + o.motor_rate_rad_s) * string_turn_s, 1e-9);
  EXPECT_DOUBLE_EQ(m->spin_rate_rad_s(), o.string_rate_rad_s + o.motor_rate_rad_s);
}

TEST(MotorMotion, SlidingKeepsTheFaceCentreStill) {
  MotorOptions o = motor_options();
  o.string_rate_rad_s = 0;
  const auto m = make_motion(o, one_cutter_bit());
  const double eccentricity = o.bend_distance_mm * std::sin(o.bend_angle_rad);
  for (double t : {0.0, 0.7, 5.0}) {
    EXPECT_NEAR((m->pose(t).translation - Vec3(eccentricity, 0, -o.rop_mm_s * t)).norm(), 0, 1e-9);
  }
  EXPECT_DOUBLE_EQ(m->spin_rate_rad_s(), o.motor_rate_rad_s);
}

// ---- whirl ---------------------------------------------------------------------------------

TEST(WhirlMotion, RecoversRadiusAndRateForwardAndBackward) {
  for (double whirl_rpm : {300.0, -250.0, 0.0}) {
    WhirlOptions o;
    o.rotation_rate_rad_s = 100 * rpm;
    o.whirl_radius_mm = 3;
    o.whirl_rate_rad_s = whirl_rpm * rpm;
    const auto m = make_motion(o, one_cutter_bit());
    for (double t : {0.0, 0.05, 0.4}) {
      EXPECT_NEAR(m->pose(t).translation.head<2>().norm(), o.whirl_radius_mm, 1e-12) << whirl_rpm;
      EXPECT_NEAR(m->pose(t).translation.z(), -o.rop_mm_s * t, 1e-12);
    }
    EXPECT_NEAR(m->pose(0).translation.x(), o.whirl_radius_mm, 1e-12);
    const double span_s = 0.5;
    const double orbit = unwrapped_azimuth_change([&](double t) { return m->pose(t).translation; }, span_s);
    // Forward whirl (positive rate) orbits the way the bit turns: clockwise, negative azimuth.
    EXPECT_NEAR(orbit / span_s, -o.whirl_rate_rad_s, 1e-9) << whirl_rpm;
    const double spin = unwrapped_azimuth_change([&](double t) { return m->pose(t).rotate(Vec3::UnitX()); }, span_s);
    EXPECT_NEAR(spin / span_s, -o.rotation_rate_rad_s, 1e-9);
  }
}

// ---- linear --------------------------------------------------------------------------------

LinearOptions linear_options() {
  LinearOptions o;
  o.depth_mm = 1.5;
  o.speed_mm_s = 200;
  o.length_mm = 50;
  return o;
}

TEST(LinearMotion, PlacesTheCutterFaceForwardAtDepth) {
  const LinearOptions o = linear_options();
  const Bit bit = one_cutter_bit();
  const auto m = make_motion(o, bit);
  ASSERT_GT(signed_volume(table_mesh(bit)), 0);  // the test cutter is a proper closed solid
  const Pose start = m->pose(0);
  const Box at_start = box_at(table_mesh(bit), start);
  EXPECT_NEAR(at_start.min.z(), -o.depth_mm, 1e-12);
  EXPECT_NEAR(at_start.max.x(), -1.0, 1e-12);
  // The face looks along +X and keeps its back rake.
  const Vec3 axis = start.rotate(bit.cutters[0].axis);
  EXPECT_NEAR(axis.y(), 0, 1e-12);
  EXPECT_GT(axis.x(), 0);
  EXPECT_NEAR(std::asin(-axis.z()), bit.cutters[0].design.back_rake_rad, 1e-12);
  EXPECT_NEAR(start.apply(bit.cutters[0].face_centre).y(), 0, 1e-12);
  // Whole table past the rock's far end (X = length) by 1 mm at the end, still at depth.
  const Box at_end = box_at(table_mesh(bit), m->pose(m->duration_s()));
  EXPECT_NEAR(at_end.min.x(), o.length_mm + 1.0, 1e-9);
  EXPECT_NEAR(at_end.min.z(), -o.depth_mm, 1e-12);
  EXPECT_NEAR((m->twist(0.1).linear_mm_s - Vec3(o.speed_mm_s, 0, 0)).norm(), 0, 1e-12);
  EXPECT_EQ(m->twist(0.1).angular_rad_s, Vec3::Zero());
  EXPECT_EQ(m->spin_rate_rad_s(), 0);
  EXPECT_EQ(m->rop_mm_s(), 0);
}

TEST(LinearMotion, RejectsABitWithoutAUsableCutter) {
  Bit no_cutters = one_cutter_bit();
  no_cutters.cutters.clear();
  no_cutters.parts.resize(1);
  EXPECT_THROW(make_motion(linear_options(), no_cutters), InputError);

  Bit vertical = one_cutter_bit();
  vertical.cutters[0].axis = -Vec3::UnitZ();
  try {
    make_motion(linear_options(), vertical);
    FAIL() << "a vertical cutter axis has no forward direction";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("motion.type"), std::string::npos) << e.what();
  }
}

// ---- vtl -----------------------------------------------------------------------------------

VtlOptions vtl_options() {
  VtlOptions o;
  o.rotation_rate_rad_s = 60 * rpm;
  o.radius_mm = 400;
  o.depth_per_rev_mm = 0.8;
  return o;
}

TEST(VtlMotion, CutsAtTheRadiusAndAdvancesDepthPerRevolution) {
  const VtlOptions o = vtl_options();
  const Bit bit = one_cutter_bit();
  const auto m = make_motion(o, bit);
  const Vec3 low = lowest_vertex(table_mesh(bit), m->pose(0));
  EXPECT_NEAR(low.head<2>().norm(), o.radius_mm, 1e-9);
  EXPECT_NEAR(low.z(), 0, 1e-12);
  EXPECT_GT(low.x(), 0.99 * o.radius_mm);  // on (nearly) +X
  const double revolution_s = 2 * pi / o.rotation_rate_rad_s;
  for (int turns : {1, 3}) {
    const Vec3 later = lowest_vertex(table_mesh(bit), m->pose(turns * revolution_s));
    EXPECT_NEAR(later.z(), -turns * o.depth_per_rev_mm, 1e-9);
    EXPECT_NEAR((later - low).head<2>().norm(), 0, 1e-9);
  }
  EXPECT_NEAR(m->rop_mm_s() * revolution_s, o.depth_per_rev_mm, 1e-12);
  EXPECT_DOUBLE_EQ(m->spin_rate_rad_s(), o.rotation_rate_rad_s);
}

TEST(VtlMotion, KeepsTheCutterAngleToItsTravelAsOnTheBit) {
  const Bit bit = one_cutter_bit();
  const Cutter& c = bit.cutters[0];
  // On the bit, turning about -Z at 1 rad/s, the face centre moves along -Z x r.
  const Vec3 travel_on_bit = (-Vec3::UnitZ()).cross(c.face_centre).normalized();
  const auto m = make_motion(vtl_options(), bit);
  const Pose p = m->pose(0.3);
  const Vec3 face_w = p.apply(c.face_centre);
  const Vec3 travel_w = m->twist(0.3).velocity_at(face_w, p.translation);
  const Vec3 horizontal_travel = Vec3(travel_w.x(), travel_w.y(), 0).normalized();
  EXPECT_NEAR(p.rotate(c.axis).dot(horizontal_travel), c.axis.dot(travel_on_bit), 1e-12);
}

TEST(VtlMotion, RejectsARadiusInsideTheCutter) {
  VtlOptions o = vtl_options();
  o.radius_mm = 1;  // the lowest point sits 6.5 sin(20 deg) = 2.2 mm off the radial line
  try {
    make_motion(o, one_cutter_bit());
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("motion.radius:", 0), 0u) << e.what();
  }
}

// ---- table ---------------------------------------------------------------------------------

std::vector<PoseSample> three_samples() {
  std::vector<PoseSample> s(3);
  s[0].t_s = 0.5;
  s[0].pose.rotation = axis_angle(Vec3(1, 2, 3), 0.4);
  s[0].pose.translation = Vec3(1, 2, 3);
  s[1].t_s = 1.0;
  s[1].pose.rotation = axis_angle(Vec3(0, 1, 1), -1.1);
  s[1].pose.translation = Vec3(4, -2, 0);
  s[2].t_s = 2.0;
  s[2].pose.rotation = axis_angle(Vec3(0, 0, 1), 2.5);
  s[2].pose.translation = Vec3(4, -2, -10);
  return s;
}

TEST(TableMotion, ExactAtKnotsAndHoldsOutside) {
  TableOptions o;
  o.samples = three_samples();
  const auto m = make_motion(o, one_cutter_bit());
  for (const PoseSample& s : o.samples) {
    const Pose p = m->pose(s.t_s);
    EXPECT_NEAR((p.translation - s.pose.translation).norm(), 0, 1e-14);
    EXPECT_LT(rotation_angle_between(p.rotation, s.pose.rotation), 1e-7);
  }
  EXPECT_NEAR((m->pose(0.1).translation - o.samples.front().pose.translation).norm(), 0, 1e-15);
  EXPECT_NEAR((m->pose(9.0).translation - o.samples.back().pose.translation).norm(), 0, 1e-15);
  EXPECT_EQ(m->twist(0.1).linear_mm_s, Vec3::Zero());
  EXPECT_EQ(m->twist(9.0).angular_rad_s, Vec3::Zero());
  EXPECT_DOUBLE_EQ(m->duration_s(), 2.0);
  EXPECT_NEAR(m->rop_mm_s(), 13.0 / 1.5, 1e-12);  // from z = 3 to z = -10 over 1.5 s
}

TEST(TableMotion, SlerpsTheShortWayBetweenKnots) {
  const std::vector<PoseSample> knots = three_samples();
  for (bool flip_sign : {false, true}) {
    TableOptions o;
    o.samples = {knots[0], knots[1]};
    if (flip_sign) o.samples[1].pose.rotation.coeffs() *= -1;  // same rotation, other hemisphere
    const auto m = make_motion(o, one_cutter_bit());
    const Pose mid = m->pose(0.75);
    const Eigen::Quaterniond& q0 = knots[0].pose.rotation;
    const Eigen::Quaterniond& q1 = knots[1].pose.rotation;
    const double whole = rotation_angle_between(q0, q1);
    EXPECT_NEAR(rotation_angle_between(q0, mid.rotation), whole / 2, 1e-12);
    EXPECT_NEAR(rotation_angle_between(mid.rotation, q1), whole / 2, 1e-12);
    EXPECT_NEAR((mid.translation - 0.5 * (knots[0].pose.translation + knots[1].pose.translation)).norm(), 0, 1e-14);
  }
}

TEST(TableMotion, EstimatesSpinAndRopOfASampledHelix) {
  HelixOptions helix;
  helix.rotation_rate_rad_s = 80 * rpm;
  const auto reference = make_motion(helix, one_cutter_bit());
  TableOptions o;
  const double step_s = (10 * deg) / helix.rotation_rate_rad_s;
  for (int i = 0; i <= 90; ++i) o.samples.push_back({i * step_s, reference->pose(i * step_s)});
  const auto m = make_motion(o, one_cutter_bit());
  EXPECT_NEAR(m->spin_rate_rad_s(), helix.rotation_rate_rad_s, 1e-9);
  EXPECT_NEAR(m->rop_mm_s(), helix.rop_mm_s, 1e-12);
}

std::string write_file(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + "bitsim_motion_" + name + ".csv";
  std::ofstream(path) << text;
  return path;
}

TEST(ReadPoseTable, ParsesCommentsWhitespaceAndRoundedQuaternions) {
  const std::string path = write_file("good",
                                      "# exported by a string model\r\n"
                                      " t , x, y, z, qw, qx, qy, qz \r\n"
                                      "\n"
                                      "0, 0, 0, 0, 1.0004, 0, 0, 0\r\n"
                                      "  # mid-file comment\n"
                                      "0.25,1.5,-2,-3e-1, 0, 0, 0, -0.9995\n");
  const std::vector<PoseSample> s = read_pose_table(path);
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s[0].t_s, 0);
  EXPECT_DOUBLE_EQ(s[0].pose.rotation.w(), 1);
  EXPECT_EQ(s[1].t_s, 0.25);
  EXPECT_EQ(s[1].pose.translation, Vec3(1.5, -2, -0.3));
  EXPECT_DOUBLE_EQ(s[1].pose.rotation.z(), -1);
  EXPECT_DOUBLE_EQ(s[1].pose.rotation.norm(), 1);
  std::remove(path.c_str());
}

TEST(ReadPoseTable, NamesFileAndLineOfBadRows) {
  const std::string header = "t,x,y,z,qw,qx,qy,qz\n";
  struct Case {
    std::string name, text, location, detail;
  };
  const std::vector<Case> cases = {
      {"header", "# c\ntime,x,y,z,qw,qx,qy,qz\n", ":2:", "header"},
      {"columns", header + "0,0,0,0,1,0,0\n", ":2:", "expected 8 values"},
      {"number", header + "0,0,0,0,1,0,0,0\n0.1,0,abc,0,1,0,0,0\n", ":3:", "'y'"},
      {"zero_q", header + "0,0,0,0,0,0,0,0\n", ":2:", "quaternion"},
      {"long_q", header + "0,0,0,0,2,0,0,0\n", ":2:", "has length 2, not 1"},
      {"late_start", header + "100,0,0,0,1,0,0,0\n101,0,0,-1,1,0,0,0\n", ":2:", "first row's time must be 0 s"},
      {"early_start", header + "-0.5,0,0,0,1,0,0,0\n1,0,0,-1,1,0,0,0\n", ":2:", "got -0.5 s"},
      {"time", header + "0,0,0,0,1,0,0,0\n\n0,0,0,1,1,0,0,0\n", ":4:", "not after"},
      {"empty", "# nothing\n", "", "header"},
      {"no_rows", header, "", "no rows"},
  };
  for (const Case& c : cases) {
    const std::string path = write_file(c.name, c.text);
    try {
      read_pose_table(path);
      ADD_FAILURE() << c.name << " was accepted";
    } catch (const InputError& e) {
      const std::string message = e.what();
      EXPECT_EQ(message.rfind(path + c.location, 0), 0u) << c.name << ": " << message;
      EXPECT_NE(message.find(c.detail), std::string::npos) << c.name << ": " << message;
    }
    std::remove(path.c_str());
  }
  EXPECT_THROW(read_pose_table(::testing::TempDir() + "no_such_pose_table.csv"), InputError);
}

// ---- every motion: twist = derivative of pose ----------------------------------------------

struct NamedOptions {
  std::string name;
  MotionOptions options;
};

std::vector<NamedOptions> one_of_each() {
  std::vector<NamedOptions> all;
  all.push_back({"helix", HelixOptions{}});
  all.push_back({"build", build_options()});
  KickoffOptions kickoff;
  static_cast<BuildOptions&>(kickoff) = build_options();
  kickoff.straight_length_mm = 20;  // kicks off at t = 2 s, between the sampled times
  kickoff.tilt_rad = -1 * deg;
  all.push_back({"kickoff", kickoff});
  all.push_back({"motor", motor_options()});
  WhirlOptions whirl;
  whirl.whirl_radius_mm = 2.5;
  whirl.whirl_rate_rad_s = -300 * rpm;
  all.push_back({"whirl", whirl});
  all.push_back({"linear", linear_options()});
  all.push_back({"vtl", vtl_options()});
  TableOptions table;
  table.samples = three_samples();
  all.push_back({"table", table});
  return all;
}

TEST(EveryMotion, TwistIsTheDerivativeOfThePose) {
  const Bit bit = one_cutter_bit();
  const double h = 1e-5;
  for (const NamedOptions& n : one_of_each()) {
    const auto m = make_motion(n.options, bit);
    EXPECT_STREQ(to_string(m->type()), n.name.c_str());
    for (double t : {0.13, 0.77, 1.6, 2.9, 7.3}) {
      const Pose ahead = m->pose(t + h);
      const Pose behind = m->pose(t - h);
      const Vec3 linear = (ahead.translation - behind.translation) / (2 * h);
      const Eigen::AngleAxisd turn(ahead.rotation * behind.rotation.conjugate());
      const Vec3 angular = turn.axis() * turn.angle() / (2 * h);
      const Twist v = m->twist(t);
      EXPECT_NEAR((v.linear_mm_s - linear).norm(), 0, 1e-6 * (1 + linear.norm())) << n.name << " t=" << t;
      EXPECT_NEAR((v.angular_rad_s - angular).norm(), 0, 1e-7 * (1 + angular.norm())) << n.name << " t=" << t;
    }
  }
}

// ---- make_motion at the edges of the ranges the config accepts --------------------------------

TEST(MakeMotion, TakesTheEdgesOfEachRange) {
  const Bit bit = one_cutter_bit();
  HelixOptions still_helix;
  still_helix.rop_mm_s = 0;  // rotating off bottom
  EXPECT_NO_THROW(make_motion(still_helix, bit));
  MotorOptions sliding = motor_options();
  sliding.string_rate_rad_s = 0;
  EXPECT_NO_THROW(make_motion(sliding, bit));
  MotorOptions rotary_steerable_off = motor_options();
  rotary_steerable_off.motor_rate_rad_s = 0;
  rotary_steerable_off.bend_angle_rad = 0;
  EXPECT_NO_THROW(make_motion(rotary_steerable_off, bit));
  TableOptions single_sample;
  single_sample.samples = {three_samples()[0]};
  const auto m = make_motion(single_sample, bit);
  EXPECT_EQ(m->spin_rate_rad_s(), 0);
}

TEST(MotionType, NamesMatchTheConfigValuesAndTheOptions) {
  const std::vector<std::pair<MotionType, std::string>> names = {
      {MotionType::helix, "helix"}, {MotionType::build, "build"},   {MotionType::kickoff, "kickoff"},
      {MotionType::motor, "motor"}, {MotionType::whirl, "whirl"},   {MotionType::linear, "linear"},
      {MotionType::vtl, "vtl"},     {MotionType::table, "table"}};
  for (const auto& [type, name] : names) EXPECT_EQ(to_string(type), name);
  for (const NamedOptions& n : one_of_each()) EXPECT_EQ(to_string(motion_type(n.options)), n.name);
}

}  // namespace
}  // namespace bitsim::core
