#pragma once
/// @file case_run.hpp
/// @brief One case on one engine, as simulate, sweep and compare run it: the case a resolved
/// config names, its engine, the stepping loop, the wall time of each phase of the command, and
/// the results folder (core/results/results.hpp).

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/base/wall_clock.hpp"
#include "core/results/results.hpp"
#include "core/run/case.hpp"
#include "core/run/engine.hpp"
#include "core/run/simulation.hpp"
#include "engines/engine_factory.hpp"

namespace bitsim::tools {

/// The results folder a command writes by default: results/<config file's stem><suffix>, or
/// results/default<suffix> for the embedded default case ("" config).
std::string default_results_folder(const std::string& config, const std::string& suffix = "");

/// Checked before a run, so that a folder that cannot hold its results does not waste it.
/// @throw InputError when `folder` exists and is not a folder.
void check_results_folder(const std::string& folder);

/// Builds the case `config` names and drops it: the checks a run would make of its input, for
/// commands that check many cases before running any.
/// @throw InputError as core::Case does.
void check_case(const core::Config& config);

class CaseRun {
public:
  /// The case `config` names on `engine`. `started` is when the command began (the summary's
  /// wall time counts from it).
  /// @throw InputError as core::Case does.
  CaseRun(core::Config config, engines::EngineKind engine,
          core::WallClock::time_point started = core::WallClock::now());

  /// Runs the whole schedule; each phase's wall time is added to the timing. `observer`, when
  /// given, sees the engine's rock as the run goes (run_simulation).
  /// @throw RunError if the engine fails or `progress` cancels the run.
  void run(core::ProgressHook* progress, core::RockObserver* observer = nullptr);

  /// Adds a phase that happened outside run() (an export), for the summary.
  void add_phase(const std::string& name, double seconds) { phases_.emplace_back(name, seconds); }

  /// Writes the results folder (core::write_results, the rubbing map with it unless told not)
  /// and returns the summary written.
  nlohmann::ordered_json write_results(const std::string& folder, bool with_rubbing_map = true) const;
  /// The summary write_results would write, without writing anything.
  nlohmann::ordered_json summary() const;

  const core::Case& run_case() const { return case_; }
  const core::Engine& engine() const { return *engine_; }
  const core::RunResult& result() const { return result_; }

private:
  core::RunTiming timing() const;

  core::WallClock::time_point started_;
  core::Case case_;
  std::unique_ptr<core::Engine> engine_;
  core::RunResult result_;
  std::vector<std::pair<std::string, double>> phases_;
};

}  // namespace bitsim::tools
