// The options every case-running subcommand shares (commands.hpp).
#include <exception>
#include <string>

#include <CLI/CLI.hpp>

#include "tools/commands.hpp"

namespace bitsim::tools {

core::Config CaseArguments::load(const std::vector<std::string>& extra) const {
  std::vector<std::string> all = overrides;
  all.insert(all.end(), extra.begin(), extra.end());
  if (inline_config.is_null()) return core::load_config(config, all);
  return core::resolve_config(inline_config, config, all, ".");
}

void add_case_arguments(CLI::App& command, CaseArguments& arguments, bool config_required) {
  auto* config = command.add_option("config", arguments.config,
                                    config_required ? "config file (JSON)"
                                                    : "config file (JSON); omitted = the built-in default case");
  if (config_required) config->required();
  command.add_option("--set", arguments.overrides,
                     "override a config field by its dotted path, e.g. --set motion.rpm=150 (repeatable)")
      ->type_name("KEY=VALUE")
      ->take_all()
      ->allow_extra_args(false);
}

CLI::Validator whole_number_check() {
  return CLI::Validator(
      [](const std::string& text) {
        std::size_t used = 0;
        long long number = 0;
        try {
          number = std::stoll(text, &used);
        } catch (const std::exception&) {
          used = 0;
        }
        return used == text.size() && number >= 1 ? std::string() : "must be a whole number >= 1 (got " + text + ")";
      },
      "N >= 1");
}

}  // namespace bitsim::tools
