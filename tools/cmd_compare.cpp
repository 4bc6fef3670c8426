// `bitsim compare`: one case on both engines and against the closed form where one exists;
// compare.json, a results folder per engine, and a table on stdout.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "core/physics/closed_forms.hpp"
#include "core/config/config.hpp"
#include "core/base/error.hpp"
#include "core/base/file_output.hpp"
#include "core/base/wall_clock.hpp"
#include "engines/solid_parts.hpp"
#include "tools/case_run.hpp"
#include "tools/commands.hpp"
#include "tools/progress.hpp"

namespace bitsim::tools {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

struct CompareArguments {
  CaseArguments case_arguments;
  std::string out;  ///< "" = results/<config name>-compare
  bool quiet = false;
};

// One quantity on both engines; closed_form is null where no closed form applies.
struct Row {
  std::string quantity;
  Json voxel, brep, closed_form;
  std::string unit;
};

// The closed forms of docs/validation.md that apply to this case.
struct ClosedForms {
  Json volume_per_rev;  ///< steady helix: the swept annuli times the advance
  Json section;         ///< straight cut of a flat-faced single cutter, every cutter's mean
};

ClosedForms closed_forms(const core::Config& config, const core::Bit& bit) {
  ClosedForms forms;
  const auto* helix = std::get_if<core::HelixOptions>(&config.motion);
  if (helix && config.rock.initial == core::InitialRock::steady) {
    std::vector<std::pair<double, double>> reach;
    for (const core::Cutter& cutter : bit.cutters) reach.emplace_back(cutter.reach_min_mm, cutter.reach_max_mm);
    forms.volume_per_rev =
        core::steady_helix_volume_per_rev(reach, helix->rop_mm_s * 2 * core::pi / helix->rotation_rate_rad_s);
  }
  const core::CutterDesign& cutter = config.bit.design.cutter;
  const double radius = cutter.diameter_mm / 2;
  const auto* linear = std::get_if<core::LinearOptions>(&config.motion);
  if (linear && config.bit.template_name == "single-cutter" && cutter.chamfer_size_mm == 0 &&
      cutter.side_rake_rad == 0 && linear->depth_mm <= radius * std::cos(cutter.back_rake_rad))
    forms.section = core::straight_cut_section(radius, linear->depth_mm, cutter.back_rake_rad);
  return forms;
}

Json at(const Json& summary, std::initializer_list<const char*> path) {
  const Json* value = &summary;
  for (const char* key : path) {
    if (!value->is_object() || !value->contains(key)) return nullptr;
    value = &(*value)[key];
  }
  return *value;
}

std::vector<Row> compare_rows(const Json& voxel, const Json& brep, const ClosedForms& forms, bool per_rev) {
  std::vector<Row> rows;
  const auto add = [&](const std::string& quantity, std::initializer_list<const char*> path, const char* unit,
                       Json closed_form = nullptr) {
    rows.push_back({quantity, at(voxel, path), at(brep, path), std::move(closed_form), unit});
  };
  if (per_rev)
    add("removed volume per revolution", {"removed_volume_per_rev_mm3"}, "mm3", forms.volume_per_rev);
  else
    add("removed volume", {"removed_volume_mm3"}, "mm3");
  add("mean WOB", {"loads", "wob_N", "mean"}, "N");
  add("mean TOB", {"loads", "tob_Nm", "mean"}, "N·m");
  add("mean side force", {"loads", "side_force_N", "mean"}, "N");
  add("mean MSE", {"loads", "mse_MPa", "mean"}, "MPa");
  const Json& cutters = voxel.at("cutters");
  for (std::size_t c = 0; c < cutters.size(); ++c) {
    const std::string id = cutters[c].at("id").dump();
    const Json& exact = brep.at("cutters").at(c);
    rows.push_back({"cutter " + id + " removed volume", cutters[c].at("removed_volume_mm3"),
                    exact.at("removed_volume_mm3"), nullptr, "mm3"});
    rows.push_back({"cutter " + id + " mean section", at(cutters[c], {"section_mm2", "mean"}),
                    at(exact, {"section_mm2", "mean"}), forms.section, "mm2"});
  }
  // Contact parts that touched the rock on either engine.
  const Json& contacts = voxel.at("contacts");
  for (std::size_t p = 0; p < contacts.size(); ++p) {
    const Json& exact = brep.at("contacts").at(p);
    if (contacts[p].at("steps_in_contact") == 0 && exact.at("steps_in_contact") == 0) continue;
    const std::string part = contacts[p].at("part").get<std::string>();
    for (const auto& [key, name, unit] : {std::tuple{"max_volume_mm3", "max contact volume", "mm3"},
                                          std::tuple{"max_area_mm2", "max contact area", "mm2"},
                                          std::tuple{"max_penetration_mm", "max penetration", "mm"}})
      rows.push_back({part + " " + name, contacts[p].at(key), exact.at(key), nullptr, unit});
  }
  return rows;
}

std::string number_text(const Json& value) {
  if (!value.is_number()) return "-";
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", value.get<double>());
  return text;
}

// brep relative to voxel, or to the closed form: "+0.112 %".
std::string difference_text(const Json& value, const Json& reference) {
  if (!value.is_number() || !reference.is_number() || reference.get<double>() == 0) return "-";
  char text[32];
  std::snprintf(text, sizeof text, "%+.3f %%", 100 * (value.get<double>() / reference.get<double>() - 1));
  return text;
}

void print_table(std::ostream& out, const std::vector<Row>& rows, double voxel_s, double brep_s) {
  char line[256];
  std::snprintf(line, sizeof line, "%-36s %12s %12s %12s %-5s %13s %13s\n", "quantity", "voxel", "brep",
                "closed form", "unit", "voxel vs brep", "brep vs form");
  out << line;
  for (const Row& row : rows) {
    std::snprintf(line, sizeof line, "%-36s %12s %12s %12s %-5s %13s %13s\n", row.quantity.c_str(),
                  number_text(row.voxel).c_str(), number_text(row.brep).c_str(), number_text(row.closed_form).c_str(),
                  row.unit.c_str(), difference_text(row.voxel, row.brep).c_str(),
                  difference_text(row.brep, row.closed_form).c_str());
    out << line;
  }
  std::snprintf(line, sizeof line, "wall time: voxel %.3g s, brep %.3g s (%.3gx)\n", voxel_s, brep_s,
                voxel_s > 0 ? brep_s / voxel_s : 0.0);
  out << line;
}

// Runs `config` on `engine` and writes its results folder; returns the summary.
Json run_engine(const core::Config& config, engines::EngineKind engine, const fs::path& folder, bool quiet) {
  const core::WallClock::time_point started = core::WallClock::now();
  TerminalProgress progress(ProgressOptions::of(std::string("compare: ") + engines::to_string(engine), quiet));
  CaseRun run(config, engine, started);
  run.run(&progress);
  progress.finish();
  return run.write_results(folder.string());
}

void compare(const CompareArguments& arguments) {
  const core::Config config = arguments.case_arguments.load();
  const core::Case checked = engines::checked_case(config);
  const fs::path folder = arguments.out.empty()
                              ? default_results_folder(arguments.case_arguments.config, "-compare")
                              : arguments.out;
  check_results_folder(folder.string());
  // An older comparison must not pass for this one while the engines run.
  std::error_code ec;
  fs::remove(folder / "compare.json", ec);

  const Json voxel = run_engine(config, engines::EngineKind::voxel, folder / "voxel", arguments.quiet);
  const Json brep = run_engine(config, engines::EngineKind::brep, folder / "brep", arguments.quiet);
  const bool per_rev = voxel.at("removed_volume_per_rev_mm3").is_number();
  const std::vector<Row> rows = compare_rows(voxel, brep, closed_forms(config, checked.bit()), per_rev);

  Json content;
  content["bitsim_version"] = BITSIM_VERSION;
  content["config"] = config.resolved;
  content["wall_time_s"] = {{"voxel", voxel.at("wall_time_s")}, {"brep", brep.at("wall_time_s")}};
  content["folders"] = {{"voxel", "voxel"}, {"brep", "brep"}};
  Json& list = content["rows"] = Json::array();
  for (const Row& row : rows)
    list.push_back({{"quantity", row.quantity}, {"voxel", row.voxel}, {"brep", row.brep},
                    {"closed_form", row.closed_form}, {"unit", row.unit}});
  core::write_file_atomically((folder / "compare.json").string(),
                              [&content](std::ostream& out) { out << content.dump(2) << "\n"; });
  if (arguments.quiet) return;
  print_table(std::cout, rows, voxel.at("wall_time_s").get<double>(), brep.at("wall_time_s").get<double>());
  std::cout << (folder / "compare.json").string() << "; the runs in " << (folder / "voxel").string() << " and "
            << (folder / "brep").string() << "\n";
}

}  // namespace

void register_compare_command(CLI::App& app) {
  auto arguments = std::make_shared<CompareArguments>();
  auto* command = app.add_subcommand(
      "compare", "run one case on both engines, against the closed form where one exists: compare.json and a table");
  add_case_arguments(*command, arguments->case_arguments, false);
  command->add_option("--out", arguments->out,
                      "folder for compare.json and the two results folders voxel/ and brep/ "
                      "(default: results/<config name>-compare)")
      ->type_name("DIR");
  command->add_flag("-q,--quiet", arguments->quiet, "no progress bars and no table on stdout");
  command->callback([arguments]() { compare(*arguments); });
}

}  // namespace bitsim::tools
