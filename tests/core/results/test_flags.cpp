#include "core/results/flags.hpp"

#include <gtest/gtest.h>

namespace bitsim::core {
namespace {

Flag flag(int part, const char* reason, double t0, double t1, double value, const Vec3& at) {
  Flag f;
  f.part = part;
  f.reason = reason;
  f.t0_s = t0;
  f.t1_s = t1;
  f.value = value;
  f.box.extend(at);
  return f;
}

RunResult run_of(const std::vector<std::vector<Flag>>& per_step) {
  RunResult r;
  for (std::size_t k = 0; k < per_step.size(); ++k) {
    StepResult s;
    s.index = k;
    s.t0_s = static_cast<double>(k);
    s.t1_s = static_cast<double>(k + 1);
    s.interactions.flags = per_step[k];
    s.measured = true;
    r.steps.push_back(s);
  }
  return r;
}

TEST(Flags, ConsecutiveStepsOfOnePartAndReasonBecomeOneFlag) {
  const RunResult r = run_of({{flag(3, "near_miss", 0, 1, 0.30, {0, 0, 0})},
                              {flag(3, "near_miss", 1, 2, 0.10, {1, 0, 0}), flag(4, "thin_chip", 1, 2, 0.2, {5, 5, 5})},
                              {flag(3, "near_miss", 2, 3, 0.20, {2, 1, 0})},
                              {},
                              {flag(3, "near_miss", 4, 5, 0.50, {9, 9, 9})}});
  const std::vector<Flag> m = merged_flags(r);
  ASSERT_EQ(m.size(), 3u);
  EXPECT_EQ(m[0].part, 3);
  EXPECT_DOUBLE_EQ(m[0].t0_s, 0);
  EXPECT_DOUBLE_EQ(m[0].t1_s, 3);
  EXPECT_DOUBLE_EQ(m[0].value, 0.10);  // the closest miss
  EXPECT_EQ(m[0].box.min, Vec3(0, 0, 0));
  EXPECT_EQ(m[0].box.max, Vec3(2, 1, 0));
  EXPECT_EQ(m[1].reason, "thin_chip");
  // A step without the flag breaks the run.
  EXPECT_DOUBLE_EQ(m[2].t0_s, 4);
  EXPECT_DOUBLE_EQ(m[2].value, 0.50);
}

// The warm-up's flags are no result's: left out, and a flag running on from the warm-up starts
// with the measured steps.
TEST(Flags, OnlyTheMeasuredStepsFlagsAreKept) {
  RunResult r = run_of({{flag(3, "near_miss", 0, 1, 0.05, {0, 0, 0}), flag(5, "thin_chip", 0, 1, 0.1, {0, 0, 0})},
                        {flag(3, "near_miss", 1, 2, 0.30, {1, 0, 0})},
                        {flag(3, "near_miss", 2, 3, 0.20, {2, 0, 0})}});
  r.steps[0].measured = false;
  const std::vector<Flag> m = merged_flags(r);
  ASSERT_EQ(m.size(), 1u);
  EXPECT_EQ(m[0].part, 3);
  EXPECT_DOUBLE_EQ(m[0].t0_s, 1);
  EXPECT_DOUBLE_EQ(m[0].t1_s, 3);
  EXPECT_DOUBLE_EQ(m[0].value, 0.20);
  EXPECT_EQ(m[0].box.min, Vec3(1, 0, 0));
}

TEST(Flags, DeepContactKeepsTheDeepest) {
  const RunResult r = run_of({{flag(1, "deep_contact", 0, 1, 0.8, {0, 0, 0})}, {flag(1, "deep_contact", 1, 2, 1.2, {0, 0, 0})}});
  const std::vector<Flag> m = merged_flags(r);
  ASSERT_EQ(m.size(), 1u);
  EXPECT_DOUBLE_EQ(m[0].value, 1.2);
}

}  // namespace
}  // namespace bitsim::core
