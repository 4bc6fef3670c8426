#include "core/motion/schedule.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace bitsim::core {
namespace {

constexpr double two_pi = 2 * pi;

// Uniform steps of `dt` from 0 to `t_end` (the last one adjusted to land on t_end exactly).
std::vector<double> uniform_times(double t_end, std::size_t steps) {
  std::vector<double> times(steps + 1);
  for (std::size_t k = 0; k <= steps; ++k) times[k] = t_end * static_cast<double>(k) / static_cast<double>(steps);
  return times;
}

// Whole steps, as a double: a count too large for memory is still counted, to be refused.
double whole_steps(double amount, double per_step) { return std::max(0.0, std::round(amount / per_step)); }

// Largest distance from the chord midpoint to the true midpoint, over points within `radius`
// of the B origin: the origin's own deviation plus `radius` times the deviation of the
// rotation (operator norm bounded by the Frobenius norm).
double midpoint_deviation(const Motion& motion, double t0, double t1, double radius) {
  const Pose a = motion.pose(t0), b = motion.pose(t1), m = motion.pose(0.5 * (t0 + t1));
  const double origin = (m.translation - 0.5 * (a.translation + b.translation)).norm();
  const double rotation = (m.matrix() - 0.5 * (a.matrix() + b.matrix())).norm();
  return origin + radius * rotation;
}

}  // namespace

StepPlan plan_steps(const Motion& motion, const RunOptions& run) {
  assert(run.step_rad > 0 && run.step_mm > 0);
  const double spin = motion.spin_rate_rad_s();
  if (motion.type() == MotionType::linear || (motion.type() == MotionType::table && spin <= 0)) {
    // Stepped by distance: the speed is the mean speed of the B origin over the motion.
    const double duration = motion.duration_s();
    const double travel = (motion.pose(duration).translation - motion.pose(0).translation).norm();
    return {std::max(1.0, whole_steps(travel, run.step_mm)), duration, 0};
  }
  const double warm = whole_steps(two_pi * run.warmup_revolutions, run.step_rad);
  const double measured = std::max(1.0, whole_steps(two_pi * run.revolutions, run.step_rad));
  const double dt = run.step_rad / spin;
  if (motion.type() == MotionType::table) {
    const double total = std::max(1.0, std::floor(motion.duration_s() / dt));
    return {total, total * dt, std::min(warm, total - 1)};
  }
  return {warm + measured, (warm + measured) * dt, warm};
}

Schedule make_schedule(const Motion& motion, const RunOptions& run) {
  const StepPlan plan = plan_steps(motion, run);
  Schedule s;
  s.times_s = uniform_times(plan.end_time_s, static_cast<std::size_t>(plan.steps));
  s.first_measured_step = static_cast<std::size_t>(plan.warmup_steps);
  return s;
}

int substep_count(const Motion& motion, double t0_s, double t1_s, double radius_mm,
                  double tolerance_mm) {
  assert(t1_s > t0_s && tolerance_mm > 0);
  // The sagitta of a smooth path shrinks with the square of the substep length, so one
  // measurement over the whole step predicts the count; it is then confirmed on the first
  // substep and increased while that one is still out of tolerance.
  const double whole = midpoint_deviation(motion, t0_s, t1_s, radius_mm);
  int n = std::max(1, static_cast<int>(std::ceil(std::sqrt(whole / tolerance_mm))));
  constexpr int max_substeps = 1 << 16;
  while (n < max_substeps) {
    const double dt = (t1_s - t0_s) / n;
    bool ok = true;
    for (int i = 0; i < n && ok; i += std::max(1, n / 4)) {
      ok = midpoint_deviation(motion, t0_s + i * dt, t0_s + (i + 1) * dt, radius_mm) <= tolerance_mm;
    }
    if (ok) break;
    n = n + std::max(1, n / 2);
  }
  return std::min(n, max_substeps);
}

}  // namespace bitsim::core
