#pragma once
/// @file sweep.hpp
/// @brief `bitsim sweep`: many parameter sets of one case on the voxel engine, and the merge of
/// the shares (`--shard I/N`) of one sweep run on several machines.
///
/// A sweep folder holds:
/// - `sweep.json`: what was swept (the config, the --set overrides, the grid or the cases file,
///   the number of sets) and the share this folder ran; a rerun into the folder must sweep
///   the same, so it cannot mix two sweeps;
/// - `sets/NNN/`: one results folder per parameter set (core/results/results.hpp), NNN its number in
///   the whole sweep;
/// - `sweep.csv`: one row per set of the share: the number, the parameters, the status (ok,
///   failed, not run), the loads summary, the flag count, the set's folder and, for a set that
///   failed, why.

#include <string>
#include <vector>

#include "core/config/parameter_sets.hpp"
#include "core/run/simulation.hpp"
#include "tools/commands.hpp"

namespace bitsim::tools {

struct SweepArguments {
  CaseArguments case_arguments;     ///< the base case; --set applies to every set
  std::vector<std::string> grid;    ///< --grid KEY=LIST, one axis each
  std::string cases;                ///< --cases FILE, instead of --grid
  std::string shard;                ///< --shard I/N; "" = the whole sweep
  int jobs = 0;                     ///< sets run at once; 0 = one per core
  std::string out;                  ///< "" = results/<config name>-sweep[-shard-I-of-N]
  std::vector<std::string> merge;   ///< --merge DIR...: join these shares instead of running
  bool quiet = false;
};

/// Runs the share's sets not yet complete in the folder (a set is complete when its folder
/// holds a summary.json of the same resolved config), `jobs` at a time, then writes sweep.csv.
/// Every set's config is resolved, and its bit and motion built, before any set runs, so a
/// typo in a key or a value out of range costs nothing.
/// `progress` is told the sets done (a fraction while sets run, from the sets' threads, one call
/// at a time) and asked whether to stop; by default a TerminalProgress of "sets".
/// @throw InputError naming the set and what is wrong; RunError after the last set when a set
///        failed, Cancelled when the sweep was cancelled (Ctrl-C), naming them; a rerun retries
///        those.
void run_sweep(const SweepArguments& arguments, core::ProgressHook* progress = nullptr);

/// Joins the sweep.csv of shares of one sweep into `out`/sweep.csv (set folders are named
/// relative to `out`) with a sweep.json.
/// @throw InputError when a folder is not a sweep folder, the folders hold different sweeps or
///        the same share twice, or sets of the sweep are in none of them.
void merge_sweeps(const std::vector<std::string>& folders, const std::string& out);

/// The sweep.csv columns around the parameters: "set", the keys, then these.
extern const std::vector<std::string> sweep_result_columns;

}  // namespace bitsim::tools
