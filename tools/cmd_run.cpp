// The subcommands that use results or run an engine: simulate, sweep, refine, compare and report,
// each in its own cmd_*.cpp.
#include <filesystem>
#include <iostream>

#include <CLI/CLI.hpp>

#include "core/config/config.hpp"
#include "core/base/error.hpp"
#include "tools/commands.hpp"

namespace bitsim::tools {

void not_in_this_build(const std::string& command, const std::string& missing) {
  throw core::RunError(command + ": " + missing + " is not part of this build yet; its input was checked and is valid");
}

void register_run_commands(CLI::App& app) {
  register_simulate_command(app);
  register_sweep_command(app);
  register_refine_command(app);
  register_compare_command(app);
  register_report_command(app);
}

}  // namespace bitsim::tools
