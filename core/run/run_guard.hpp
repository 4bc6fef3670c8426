#pragma once
/// @file run_guard.hpp
/// @brief Refusing, before anything is allocated, a run that could not finish: its steps'
/// results and the engine's rock, estimated from the config and the bit, against
/// `run.max_memory` (by default the memory available when the run starts).

#include "core/motion/schedule.hpp"
#include "core/run/case.hpp"
#include "core/run/engine.hpp"
#include "core/run/run_reach.hpp"

namespace bitsim::core {

/// Bytes this process may still take: the least of the machine's available memory
/// (MemAvailable), its cgroup's limit less its use, and its address-space limit (ulimit -v).
double available_memory_bytes();

/// The memory the results of `steps` steps of `bit` take, bytes.
double step_results_bytes(const Bit& bit, double steps);

/// @throw InputError naming the keys at fault and the estimate against the limit, for a run of
///        `plan` whose results, or whose engine's rock over `reach`, would exceed it.
void check_run_fits(const Case& c, const Engine& engine, const StepPlan& plan, const RunReach& reach);

}  // namespace bitsim::core
