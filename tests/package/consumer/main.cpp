// Simulates a few steps of a single cutter through the installed library and prints the steps,
// what the voxel engine removed and the mean WOB; tests/cli/install.sh checks them against
// `bitsim simulate` of the same case.
#include <cstdio>

#include <nlohmann/json.hpp>

#include "core/config/config.hpp"
#include "core/run/simulation.hpp"
#include "engines/engine_factory.hpp"
#include "engines/solid_parts.hpp"

int main() {
  using namespace bitsim;
  const core::Config config = core::resolve_config(
      nlohmann::json::object(), "consumer",
      {"bit.template=single-cutter", "voxel.size=0.5", "run.warmup_revolutions=0", "run.revolutions=0.05"});
  const core::Case c = engines::checked_case(config);
  const auto engine = engines::make_engine(engines::EngineKind::voxel, c.config());
  const core::RunResult run = core::run_simulation(c, *engine);
  double removed_mm3 = 0, wob_n = 0;
  for (const core::StepResult& step : run.steps) {
    for (const core::Interaction& part : step.interactions.parts) removed_mm3 += part.cut.removed_volume_mm3;
    wob_n += step.loads.wob_N;
  }
  std::printf("steps %zu removed_mm3 %.17g mean_wob_n %.17g\n", run.steps.size(), removed_mm3,
              wob_n / static_cast<double>(run.steps.size()));
  return 0;
}
