// One case on one engine (case_run.hpp).
#include "tools/case_run.hpp"

#include <filesystem>

#include "core/base/error.hpp"
#include "engines/solid_parts.hpp"

namespace bitsim::tools {

using core::seconds_since;
using Clock = core::WallClock;

std::string default_results_folder(const std::string& config, const std::string& suffix) {
  const std::string stem = config.empty() ? "default" : std::filesystem::path(config).stem().string();
  return (std::filesystem::path("results") / (stem + suffix)).string();
}

void check_results_folder(const std::string& folder) {
  std::error_code error;
  if (std::filesystem::exists(folder, error) && !std::filesystem::is_directory(folder, error))
    throw core::InputError(folder + ": exists and is not a folder; choose another --out");
}

void check_case(const core::Config& config) { (void)engines::checked_case(config); }

CaseRun::CaseRun(core::Config config, engines::EngineKind engine, Clock::time_point started)
    : started_(started), case_(engines::checked_case(std::move(config))), engine_(engines::make_engine(engine, case_.config())) {
  phases_.emplace_back("setup", seconds_since(started_));
}

void CaseRun::run(core::ProgressHook* progress, core::RockObserver* observer) {
  result_ = core::run_simulation(case_, *engine_, progress, observer);
  for (auto& phase : core::run_phases(result_)) phases_.push_back(std::move(phase));
}

nlohmann::ordered_json CaseRun::write_results(const std::string& folder, bool with_rubbing_map) const {
  return core::write_results(folder, case_, result_, timing(), with_rubbing_map);
}

nlohmann::ordered_json CaseRun::summary() const { return core::summary_json(case_, result_, timing()); }

core::RunTiming CaseRun::timing() const { return {seconds_since(started_), phases_}; }

}  // namespace bitsim::tools
