#include "core/run/steady_hole.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "core/bit/bit_generator.hpp"
#include "core/bit/bit_source.hpp"
#include "core/bit/bit_templates.hpp"
#include "core/config/config.hpp"
#include "core/motion/motion.hpp"
#include "core/base/units.hpp"

namespace bitsim::core {
namespace {

const Bit& default_bit() {
  static const Bit bit = generate_bit(template_design("pdc-8.5in-6blade"));
  return bit;
}

TEST(SteadyHole, EveryCutterTouchesAndNoneCutsIntoTheRock) {
  const SteadyHole hole(default_bit());
  const Bit& bit = default_bit();
  for (const Part& part : bit.parts) {
    if (part.role != PartRole::cutter) continue;
    double least = 1e300;
    for (const Vec3& v : part.mesh.vertices) least = std::min(least, hole.exact_signed_distance(std::hypot(v.x(), v.y()), v.z()));
    // No vertex below the hole surface by more than the sampling resolution's effect.
    EXPECT_GT(least, -0.01) << part.name;
  }
}

TEST(SteadyHole, WallStandsAtTheReachRadius) {
  // Regression: the last radial bin once drew a slanted wall 0.02 mm inside the reach radius,
  // which every gauge pad then read as interference.
  const SteadyHole hole(default_bit());
  EXPECT_NEAR(hole.reach_radius_mm(), 107.95, 1e-9);
  for (double z : {30.0, 40.0, 60.0}) {
    EXPECT_NEAR(hole.exact_signed_distance(hole.reach_radius_mm(), z), 0.0, 1e-9) << z;
    EXPECT_NEAR(hole.exact_signed_distance(107.45, z), 0.5, 1e-9) << z;
    EXPECT_NEAR(hole.exact_signed_distance(108.45, z), -0.5, 1e-9) << z;
  }
}

TEST(SteadyHole, WallGoesOnAboveItsTop) {
  // Regression: above the wall top the distance was taken to the wall's top end, so it jumped
  // from +d to -d across the reach radius there, in the rock the engines build up to that top.
  for (const SteadyHole& hole : {SteadyHole(default_bit()), SteadyHole(default_bit(), {}, {0.05, 0, 2.0})}) {
    const double reach = hole.reach_radius_mm();
    for (double above : {0.3, 1.0, 1.9}) {
      const double z = hole.wall_top_mm() + above;
      EXPECT_NEAR(hole.signed_distance(reach - 0.5, z), 0.5, 0.01) << above;
      EXPECT_NEAR(hole.signed_distance(reach + 0.5, z), -0.5, 0.01) << above;
    }
  }
}

TEST(SteadyHole, TableAgreesWithTheExactDistanceNearTheSurface) {
  const SteadyHole exact(default_bit());
  const SteadyHole table(default_bit(), {}, {0.05, 0, 2.0});
  for (double r = 0.3; r < 107.9; r += 3.7) {
    const double z = exact.bottom_z(r);
    for (double dz : {-0.6, -0.2, 0.0, 0.3, 0.7}) {
      EXPECT_NEAR(table.signed_distance(r, z + dz), exact.exact_signed_distance(r, z + dz), 0.01)
          << "r " << r << " dz " << dz;
    }
  }
  // Beyond the cap the table answers +-cap with the right sign.
  EXPECT_DOUBLE_EQ(table.signed_distance(50, exact.bottom_z(50) - 10), -2.0);
  EXPECT_DOUBLE_EQ(table.signed_distance(50, exact.bottom_z(50) + 10), 2.0);
}


// How near each cutter comes to the steady hole of `overrides`' motion over `revolutions` of the
// bit, sampled at `samples` times, the advance taken back up the hole: the least signed distance
// of each cutter's vertices (negative: into the rock).
std::vector<double> closest_approach(const std::vector<std::string>& overrides, double revolutions, int samples) {
  const Config config = resolve_config(nlohmann::json::object(), "test", overrides);
  const Bit bit = load_bit(config.bit);
  const auto motion = make_motion(config.motion, bit);
  const SteadyHole hole = steady_hole_of(bit, *motion, {0.05, 0, 3.0});
  const Vec3 up = motion->steady_state()->hole_to_world.rotate(Vec3::UnitZ());
  const Pose world_to_frame = hole.frame_to_world().inverse();
  const double duration = revolutions * 2 * pi / motion->spin_rate_rad_s();
  std::vector<double> closest(bit.cutters.size(), 1e300);
  for (int i = 0; i < samples; ++i) {
    const double t = duration * i / samples;
    const Pose pose = motion->pose(t);
    for (const Part& part : bit.parts) {
      if (part.role != PartRole::cutter) continue;
      double& least = closest[static_cast<std::size_t>(part.cutter)];
      for (const Vec3& v : part.mesh.vertices)
        least = std::min(least, hole.signed_distance(world_to_frame.apply(pose.apply(v) + motion->rop_mm_s() * t * up)));
    }
  }
  return closest;
}

// No cutter of the default bit cuts into the hole over the motion's phases, and every cutter
// comes to it (`every` cutter, where the bit turns on its own axis) or one does (where the bit is
// carried round unturned, the others following in its track): the hole is what the motion's
// periodic part sweeps. Returns how near each came.
std::vector<double> expect_hole_swept(const std::vector<std::string>& overrides, double revolutions, int samples,
                                      bool every, double touching_mm) {
  const std::vector<double> closest = closest_approach(overrides, revolutions, samples);
  for (std::size_t c = 0; c < closest.size(); ++c) {
    EXPECT_GT(closest[c], -0.02) << "cutter " << c + 1 << " cuts into the rock";
    if (every) {
      EXPECT_LT(closest[c], touching_mm) << "cutter " << c + 1 << " never comes to the rock";
    }
  }
  EXPECT_LT(*std::min_element(closest.begin(), closest.end()), touching_mm);
  return closest;
}

// The bend leans the bit's top back toward the hole axis: of the cutters on the gauge line, the
// lowest cuts the wall and each one higher stands back from it by its height above that one
// times the sine of the bend; every other cutter comes to the hole.
TEST(SteadyHole, ARotatingBentMotorsHoleIsWhatItsHousingAndRotorSweep) {
  const std::vector<double> closest = closest_approach({"motion.type=motor"}, 12, 3000);
  const Bit& bit = default_bit();
  double lowest_gauge = 1e300;
  for (const Cutter& c : bit.cutters)
    if (c.profile_angle_rad > 89.9 * deg) lowest_gauge = std::min(lowest_gauge, c.face_centre.z());
  for (std::size_t c = 0; c < closest.size(); ++c) {
    const Cutter& cutter = bit.cutters[c];
    EXPECT_GT(closest[c], -0.02) << "cutter " << c + 1 << " cuts into the rock";
    const double back = cutter.profile_angle_rad > 89.9 * deg ? (cutter.face_centre.z() - lowest_gauge) * std::sin(1 * deg) : 0.0;
    EXPECT_NEAR(closest[c], back, 0.02) << "cutter " << c + 1;
  }
}

TEST(SteadyHole, ASlidingMotorsHoleIsItsTiltedBitsOwn) {
  expect_hole_swept({"motion.type=motor", "motion.string_rpm=0"}, 1, 360, true, 0.02);
}

TEST(SteadyHole, AMotorWhoseRotorStandsCarriesItsBitRound) {
  expect_hole_swept({"motion.type=motor", "motion.motor_rpm=0"}, 1, 360, false, 0.02);
}

TEST(SteadyHole, AWhirlsHoleIsWhatItsOrbitSweeps) {
  expect_hole_swept({"motion.type=whirl", "motion.whirl_radius=3", "motion.whirl_rate=-240"}, 12, 3000, true, 0.1);
  // Forward whirl at the bit's own speed: the bit does not turn relative to its orbit.
  expect_hole_swept({"motion.type=whirl", "motion.whirl_radius=3", "motion.whirl_rate=120"}, 1, 360, false, 0.02);
}

TEST(SteadyHole, ATiltedBitPointingTheHoleTurnsOnItsOwnAxis) {
  expect_hole_swept({"motion.type=build", "motion.tilt=2"}, 1, 360, true, 0.02);
}

TEST(SteadyHole, AMotorsWallStandsAtTheBitsReachPlusItsEccentricity) {
  // Bend 1 deg at 300 mm: eccentricity 5.24 mm at the face; the bend leans the bit's top back
  // toward the hole axis, taking the gauge (at most 35 mm above the face) in by up to 0.6 mm.
  const Config config = resolve_config(nlohmann::json::object(), "test", {"motion.type=motor"});
  const Bit bit = load_bit(config.bit);
  const SteadyHole hole = steady_hole_of(bit, *make_motion(config.motion, bit), {});
  const double eccentricity = 300 * std::sin(1 * deg);
  EXPECT_LT(hole.reach_radius_mm(), 107.95 + eccentricity);
  EXPECT_GT(hole.reach_radius_mm(), 107.95 + eccentricity - 35 * std::sin(1 * deg));
}

TEST(SteadyHole, ATiltedBitsWallRisesAlongTheHolesAxis) {
  // 2 deg of tilt: 50 mm up the wall from where it starts to lean, the wall is 1.75 mm over.
  const Config config = resolve_config(nlohmann::json::object(), "test", {"motion.type=build", "motion.tilt=2"});
  const Bit bit = load_bit(config.bit);
  const auto motion = make_motion(config.motion, bit);
  const SteadyHole hole = steady_hole_of(bit, *motion, {});
  const Vec3 up = motion->steady_state()->hole_to_world.rotate(Vec3::UnitZ());
  const Pose& to_world = hole.frame_to_world();
  // A point on the wall where it starts to lean, moved 50 mm up the hole's axis, stays on it.
  double from = -1e300;
  for (const Vec2& p : hole.polyline())
    if (p.x() == hole.reach_radius_mm() && p.y() < hole.wall_top_mm()) from = std::max(from, p.y());
  for (double azimuth : {0.0, 1.0, 2.5, 4.0}) {
    const Vec3 wall(hole.reach_radius_mm() * std::cos(azimuth), hole.reach_radius_mm() * std::sin(azimuth), from);
    const Vec3 higher = to_world.inverse().apply(to_world.apply(wall) + 50 * up);
    EXPECT_NEAR(hole.signed_distance(higher), 0.0, 0.01) << azimuth;
    EXPECT_GT((higher - wall - Vec3(0, 0, higher.z() - wall.z())).norm(), 1.7);
  }
}

}  // namespace
}  // namespace bitsim::core
