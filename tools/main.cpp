// bitsim: the command line. Every error is one line on stderr and a non-zero exit code:
// 2 for bad usage or input (config, mesh, value), 1 for a run that failed.
#include <iostream>

#include <CLI/CLI.hpp>

#include "core/base/error.hpp"
#include "tools/huge_pages.hpp"
#include "tools/commands.hpp"

int main(int argc, char** argv) {
  bitsim::tools::restart_with_huge_pages(argv);
  CLI::App app{"bitsim: 3D PDC drill-bit simulator (cutting and rubbing of every part of a bit)"};
  app.set_version_flag("--version", std::string("bitsim ") + BITSIM_VERSION);
  app.require_subcommand(1, 1);
  bitsim::tools::register_bit_command(app);
  bitsim::tools::register_config_command(app);
  bitsim::tools::register_run_commands(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "bitsim: " << e.what() << " (see bitsim --help)\n";
    return 2;
  } catch (const bitsim::core::InputError& e) {
    std::cerr << "bitsim: " << e.what() << "\n";
    return 2;
  } catch (const bitsim::core::Cancelled& e) {
    std::cerr << "bitsim: " << e.what() << "\n";
    return 130;
  } catch (const bitsim::core::RunError& e) {
    std::cerr << "bitsim: " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "bitsim: internal error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
