// `bitsim bit`: builds the configured bit, prints its cutter table and exports its parts.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>

#include <CLI/CLI.hpp>

#include "core/bit/bit_file.hpp"
#include "core/config/config.hpp"
#include "core/mesh/mesh_io.hpp"
#include "engines/solid_parts.hpp"
#include "tools/commands.hpp"
#include "tools/cutter_table.hpp"

namespace bitsim::tools {
namespace {


void print_bit(const core::Bit& bit, std::ostream& out) {
  std::map<std::string, int> roles;
  for (const auto& part : bit.parts) ++roles[core::to_string(part.role)];
  out << "bit " << bit.name << ": diameter " << bit.diameter_mm << " mm, " << bit.blade_count << " blades, "
      << bit.cutters.size() << " cutters, reach radius " << bit.reach_radius_mm() << " mm\n";
  out << "parts:";
  for (const auto& [role, count] : roles) out << " " << count << " " << role;
  out << "\n\n";
  char line[256];
  std::snprintf(line, sizeof line, "%4s %5s %4s %9s %9s %8s %8s %8s %6s %8s %17s  %s\n", "id", "blade", "row",
                "radius", "height", "profile", "b.rake", "s.rake", "diam.", "expo.", "reach", "table");
  out << line;
  std::snprintf(line, sizeof line, "%4s %5s %4s %9s %9s %8s %8s %8s %6s %8s %17s\n", "", "", "", "mm", "mm", "deg",
                "deg", "deg", "mm", "mm", "mm");
  out << line;
  for (const CutterRow& c : cutter_table(bit)) {
    char exposure[16] = "-";  // a CAD cutter without its blade in the bit file
    if (!std::isnan(c.exposure_mm)) std::snprintf(exposure, sizeof exposure, "%.2f", c.exposure_mm);
    std::snprintf(line, sizeof line, "%4d %5d %4d %9.2f %9.2f %8.1f %8.1f %8.1f %6.2f %8s %8.2f-%8.2f  %s\n", c.id,
                  c.blade, c.row, c.radius_mm, c.height_mm, c.profile_angle_deg, c.back_rake_deg, c.side_rake_deg,
                  c.diameter_mm, exposure, c.reach_min_mm, c.reach_max_mm, c.table.c_str());
    out << line;
  }
}

}  // namespace

void register_bit_command(CLI::App& app) {
  auto arguments = std::make_shared<CaseArguments>();
  auto exported = std::make_shared<std::string>();
  auto bit_file = std::make_shared<std::string>();
  auto* command = app.add_subcommand("bit", "build the configured bit, print its cutters and export its geometry");
  add_case_arguments(*command, *arguments, false);
  command->add_option("--export", *exported,
                      "write every part as a closed shell, one group per part: " +
                          export_extensions_text(ExportFormats::mesh))
      ->type_name("FILE")
      ->check(export_file_check(ExportFormats::mesh));
  command->add_option("--bit-file", *bit_file,
                      "also write a bit file (JSON) naming the exported groups, to edit and re-import as bit.file")
      ->needs(command->get_option("--export"));
  command->callback([arguments, exported, bit_file]() {
    const core::Config config = arguments->load();
    const core::Bit bit = core::load_bit(config.bit);
    engines::require_solid_parts(bit, config.bit);
    print_bit(bit, std::cout);
    if (!exported->empty()) {
      const std::vector<core::NamedMesh> parts = core::part_meshes(bit);
      core::write_mesh_file(*exported, parts);
      std::cout << "\nwrote " << *exported << " (" << parts.size() << " parts)\n";
      if (!bit_file->empty()) {
        core::write_bit_file(*bit_file, bit, *exported);
        std::cout << "wrote " << *bit_file << "\n";
      }
    }
  });
}

}  // namespace bitsim::tools
