// `bitsim sweep`: its options; the work is in sweep_run.cpp and sweep_merge.cpp.
#include <memory>

#include <CLI/CLI.hpp>

#include "core/base/error.hpp"
#include "tools/commands.hpp"
#include "tools/sweep.hpp"

namespace bitsim::tools {

void register_sweep_command(CLI::App& app) {
  auto arguments = std::make_shared<SweepArguments>();
  auto* command = app.add_subcommand(
      "sweep", "run many parameter sets of one case on the voxel engine, one results folder each, and sweep.csv");
  add_case_arguments(*command, arguments->case_arguments, false);
  auto* grid = command->add_option("--grid", arguments->grid,
                                   "a swept config key: KEY=a,b,c or KEY=start:stop:count (repeatable; the sets are "
                                   "every combination, the last axis varying fastest)")
                   ->type_name("KEY=LIST")
                   ->allow_extra_args(false);
  auto* cases = command->add_option("--cases", arguments->cases,
                                    "the sets as a CSV file: a header of config keys, one row per set (an empty cell "
                                    "keeps the base value)")
                    ->type_name("FILE")
                    ->check(CLI::ExistingFile);
  grid->excludes(cases);
  command->add_option("--shard", arguments->shard,
                      "run only the I-th of N deterministic shares of the sets (set n is in share (n-1) mod N + 1), "
                      "e.g. one per job of a cluster array; auto: this task's of a Slurm job array "
                      "(SLURM_ARRAY_TASK_ID of SLURM_ARRAY_TASK_COUNT); join them with --merge")
      ->type_name("I/N|auto");
  command->add_option("--jobs", arguments->jobs, "sets run at once (default: one per core)")
      ->check(whole_number_check());
  command->add_option("--out", arguments->out,
                      "sweep folder (default: results/<config name>-sweep, with -shard-I-of-N for a share); "
                      "rerun into it to resume")
      ->type_name("DIR");
  auto* merge = command->add_option("--merge", arguments->merge,
                                    "instead of running: join the sweep.csv of these share folders into --out")
                    ->type_name("DIR...")
                    ->expected(1, CLI::detail::expected_max_vector_size);
  merge->excludes(grid)->excludes(cases);
  command->add_flag("-q,--quiet", arguments->quiet, "no progress bar and no summary on stdout");
  command->callback([arguments]() {
    if (!arguments->merge.empty()) {
      if (!arguments->case_arguments.config.empty() || !arguments->case_arguments.overrides.empty() ||
          !arguments->shard.empty())
        throw core::InputError("sweep --merge: takes share folders and --out only (no CONFIG, --set or --shard)");
      if (arguments->out.empty()) throw core::InputError("sweep --merge: give the merged sweep's folder with --out");
      merge_sweeps(arguments->merge, arguments->out);
      return;
    }
    if (arguments->grid.empty() && arguments->cases.empty())
      throw core::InputError("sweep: give the sets with --grid KEY=LIST (repeatable) or --cases FILE");
    run_sweep(*arguments);
  });
}

}  // namespace bitsim::tools
