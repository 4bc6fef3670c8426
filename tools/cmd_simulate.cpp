// `bitsim simulate`: one case on one engine, its results folder (results.hpp), the meshes asked
// for, and a few headline numbers on stdout.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>

#include <CLI/CLI.hpp>

#include "core/config/config.hpp"
#include "core/base/error.hpp"
#include "core/base/text.hpp"
#include "core/mesh/mesh_io.hpp"
#include "core/results/results.hpp"
#include "core/base/wall_clock.hpp"
#include "tools/case_run.hpp"
#include "tools/commands.hpp"
#include "tools/series_export.hpp"
#include "tools/progress.hpp"

namespace bitsim::tools {
namespace {

namespace fs = std::filesystem;
using Clock = core::WallClock;
using core::seconds_since;
using Json = nlohmann::ordered_json;

struct SimulateArguments {
  CaseArguments case_arguments;
  std::string engine = "voxel";
  std::string out;            ///< results folder; "" = results/<config stem> (results/default)
  std::string hole;           ///< --export-hole: mesh or .vdb file; "" = none
  std::string contacts;       ///< --export-contacts: mesh file; "" = none
  std::size_t series_every = 0;  ///< --export-series: every N-th step into <out>/series/; 0 = none
  bool quiet = false;         ///< no progress bar, no summary on stdout
};


// Export files may go into folders that do not exist yet (e.g. the results folder).
void make_parent_folder(const std::string& path) {
  const fs::path folder = fs::path(path).parent_path();
  if (folder.empty()) return;
  std::error_code error;
  fs::create_directories(folder, error);
  if (error) throw core::RunError(path + ": cannot create folder '" + folder.string() + "': " + error.message());
}

// Checked before the run, so that a hole the engine cannot write does not waste it.
void check_hole_path(const std::string& path, const core::Engine& engine) {
  if (path.empty() || core::is_mesh_file_path(path)) return;
  const std::string extension = core::lower_case_extension(path);
  for (const std::string& own : engine.rock_file_extensions())
    if (extension == own) return;
  throw core::InputError("--export-hole " + path + ": the " + engine.name() + " engine's hole is a mesh (" +
                         export_extensions_text(ExportFormats::mesh) + "); a .vdb level set needs --engine voxel");
}

void export_hole(const core::Engine& engine, const std::string& path) {
  make_parent_folder(path);
  if (core::is_mesh_file_path(path))
    core::write_mesh_file(path, {{"hole", engine.rock_surface()}});
  else
    engine.write_rock_file(path);
}

// The contact parts that touched the rock in at least one measured step, each placed at the
// bit's pose at the end of the run (world frame), so they sit in the exported hole.
std::vector<core::NamedMesh> touching_contact_parts(const core::Bit& bit, const core::RunResult& run) {
  std::vector<core::NamedMesh> parts;
  if (run.steps.empty()) return parts;
  const core::Pose& final_pose = run.steps.back().pose;
  for (std::size_t p = 0; p < bit.parts.size(); ++p) {
    const core::Part& part = bit.parts[p];
    if (core::removes_rock(part.role)) continue;
    const bool touched = std::any_of(run.steps.begin(), run.steps.end(), [p](const core::StepResult& step) {
      return step.measured && step.interactions.parts[p].contact.area_mm2 > 0;
    });
    if (touched) parts.push_back({part.name, core::transformed(part.mesh, final_pose)});
  }
  return parts;
}

// Returns the note to print.
std::string export_contacts(const core::Bit& bit, const core::RunResult& run, const std::string& path) {
  const std::vector<core::NamedMesh> parts = touching_contact_parts(bit, run);
  if (parts.empty()) {
    // An older file there would pass for this run's.
    std::error_code error;
    fs::remove(path, error);
    return "no contact part touched the rock in the measured steps; " + path + " not written";
  }
  make_parent_folder(path);
  core::write_mesh_file(path, parts);
  return "wrote " + path + " (" + std::to_string(parts.size()) + " contact parts at the final pose)";
}

// A number of summary.json scaled to the unit shown, or "n/a" when it is null (undefined).
std::string shown(const Json& value, double scale, const char* unit) {
  if (!value.is_number()) return "n/a";
  char text[64];
  std::snprintf(text, sizeof text, "%.6g %s", value.get<double>() * scale, unit);
  return text;
}

// The headline numbers, read from summary.json's content so they are the numbers in the file.
void print_summary(std::ostream& out, const std::string& folder, const Json& summary, double write_s) {
  const Json& loads = summary.at("loads");
  const bool per_rev = summary.at("removed_volume_per_rev_mm3").is_number();
  char line[256];
  std::snprintf(line, sizeof line, "%s: %d steps (%d measured), %.4g s simulated, %.3g s wall (+%.2g s writing)\n",
                folder.c_str(), summary.at("steps").get<int>(), summary.at("measured_steps").get<int>(),
                summary.at("simulated_time_s").get<double>(), summary.at("wall_time_s").get<double>(), write_s);
  out << line;
  auto row = [&out](const char* name, const std::string& value) {
    char text[256];
    std::snprintf(text, sizeof text, "  %-24s %s\n", name, value.c_str());
    out << text;
  };
  if (per_rev)
    row("removed volume per rev", shown(summary.at("removed_volume_per_rev_mm3"), 1, "mm3"));
  else
    row("removed volume", shown(summary.at("removed_volume_mm3"), 1, "mm3"));
  row("mean WOB", shown(loads.at("wob_N").at("mean"), 1e-3, "kN"));
  row("mean TOB", shown(loads.at("tob_Nm").at("mean"), 1e-3, "kN·m"));
  row("mean MSE", shown(loads.at("mse_MPa").at("mean"), 1, "MPa"));
  row("flags", std::to_string(summary.at("flags").size()));
}

void simulate(const SimulateArguments& arguments) {
  const Clock::time_point command_start = Clock::now();
  // First thing, so that Ctrl-C at any point stops the run cleanly (progress.hpp) rather than
  // ending the process: the loop notices it before its next step.
  auto progress = std::make_unique<TerminalProgress>(ProgressOptions::of("simulate", arguments.quiet));

  core::Config config = arguments.case_arguments.load();
  const std::string folder = arguments.out.empty()
                                 ? default_results_folder(arguments.case_arguments.config)
                                 : arguments.out;
  check_results_folder(folder);
  CaseRun run(std::move(config), *engines::engine_kind(arguments.engine), command_start);
  check_hole_path(arguments.hole, run.engine());
  std::unique_ptr<SeriesExport> series;
  if (arguments.series_every > 0) series = std::make_unique<SeriesExport>(run.run_case(), arguments.series_every, folder);
  run.run(progress.get(), series.get());
  progress.reset();  // the previous SIGINT handler is back

  // Exports before the results, so that a failed export leaves no summary.json claiming a
  // complete result.
  std::vector<std::string> notes;
  if (series) notes.push_back(series->finish());
  if (!arguments.hole.empty() || !arguments.contacts.empty()) {
    const Clock::time_point export_start = Clock::now();
    if (!arguments.hole.empty()) {
      export_hole(run.engine(), arguments.hole);
      notes.push_back("wrote " + arguments.hole + " (the hole at the end of the run)");
    }
    if (!arguments.contacts.empty())
      notes.push_back(export_contacts(run.run_case().bit(), run.result(), arguments.contacts));
    run.add_phase("export", seconds_since(export_start));
  }

  const Clock::time_point write_start = Clock::now();
  const Json summary = run.write_results(folder);
  const double write_s = seconds_since(write_start);
  if (arguments.quiet) return;
  print_summary(std::cout, folder, summary, write_s);
  for (const std::string& note : notes) std::cout << note << "\n";
}

}  // namespace

void register_simulate_command(CLI::App& app) {
  auto arguments = std::make_shared<SimulateArguments>();
  auto* command = app.add_subcommand("simulate", "run one case on one engine and write its results folder");
  add_case_arguments(*command, arguments->case_arguments, false);
  command->add_option("--engine", arguments->engine, "geometric engine: voxel (fast) or brep (exact)")
      ->check(CLI::IsMember(engines::engine_names()))
      ->capture_default_str();
  command->add_option("--out", arguments->out, "results folder (default: results/<config name>, results/default)")
      ->type_name("DIR");
  command->add_option("--export-hole", arguments->hole,
                      "also write the hole (rock surface, world frame) at the end of the run: " +
                          export_extensions_text(ExportFormats::mesh) + " (one part 'hole'), or .vdb (level set)")
      ->type_name("FILE")
      ->check(export_file_check(ExportFormats::mesh_or_vdb));
  command->add_option("--export-contacts", arguments->contacts,
                      "also write the contact parts that touched the rock in the measured steps, placed at the "
                      "final pose, one group per part: " +
                          export_extensions_text(ExportFormats::mesh))
      ->type_name("FILE")
      ->check(export_file_check(ExportFormats::mesh));
  command->add_option("--export-series", arguments->series_every,
                      "also write every N-th step's hole, placed bit and touching contact parts as .vtp in "
                      "<out>/series/, indexed by series/series.pvd (ParaView plays it; the exact engine exports at "
                      "the end of its windows)")
      ->type_name("N")
      ->check(whole_number_check());
  command->add_flag("-q,--quiet", arguments->quiet, "no progress bar and no summary on stdout (errors still on stderr)");
  command->callback([arguments]() { simulate(*arguments); });
}

}  // namespace bitsim::tools
