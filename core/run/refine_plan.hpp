#pragma once
/// @file refine_plan.hpp
/// @brief How `refine` answers a voxel result's flags with exact runs (docs/screening.md,
/// "refine"): which runs, each over which box, time window and parts, and which flags each
/// answers; and how much each flag could move the loads, to refine the ones that matter first.

#include <cstddef>
#include <string>
#include <vector>

#include "core/physics/interaction.hpp"
#include "core/run/case.hpp"
#include "core/run/simulation.hpp"

namespace bitsim::core {

/// One exact run of a plan: the rock in `box` (empty: the whole rock) over [t0, t1], measuring
/// `parts` (indices into Bit::parts), answering `flags` (indices into the flag list).
struct ExactRunPlan {
  Box box;
  double t0_s = 0, t1_s = 0;
  std::vector<int> parts;
  std::vector<std::size_t> flags;
};

/// Region runs: the flags of one part whose time windows overlap or touch answered together, in
/// one run over their windows' union and their boxes' union grown by `margin_mm`. Every flag is
/// in exactly one run; runs in order of their first flag.
std::vector<ExactRunPlan> region_runs(const std::vector<Flag>& flags, double margin_mm);

/// One run over the whole rock and the flags' whole time span, measuring every flagged part.
ExactRunPlan whole_run(const std::vector<Flag>& flags);

/// From this many region runs on, one whole run costs less: on the default bit a flag's region
/// run takes 1 – 60 s (22 s on average) against 336 s for the whole case measuring every part
/// (bench/README.md, "refine").
constexpr std::size_t whole_run_from_regions = 12;

/// How much a flag could move the bit's loads, and on what that rests.
struct FlagEffect {
  double force_N = 0;    ///< the part's force
  double torque_Nm = 0;  ///< its torque about the bit axis
  std::string basis;     ///< how it was estimated
};

/// The effect of `flag` on a run of `c` (`voxel`, with every part's records): for a flag with a
/// voxel reading (a cut, a contact), the largest force of the part over the flag's steps and its
/// torque about the bit axis at that step; for a near miss, which reads no force, the Hertz force
/// (the rock's contact model) of a contact as deep as the voxels (`voxel_mm`) cannot tell from
/// clearance (contact_resolution_voxels) over the flag box's largest face, and its friction's
/// largest torque at the box's centre.
FlagEffect flag_effect(const Flag& flag, const Case& c, const RunResult& voxel, double voxel_mm);

/// The indices of the `k` flags of largest effect (force, then torque, then order), ascending.
std::vector<std::size_t> top_flags(const std::vector<FlagEffect>& effects, std::size_t k);

}  // namespace bitsim::core
