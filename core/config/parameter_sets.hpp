#pragma once
/// @file parameter_sets.hpp
/// @brief The parameter sets of a sweep: a grid (the cartesian product of `--grid KEY=LIST`
/// axes) or the rows of a cases CSV, each set a list of config overrides (config.hpp), and the
/// deterministic shares (`--shard I/N`) that spread one sweep over several machines.

#include <cstddef>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace bitsim::core {

/// One axis of a grid: a config key (dotted path) and the values it takes, as override text.
struct ParameterAxis {
  std::string key;
  std::vector<std::string> values;
};

/// Parses "KEY=LIST". LIST is `a,b,c` (values as written) or `start:stop:count` (count values
/// evenly spaced from start to stop, both included; start and stop may carry the same unit,
/// "0.2mm:0.5mm:4"). Numbers are written back in the shortest form that reads back the same
/// after rounding to 12 significant digits, so 0.1:0.3:3 gives 0.1, 0.2, 0.3.
/// @throw InputError naming the argument: no '=', an empty key or value, a malformed range,
///        a count below 1 (or 1 with start != stop), mixed units.
ParameterAxis parse_grid_axis(const std::string& argument);

/// One parameter set: its number within the whole sweep (1-based, the same whatever the share
/// that runs it) and its overrides in axis (or column) order.
struct ParameterSet {
  std::size_t number = 0;
  std::vector<std::pair<std::string, std::string>> values;  ///< key, value as override text

  /// "key=value" overrides, for load_config.
  std::vector<std::string> overrides() const;
  /// "motion.rpm=120, motion.rop=20" for messages.
  std::string description() const;
};

/// The cartesian product of `axes`, the last axis varying fastest, numbered from 1.
/// @throw InputError when no axis is given or a key appears on two axes.
std::vector<ParameterSet> grid_sets(const std::vector<ParameterAxis>& axes);

/// The rows of a cases CSV (csv.hpp): the header names the config keys, each row is a set, an
/// empty cell leaves that key at the base config's value.
/// @throw InputError naming the file (and line) for a malformed file or one with no rows.
std::vector<ParameterSet> case_sets(const std::string& path);

/// The I-th of N deterministic shares of a sweep's sets (1 <= index <= count).
struct Shard {
  std::size_t index = 1;
  std::size_t count = 1;

  /// Set n belongs to share ((n - 1) mod count) + 1: round robin, so shares of a grid whose
  /// slow axis changes the cost of a run (revolutions, step) still take alike time.
  bool holds(const ParameterSet& set) const { return (set.number - 1) % count == index - 1; }
  /// "2/8"
  std::string text() const;
};

/// Parses "I/N", or "auto": the share of this task of a Slurm job array (slurm_array_shard with
/// the process's environment). @throw InputError unless 1 <= I <= N, or for "auto" outside an array.
Shard parse_shard(const std::string& text);

/// The share of this task of a Slurm job array, from what Slurm sets in each task's environment
/// (`environment` looks a name up, null when unset): SLURM_ARRAY_TASK_COUNT shares, this one the
/// ((SLURM_ARRAY_TASK_ID - SLURM_ARRAY_TASK_MIN) / SLURM_ARRAY_TASK_STEP + 1)-th (MIN 1 and
/// STEP 1 when unset), so that --array=1-10, 0-9 and 1-19:2 all give shares 1 to N.
/// @throw InputError naming the variable that is missing or does not fit.
Shard slurm_array_shard(const std::function<const char*(const char*)>& environment);

}  // namespace bitsim::core
