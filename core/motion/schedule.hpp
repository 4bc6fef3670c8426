#pragma once
/// @file schedule.hpp
/// @brief The time steps of a run (docs/motions.md, "Steps") and their substeps.

#include <cstddef>
#include <vector>

#include "core/motion/motion.hpp"

namespace bitsim::core {

struct RunOptions {
  double warmup_revolutions = 1;   ///< revolutions simulated before measuring (rotating motions)
  double revolutions = 1;          ///< measured revolutions (rotating motions)
  double step_rad = deg;           ///< bit rotation per step (run.step_deg)
  double step_mm = 0.25;           ///< travel per step of a non-rotating motion (linear)
  double max_memory_gb = 0;        ///< largest run to start (core/run/run_guard.hpp); 0: the memory available
};

/// Step k spans [times_s[k], times_s[k+1]].
struct Schedule {
  std::vector<double> times_s;
  std::size_t first_measured_step = 0;

  std::size_t step_count() const { return times_s.empty() ? 0 : times_s.size() - 1; }
  bool measured(std::size_t step) const { return step >= first_measured_step; }
};

/// Steps of `run` along `motion`. Rotating motions: steps of step_rad of bit rotation over
/// warm-up plus measured revolutions (both rounded to whole steps). `linear`: steps of step_mm
/// over the whole pass, all measured. `table`: steps of step_rad at the table's spin rate (or
/// step_mm / table speed when it does not turn) over its whole duration, measured after the
/// warm-up revolutions.
Schedule make_schedule(const Motion& motion, const RunOptions& run);

/// The number of steps make_schedule gives, and the time they end at, worked out without making
/// them (a run of 10^14 steps is refused from these, not run out of memory).
struct StepPlan {
  double steps = 0;
  double end_time_s = 0;
  double warmup_steps = 0;  ///< the first measured step
};
StepPlan plan_steps(const Motion& motion, const RunOptions& run);

/// Number of equal substeps of [t0, t1] such that no point of the bit within `radius_mm` of the
/// B origin strays more than `tolerance_mm` from the straight chord between consecutive
/// substep positions (the sagitta of its path). At least 1.
int substep_count(const Motion& motion, double t0_s, double t1_s, double radius_mm,
                  double tolerance_mm);

}  // namespace bitsim::core
