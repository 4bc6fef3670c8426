// Bit-load integration against hand computations and energy balances (docs/physics.md, "Bit loads").
#include "core/physics/loads.hpp"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "tests/core/test_support.hpp"

namespace bitsim::core {
namespace {


PartForce force_at(const Vec3& force, const Vec3& point) {
  PartForce f;
  f.force_N = force;
  f.point = point;
  return f;
}

// The bit loads of forces all borne by cutters.
StepLoads loads_of(const std::vector<PartForce>& forces, const Pose& pose, const LoadContext& c) {
  return bit_loads(forces, std::vector<PartRole>(forces.size(), PartRole::cutter), pose, c);
}

LoadContext context(double diameter, double rop, double spin, double build_direction = 0) {
  LoadContext c;
  c.bit_diameter_mm = diameter;
  c.rop_mm_s = rop;
  c.spin_rate_rad_s = spin;
  c.build_direction_rad = build_direction;
  return c;
}

// A cutter at +x turning with the bit (about -z) moves toward -y; the rock resists it along +y
// and pushes it up. Hand values: F = (0, 500, 300) N at (50, 0, 0) mm, so
// M = p x F = (0, -15000, 25000) N mm.
TEST(BitLoads, SingleCutterByHand) {
  const std::vector<PartForce> forces{force_at(Vec3(0, 500, 300), Vec3(50, 0, 0))};
  const StepLoads l = loads_of(forces, Pose::identity(), context(200, 10, 2 * pi));
  EXPECT_NEAR(l.wob_N, 300, 1e-12);
  EXPECT_NEAR(l.tob_Nmm, 25000, 1e-12);
  EXPECT_GT(l.wob_N, 0);
  EXPECT_GT(l.tob_Nmm, 0);
  test::expect_vec_near(l.moment_bit_Nmm, Vec3(0, -15000, 25000), 1e-9);
  EXPECT_NEAR(l.side_force_N, 500, 1e-12);
  EXPECT_NEAR(l.side_force_direction_rad, pi / 2, 1e-15);
  EXPECT_NEAR(l.imbalance, 500.0 / 300.0, 1e-15);
  EXPECT_NEAR(l.bending_moment_Nmm, 15000, 1e-9);
  // A_bit = pi 100^2; rotary term = 2 pi * 25000 / (pi 1e4 * 10) = 0.5 MPa exactly.
  EXPECT_NEAR(l.mse_MPa, 300 / (pi * 1e4) + 0.5, 1e-12);
  EXPECT_NEAR(l.aggressiveness, 3 * 25000.0 / (200 * 300), 1e-15);  // 1.25
  EXPECT_NEAR(l.doc_per_rev_mm, 10, 1e-12);  // 10 mm/s at 1 rev/s
}

// A cutter, a gauge pad and a blade: each role's share by hand, WOB and TOB adding up to the
// bit's, the rubbing share the pad's and blade's together.
TEST(BitLoads, CuttingAndRubbingShares) {
  const std::vector<PartForce> forces{force_at(Vec3(0, 500, 300), Vec3(50, 0, 0)),
                                      force_at(Vec3(-800, 100, 40), Vec3(100, 0, 30)),
                                      force_at(Vec3(0, -60, 200), Vec3(0, 20, 5))};
  const StepLoads l =
      bit_loads(forces, {PartRole::cutter, PartRole::gauge, PartRole::blade}, Pose::identity(), context(200, 10, 2 * pi));
  const LoadShare& cutting = l.cutting();
  const LoadShare& gauge = l.by_role[static_cast<std::size_t>(PartRole::gauge)];
  const LoadShare& blade = l.by_role[static_cast<std::size_t>(PartRole::blade)];
  EXPECT_NEAR(cutting.wob_N, 300, 1e-12);
  EXPECT_NEAR(cutting.tob_Nmm, 25000, 1e-12);  // 50 x 500
  EXPECT_NEAR(cutting.side_force_N, 500, 1e-12);
  EXPECT_NEAR(gauge.wob_N, 40, 1e-12);
  EXPECT_NEAR(gauge.tob_Nmm, 100 * 100, 1e-12);
  EXPECT_NEAR(gauge.side_force_N, std::hypot(800, 100), 1e-12);
  EXPECT_NEAR(blade.wob_N, 200, 1e-12);
  EXPECT_NEAR(blade.tob_Nmm, 0, 1e-12);  // the blade's point lies on the force's line about z
  EXPECT_NEAR(l.rubbing.wob_N, 240, 1e-12);
  EXPECT_NEAR(l.rubbing.tob_Nmm, 10000, 1e-12);
  EXPECT_NEAR(l.rubbing.side_force_N, std::hypot(800, 40), 1e-12);
  EXPECT_NEAR(cutting.wob_N + l.rubbing.wob_N, l.wob_N, 1e-12);
  EXPECT_NEAR(cutting.tob_Nmm + l.rubbing.tob_Nmm, l.tob_Nmm, 1e-9);
  for (const PartRole role : {PartRole::substrate, PartRole::body}) {
    EXPECT_EQ(l.by_role[static_cast<std::size_t>(role)].wob_N, 0);
    EXPECT_EQ(l.by_role[static_cast<std::size_t>(role)].side_force_N, 0);
  }
}

TEST(BitLoads, WithoutPenetrationMseKeepsOnlyTheThrustTerm) {
  const std::vector<PartForce> forces{force_at(Vec3(0, 500, 300), Vec3(50, 0, 0))};
  const StepLoads l = loads_of(forces, Pose::identity(), context(200, 0, 2 * pi));
  EXPECT_NEAR(l.mse_MPa, 300 / (pi * 1e4), 1e-15);
  EXPECT_EQ(l.doc_per_rev_mm, 0);
}

TEST(BitLoads, NoWeightGivesNoImbalanceNorAggressiveness) {
  const std::vector<PartForce> forces{force_at(Vec3(0, 500, -300), Vec3(50, 0, 0))};
  const StepLoads l = loads_of(forces, Pose::identity(), context(200, 10, 2 * pi));
  EXPECT_LT(l.wob_N, 0);
  EXPECT_EQ(l.imbalance, 0);
  EXPECT_EQ(l.aggressiveness, 0);
}

TEST(BitLoads, BitFrameLoadsDoNotDependOnWhereTheBitIs) {
  const std::vector<PartForce> local{force_at(Vec3(10, 500, 300), Vec3(50, 5, -2)),
                                     force_at(Vec3(-40, -20, 120), Vec3(-30, 60, -1))};
  const Pose pose{axis_angle(Vec3(0.2, -0.5, 1), 1.3), Vec3(3, -7, -120)};
  std::vector<PartForce> moved;
  for (const PartForce& f : local) moved.push_back(force_at(pose.rotate(f.force_N), pose.apply(f.point)));
  const LoadContext c = context(215.9, 5, 12);
  const StepLoads a = loads_of(local, Pose::identity(), c);
  const StepLoads b = loads_of(moved, pose, c);
  test::expect_vec_near(b.force_bit_N, a.force_bit_N, 1e-9);
  test::expect_vec_near(b.moment_bit_Nmm, a.moment_bit_Nmm, 1e-8);
  test::expect_vec_near(b.force_world_N, pose.rotate(a.force_bit_N), 1e-9);
  EXPECT_NEAR(b.wob_N, a.wob_N, 1e-9);
  EXPECT_NEAR(b.tob_Nmm, a.tob_Nmm, 1e-8);
  EXPECT_NEAR(b.side_force_direction_rad, a.side_force_direction_rad, 1e-12);
}

// ---- cutters on a ring, driven through real cut records and the Detournay law ----

struct Ring {
  int cutters = 5;
  double radius_mm = 60;
  double height_mm = 0;
  double section_mm2 = 4;
  double spin_rad_s = 12;
  double rop_mm_s = 0;
  CuttingModel model;
};

/// Outward rock normal in B for a cutter at azimuth phi: mostly up, leaning outward and slightly
/// toward the motion, so the projection orthogonal to the velocity is not trivial.
Vec3 tilted_normal_b(double phi) {
  const Vec3 radial(std::cos(phi), std::sin(phi), 0);
  const Vec3 tangential(-std::sin(phi), std::cos(phi), 0);
  return (Vec3::UnitZ() + 0.3 * radial + 0.1 * tangential).normalized();
}

/// The forces of every ring cutter with the bit at `pose` over a step of dt seconds, the bit
/// turning about -z and sinking at ROP; adds the volume the cutters removed to `removed`.
std::vector<PartForce> ring_forces(const Ring& ring, const Pose& pose, double dt, double* removed) {
  const Twist twist{Vec3(0, 0, -ring.rop_mm_s), Vec3(0, 0, -ring.spin_rad_s)};
  std::vector<PartForce> forces;
  for (int i = 0; i < ring.cutters; ++i) {
    const double phi = 2 * pi * i / ring.cutters;
    const Vec3 p_b(ring.radius_mm * std::cos(phi), ring.radius_mm * std::sin(phi), ring.height_mm);
    CutRecord cut;
    cut.centroid = pose.apply(p_b);
    cut.velocity_mm_s = twist.velocity_at(cut.centroid, pose.translation);
    cut.rock_normal = pose.rotate(tilted_normal_b(phi));
    cut.section_mm2 = ring.section_mm2;
    cut.removed_volume_mm3 = ring.section_mm2 * cut.velocity_mm_s.norm() * dt;
    cut.region_volume_mm3 = {0.7 * cut.removed_volume_mm3, 0.3 * cut.removed_volume_mm3, 0};
    *removed += cut.removed_volume_mm3;
    Cutter cutter;
    cutter.design.back_rake_rad = 20 * deg;
    forces.push_back(cutting_force(cut, cutter, ring.model));
  }
  return forces;
}

Pose helix_pose(const Ring& ring, double t) {
  return Pose{axis_angle(-Vec3::UnitZ(), ring.spin_rad_s * t), Vec3(0, 0, -ring.rop_mm_s * t)};
}

CuttingModel detournay(double epsilon, double zeta) {
  DetournayOptions m;
  m.epsilon_MPa = epsilon;
  m.zeta = zeta;
  return m;
}

TEST(BitLoads, EvenlySpacedCuttersCancelSideForceAndBendingMoment) {
  Ring ring;
  ring.model = detournay(50, 0.6);
  double removed = 0;
  const Pose pose = helix_pose(ring, 0.37);
  const StepLoads l = loads_of(ring_forces(ring, pose, 1e-3, &removed), pose, context(200, 0, ring.spin_rad_s));
  EXPECT_GT(l.wob_N, 100);
  EXPECT_GT(l.tob_Nmm, 1000);
  EXPECT_LT(l.side_force_N, 1e-9 * l.wob_N);
  EXPECT_LT(l.bending_moment_Nmm, 1e-9 * l.tob_Nmm);
  EXPECT_LT(l.imbalance, 1e-9);
}

/// Work done against the rock over one revolution in 1 deg steps (TOB dtheta + WOB dz), against eps V.
void expect_work_equals_epsilon_volume(const Ring& ring, double epsilon) {
  const double step = 1.0 * deg / ring.spin_rad_s;  // 1 deg of bit rotation
  const int steps = 360;
  double removed = 0, torque_work = 0, weight_work = 0;
  for (int k = 0; k < steps; ++k) {
    const Pose pose = helix_pose(ring, (k + 0.5) * step);  // mid-step, as the stepping loop does
    const StepLoads l = loads_of(ring_forces(ring, pose, step, &removed), pose,
                                  context(200, ring.rop_mm_s, ring.spin_rad_s));
    torque_work += l.tob_Nmm * ring.spin_rad_s * step;   // TOB * dtheta
    weight_work += l.wob_N * ring.rop_mm_s * step;       // WOB * dz
  }
  EXPECT_NEAR(torque_work + weight_work, epsilon * removed, 1e-9 * epsilon * removed);
  if (ring.rop_mm_s == 0) EXPECT_EQ(weight_work, 0);
  else EXPECT_GT(weight_work, 0);
}

TEST(BitLoads, TorqueWorkOfOneRevolutionEqualsEpsilonTimesRemovedVolume) {
  Ring ring;
  ring.model = detournay(50, 0.6);
  expect_work_equals_epsilon_volume(ring, 50);
  // and the torque is the hand value n eps A r, so V = n A 2 pi r over the revolution
  double removed = 0;
  const Pose pose = helix_pose(ring, 0);
  const StepLoads l = loads_of(ring_forces(ring, pose, 1, &removed), pose, context(200, 0, ring.spin_rad_s));
  EXPECT_NEAR(l.tob_Nmm, 5 * 50 * 4 * 60.0, 1e-8);
}

TEST(BitLoads, HelixTorqueWorkPlusWeightWorkEqualsEpsilonTimesRemovedVolume) {
  Ring ring;
  ring.rop_mm_s = 30;  // steep on purpose: the velocity has a real downward part
  ring.model = detournay(50, 0.6);
  expect_work_equals_epsilon_volume(ring, 50);
}

TEST(BitLoads, GerbaudWithUnitChamferFactorAlsoSpendsEpsilonPerVolume) {
  Ring ring;
  ring.rop_mm_s = 10;
  GerbaudOptions gerbaud;
  gerbaud.epsilon_MPa = 80;
  gerbaud.chamfer_factor = 1;
  ring.model = gerbaud;
  expect_work_equals_epsilon_volume(ring, 80);
}

TEST(BitLoads, MseEqualsEpsilonWhenTheCuttersRemoveTheWholeHoleSection) {
  Ring ring;
  ring.rop_mm_s = 8;
  ring.model = detournay(50, 0.6);
  const double diameter = 200;
  const double bit_area = pi * diameter * diameter / 4;
  const double speed = std::hypot(ring.spin_rad_s * ring.radius_mm, ring.rop_mm_s);
  // volume rate n A |v| = A_bit ROP: the cutters drill the full hole section.
  ring.section_mm2 = bit_area * ring.rop_mm_s / (ring.cutters * speed);
  double removed = 0;
  const Pose pose = helix_pose(ring, 0.21);
  const StepLoads l = loads_of(ring_forces(ring, pose, 1e-3, &removed), pose,
                                context(diameter, ring.rop_mm_s, ring.spin_rad_s));
  const double expected = l.wob_N / bit_area + ring.spin_rad_s * l.tob_Nmm / (bit_area * ring.rop_mm_s);
  EXPECT_NEAR(l.mse_MPa, expected, 1e-12 * expected);
  EXPECT_NEAR(l.mse_MPa, 50, 1e-9 * 50);
  EXPECT_NEAR(l.doc_per_rev_mm, ring.rop_mm_s * 2 * pi / ring.spin_rad_s, 1e-12);
}

// ---- walk angle ----

TEST(BitLoads, WalkAngleIsWrappedIntoMinusPiPi) {
  // side force toward azimuth -170 deg, build direction +170 deg: 20 deg, not -340 deg.
  const Vec3 toward(std::cos(-170 * deg), std::sin(-170 * deg), 0);
  const std::vector<PartForce> forces{force_at(Vec3(0, 0, 1000) + 200 * toward, Vec3::Zero())};
  const StepLoads l = loads_of(forces, Pose::identity(), context(200, 1, 1, 170 * deg));
  EXPECT_NEAR(l.walk_angle_rad, 20 * deg, 1e-12);
  const StepLoads back = loads_of(forces, Pose::identity(), context(200, 1, 1, -150 * deg));
  EXPECT_NEAR(back.walk_angle_rad, -20 * deg, 1e-12);
}

TEST(BitLoads, WalkAngleOfMinusPiIsReportedAsPi) {
  const std::vector<PartForce> forces{force_at(Vec3(200, 0, 1000), Vec3::Zero())};
  const StepLoads l = loads_of(forces, Pose::identity(), context(200, 1, 1, pi));
  EXPECT_GT(l.walk_angle_rad, 0);
  EXPECT_NEAR(l.walk_angle_rad, pi, 1e-15);
}

TEST(BitLoads, WalkAngleUsesTheSideForceNormalToATiltedBitAxis) {
  // Bit tilted 10 deg about X: its axis is (0, -sin 10, cos 10). A pure axial load plus a side
  // load along the bit's own x (= world X here) walks at 0 deg; taking the world XY part of the
  // whole force instead would give about -40 deg.
  const Pose pose{axis_angle(Vec3::UnitX(), 10 * deg), Vec3(0, 0, -500)};
  const Vec3 axis = pose.rotate(Vec3::UnitZ());
  const std::vector<PartForce> along_x{force_at(1000 * axis + 200 * pose.rotate(Vec3::UnitX()), pose.translation)};
  EXPECT_NEAR(loads_of(along_x, pose, context(200, 1, 1)).walk_angle_rad, 0, 1e-12);
  const std::vector<PartForce> along_y{force_at(1000 * axis + 200 * pose.rotate(Vec3::UnitY()), pose.translation)};
  const StepLoads l = loads_of(along_y, pose, context(200, 1, 1, 30 * deg));
  EXPECT_NEAR(l.walk_angle_rad, 60 * deg, 1e-12);
  EXPECT_NEAR(l.side_force_N, 200, 1e-9);
  EXPECT_NEAR(l.wob_N, 1000, 1e-9);
}

TEST(BitLoads, NoSideForceMeansNoWalk) {
  const std::vector<PartForce> forces{force_at(Vec3(0, 0, 1000), Vec3::Zero())};
  EXPECT_EQ(loads_of(forces, Pose::identity(), context(200, 1, 1, 1.0)).walk_angle_rad, 0);
}

// ---- statistics ----

TEST(Statistics, OneToFour) {
  const Statistics s = statistics({4, 1, 3, 2});
  EXPECT_EQ(s.count, 4u);
  EXPECT_DOUBLE_EQ(s.mean, 2.5);
  EXPECT_DOUBLE_EQ(s.median, 2.5);  // mean of the two middle values
  EXPECT_EQ(s.min, 1);
  EXPECT_EQ(s.max, 4);
  EXPECT_EQ(s.p2p, 3);
}

TEST(Statistics, OddCountMedianIsTheMiddleValue) {
  const Statistics s = statistics({10, -2, 7});
  EXPECT_EQ(s.median, 7);
  EXPECT_DOUBLE_EQ(s.mean, 5);
  EXPECT_EQ(s.p2p, 12);
}

TEST(Statistics, SingleValue) {
  const Statistics s = statistics({-3.5});
  EXPECT_EQ(s.count, 1u);
  EXPECT_EQ(s.mean, -3.5);
  EXPECT_EQ(s.median, -3.5);
  EXPECT_EQ(s.min, -3.5);
  EXPECT_EQ(s.max, -3.5);
  EXPECT_EQ(s.p2p, 0);
}

TEST(Statistics, EmptyIsAllZero) {
  const Statistics s = statistics({});
  EXPECT_EQ(s.count, 0u);
  EXPECT_EQ(s.mean, 0);
  EXPECT_EQ(s.median, 0);
  EXPECT_EQ(s.min, 0);
  EXPECT_EQ(s.max, 0);
  EXPECT_EQ(s.p2p, 0);
}

}  // namespace
}  // namespace bitsim::core
