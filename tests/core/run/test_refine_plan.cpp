// refine's plan (core/run/refine_plan.hpp): which exact runs answer which flags, and how much a
// flag could move the loads, on hand-made flags and runs.
#include "core/run/refine_plan.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "core/base/units.hpp"
#include "core/physics/forces.hpp"
#include "tests/core/fake_rotary.hpp"
#include "tests/core/box_bits.hpp"

namespace bitsim::core {
namespace {

Flag flag(int part, const char* reason, double t0, double t1, const Vec3& lo, const Vec3& hi) {
  Flag f;
  f.part = part;
  f.reason = reason;
  f.t0_s = t0;
  f.t1_s = t1;
  f.box.extend(lo);
  f.box.extend(hi);
  return f;
}

TEST(RefinePlan, AChainOfOnePartsFlagsIsOneRegionRun) {
  const std::vector<Flag> flags = {
      flag(2, "near_miss", 0.0, 0.1, {0, 0, 0}, {1, 1, 1}),
      flag(5, "thin_chip", 0.0, 0.2, {10, 0, 0}, {11, 1, 1}),
      flag(2, "thin_contact", 0.1, 0.3, {2, 0, 0}, {3, 1, 1}),  // touches the first: joins it
      flag(2, "near_miss", 0.5, 0.6, {0, 0, 0}, {1, 1, 1}),     // after a gap: a run of its own
  };
  const std::vector<ExactRunPlan> runs = region_runs(flags, 0.5);
  ASSERT_EQ(runs.size(), 3u);
  EXPECT_EQ(runs[0].flags, (std::vector<std::size_t>{0, 2}));
  EXPECT_EQ(runs[0].parts, std::vector<int>{2});
  EXPECT_DOUBLE_EQ(runs[0].t0_s, 0.0);
  EXPECT_DOUBLE_EQ(runs[0].t1_s, 0.3);
  EXPECT_EQ(runs[0].box.min, Vec3(-0.5, -0.5, -0.5));
  EXPECT_EQ(runs[0].box.max, Vec3(3.5, 1.5, 1.5));
  EXPECT_EQ(runs[1].flags, std::vector<std::size_t>{1});
  EXPECT_EQ(runs[2].flags, std::vector<std::size_t>{3});
  // Every flag in exactly one run.
  std::vector<int> seen(flags.size(), 0);
  for (const ExactRunPlan& run : runs)
    for (const std::size_t f : run.flags) ++seen[f];
  for (const int count : seen) EXPECT_EQ(count, 1);

  const ExactRunPlan whole = whole_run(flags);
  EXPECT_TRUE(whole.box.empty());
  EXPECT_EQ(whole.parts, (std::vector<int>{2, 5}));
  EXPECT_EQ(whole.flags, (std::vector<std::size_t>{0, 1, 2, 3}));
  EXPECT_DOUBLE_EQ(whole.t0_s, 0.0);
  EXPECT_DOUBLE_EQ(whole.t1_s, 0.6);
}

// Part 0 a cutter, part 1 a gauge pad, on a bit turning about -z.
struct Turning {
  Case run_case;
  RunResult run;

  static Bit bit() {
    return test::box_bit({{{44, 0, 0}, {0, 1, 0}, {40, -2, -4}, {48, 2, 4}}}, {{{50, -5, 10}, {55, 5, 40}}}, 110);
  }

  static Config one_rock() {
    Config config;
    config.rock.layers = {RockLayer{}};
    return config;
  }

  // The cutter bears (0, 100 (k + 1), -50) N at (44, 0, 0) on step k of 4.
  Turning() : run_case(one_rock(), bit(), std::make_unique<test::FakeRotary>()) {
    for (std::size_t k = 0; k < 4; ++k) {
      StepResult s;
      s.index = k;
      s.t0_s = 0.1 * static_cast<double>(k);
      s.t1_s = 0.1 * static_cast<double>(k + 1);
      s.measured = true;
      s.pose.translation = Vec3(0, 0, -1);
      s.interactions.parts.resize(2);
      s.forces.resize(2);
      s.forces[0].force_N = Vec3(0, 100.0 * static_cast<double>(k + 1), -50);
      s.forces[0].point = Vec3(44, 0, -1);
      run.steps.push_back(s);
    }
  }
};

TEST(RefinePlan, ACutFlagCouldMoveTheLoadsByItsPartsLargestForce) {
  const Turning t;
  // Steps 1 and 2 (t in [0.1, 0.3]): the largest force is step 2's.
  const FlagEffect e = flag_effect(flag(0, "thin_chip", 0.1, 0.3, {40, -2, -4}, {48, 2, 4}), t.run_case, t.run, 0.25);
  EXPECT_NEAR(e.force_N, std::hypot(300.0, 50.0), 1e-9);
  EXPECT_NEAR(e.torque_Nm, 44 * 300.0 / 1000, 1e-9);  // the force's y part at 44 mm from the axis
}

TEST(RefinePlan, ANearMissCouldMoveThemByAContactTheVoxelsCannotSee) {
  const Turning t;
  const Flag miss = flag(1, "near_miss", 0.0, 0.4, {54, -5, 10}, {55, 5, 40});  // the pad's outer face: 10 x 30 mm
  const FlagEffect e = flag_effect(miss, t.run_case, t.run, 0.25);
  const HertzOptions& model = t.run_case.rock().layers.front().contact;
  const double depth = contact_resolution_voxels * 0.25;
  const double expected = 4.0 / 3.0 * model.young_MPa / (1 - model.poisson * model.poisson) * std::sqrt(300.0 / pi) * depth;
  EXPECT_NEAR(e.force_N, expected, 1e-9 * expected);
  EXPECT_NEAR(e.torque_Nm, model.friction * expected * 54.5 / 1000, 1e-9 * expected);
}

TEST(RefinePlan, TheTopFlagsAreThoseOfLargestForceThenTorque) {
  const std::vector<FlagEffect> effects = {{10, 1, ""}, {30, 0, ""}, {10, 5, ""}, {0, 0, ""}};
  EXPECT_EQ(top_flags(effects, 2), (std::vector<std::size_t>{1, 2}));
  EXPECT_EQ(top_flags(effects, 9), (std::vector<std::size_t>{0, 1, 2, 3}));
}

}  // namespace
}  // namespace bitsim::core
