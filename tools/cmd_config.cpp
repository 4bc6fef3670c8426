// `bitsim config`: the resolved config of a case, or the reference of every key.
#include <iostream>

#include <CLI/CLI.hpp>

#include "core/config/config.hpp"
#include "core/config/config_schema.hpp"
#include "tools/commands.hpp"

namespace bitsim::tools {

void register_config_command(CLI::App& app) {
  auto arguments = std::make_shared<CaseArguments>();
  auto reference = std::make_shared<bool>(false);
  auto* command = app.add_subcommand("config", "print the resolved config (every key, defaults filled in, config units)");
  add_case_arguments(*command, *arguments, false);
  command->add_flag("--reference", *reference, "print the table of every config key, and of the units a quantity may be given in, instead (Markdown)");
  auto json_schema = std::make_shared<bool>(false);
  command->add_flag("--json-schema", *json_schema, "print a JSON Schema of config files instead, for editors to complete and check them")
      ->excludes(command->get_option("--reference"));
  command->callback([arguments, reference, json_schema]() {
    if (*json_schema) {
      std::cout << core::config_json_schema().dump(2) << "\n";
      return;
    }
    if (*reference) {
      std::cout << core::config_reference_markdown() << "\n" << core::units_reference_markdown();
      return;
    }
    const core::Config config = arguments->load();
    std::cout << config.resolved.dump(2) << "\n";
  });
}

}  // namespace bitsim::tools
