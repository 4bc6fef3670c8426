// `bitsim report`: the interpretation page of one or more results folders (report/).
#include <filesystem>
#include <iostream>

#include <CLI/CLI.hpp>

#include "core/base/error.hpp"
#include "report/report_figures.hpp"
#include "report/report_page.hpp"
#include "tools/commands.hpp"

namespace bitsim::tools {

void register_report_command(CLI::App& app) {
  auto folders = std::make_shared<std::vector<std::string>>();
  auto out = std::make_shared<std::string>("report");
  auto* command = app.add_subcommand(
      "report", "one self-contained page (index.html) and its data (report.json) for results or sweep folders");
  command->add_option("folders", *folders, "results folders (side by side) or sweep folders (rubbing curves)")->required();
  command->add_option("--out", *out, "the report's folder (default: report)")->type_name("DIR");
  auto no_figures = std::make_shared<bool>(false);
  command->add_flag("--no-figures", *no_figures, "do not draw the charts as PNG files in DIR/figures");
  command->callback([folders, out, no_figures]() {
    const bool figures = !*no_figures;
    for (const std::string& folder : *folders)
      if (!std::filesystem::is_directory(folder)) throw core::InputError(folder + ": no such results folder");
    report::write_report(*folders, *out);
    std::cout << "wrote " << *out << "/index.html and " << *out << "/report.json\n";
    if (figures)
      std::cout << report::write_figures(*out) << "\n";
    else
      report::remove_figures(*out);
  });
}

}  // namespace bitsim::tools
