#pragma once
/// @file commands.hpp
/// @brief The subcommands of `bitsim`, each registered on the CLI11 app by its own file.
/// A command's run function returns the process exit code; input errors propagate as
/// core::InputError (exit 2) and run failures as core::RunError (exit 1), caught in main.

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/config/config.hpp"

namespace CLI {
class App;
class Validator;
}

namespace bitsim::tools {

/// Options every case-running subcommand shares.
struct CaseArguments {
  std::string config;                 ///< config file; empty = the embedded default case
  std::vector<std::string> overrides; ///< --set KEY=VALUE, in order
  /// A config given as JSON instead of a file (the Python module's dict), named `config` in
  /// messages; null = none. Its relative file paths are taken from the working folder.
  nlohmann::json inline_config;

  /// The resolved config these arguments name, with `extra` overrides after their own.
  /// @throw InputError as core::load_config.
  core::Config load(const std::vector<std::string>& extra = {}) const;
};

void register_bit_command(CLI::App& app);
void register_config_command(CLI::App& app);
void register_run_commands(CLI::App& app);  ///< simulate, sweep, refine, compare, report
void register_simulate_command(CLI::App& app);  ///< called by register_run_commands
void register_sweep_command(CLI::App& app);     ///< called by register_run_commands
void register_compare_command(CLI::App& app);   ///< called by register_run_commands
void register_refine_command(CLI::App& app);    ///< called by register_run_commands
void register_report_command(CLI::App& app);    ///< called by register_run_commands

/// Adds the CONFIG positional and --set to `command`.
void add_case_arguments(CLI::App& command, CaseArguments& arguments, bool config_required);

/// The check of an option that counts something (sets at once, flags, steps): a whole number
/// >= 1, else "must be a whole number >= 1 (got X)" (CLI11's own PositiveNumber names no such
/// rule, only the range of a double).
CLI::Validator whole_number_check();

/// The files an export option takes.
enum class ExportFormats {
  mesh,         ///< the mesh formats of core/mesh/mesh_io.hpp (mesh_file_extensions)
  mesh_or_vdb,  ///< those, or an OpenVDB grid file (.vdb)
};

/// The check CLI11 runs on an export option while parsing, before any work, so a typo costs
/// nothing and exits 2: the extension (any case) must be one of `formats` and the path must not
/// be a folder. (A missing folder is not checked: a command may create it, e.g. its results
/// folder.) Its description ("{.stl,.obj,...}") shows in --help; give the option type_name FILE.
CLI::Validator export_file_check(ExportFormats formats);

/// The export extensions of `formats` for help texts: ".stl, .obj, .ply or .vtk".
std::string export_extensions_text(ExportFormats formats);

/// Throws RunError (exit 1) for a command that needs what this build lacks, once its input has
/// been checked: "<command>: <missing> is not part of this build yet; its input was checked ...".
[[noreturn]] void not_in_this_build(const std::string& command, const std::string& missing);

}  // namespace bitsim::tools
