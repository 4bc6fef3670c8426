// `bitsim refine`: a voxel result's flags re-run on the exact engine, by the plan of
// core/run/refine_plan.hpp (region runs in the flags' boxes, or one whole run); refined.json puts
// the voxel and exact values side by side, and a results folder holds the run with the refined
// flags' parts' records replaced by the exact ones and the loads recomputed from them.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <set>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "core/config/config.hpp"
#include "core/base/csv.hpp"
#include "core/base/error.hpp"
#include "core/base/file_output.hpp"
#include "engines/solid_parts.hpp"
#include "core/results/results.hpp"
#include "core/base/wall_clock.hpp"
#include "core/run/refine_plan.hpp"
#include "core/run/refined_run.hpp"
#include "engines/engine_factory.hpp"
#include "tools/commands.hpp"
#include "tools/progress.hpp"
#include "tools/sweep_files.hpp"

namespace bitsim::tools {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;
using OrderedJson = nlohmann::ordered_json;

// What the label "engine" of the refined results folder says.
const char* const refined_engine_name = "voxel+brep";

// Which exact runs answer the flags (core/run/refine_plan.hpp).
enum class RefinePlan { automatic, regions, whole };

struct RefineOptions {
  RefinePlan plan = RefinePlan::automatic;
  std::size_t top = 0;  ///< refine only the flags of this many largest effects; 0: all
  bool quiet = false;
};

struct RefineArguments {
  std::string result;  ///< a simulate or sweep results folder
  std::string out;     ///< "" = the result folder itself
  RefineOptions options;
};

std::vector<std::size_t> all_indices(std::size_t count) {
  std::vector<std::size_t> out(count);
  for (std::size_t i = 0; i < count; ++i) out[i] = i;
  return out;
}

OrderedJson box_json(const core::Box& box) {
  if (box.empty()) return nullptr;  // the whole rock
  return {box.min.x(), box.min.y(), box.min.z(), box.max.x(), box.max.y(), box.max.z()};
}

// A flag's row of refined.json: the flag as the summary has it, and its possible effect.
OrderedJson flag_row(const Json& flag, const core::FlagEffect& effect) {
  OrderedJson row;
  for (const char* key : {"part", "reason", "t0_s", "t1_s", "box_mm", "value"})
    if (flag.contains(key)) row[key] = flag[key];
  row["effect"] = {{"force_N", effect.force_N}, {"torque_Nm", effect.torque_Nm}, {"basis", effect.basis}};
  return row;
}

OrderedJson values_json(const core::WindowValues& v) {
  return {{"removed_volume_mm3", v.removed_volume_mm3},
          {"contact_volume_mm3", v.contact_volume_mm3},
          {"contact_area_mm2", v.contact_area_mm2},
          {"max_penetration_mm", v.max_penetration_mm}};
}

std::size_t part_index(const core::Bit& bit, const std::string& name, const fs::path& result) {
  for (std::size_t p = 0; p < bit.parts.size(); ++p)
    if (bit.parts[p].name == name) return p;
  throw core::InputError((result / "summary.json").string() + ": flag of part '" + name +
                         "', which the result's bit does not have");
}

// Every key refine reads, with the type it must have, so that a summary changed by hand is told
// as such, not met as a JSON library's exception half-way.
void check_summary_types(const Json& summary, const fs::path& path) {
  const auto wrong = [&path](const std::string& key, const char* what) {
    return core::InputError(path.string() + ": " + key + " is not " + what + " (not as bitsim writes it)");
  };
  if (!summary.at("engine").is_string()) throw wrong("engine", "a text");
  if (!summary.at("config").is_object()) throw wrong("config", "an object");
  if (summary.contains("config_folder") && !summary["config_folder"].is_string()) throw wrong("config_folder", "a text");
  if (summary.contains("removed_volume_mm3") && !summary["removed_volume_mm3"].is_number())
    throw wrong("removed_volume_mm3", "a number");
  const Json& flags = summary.at("flags");
  if (!flags.is_array()) throw wrong("flags", "a list");
  for (std::size_t i = 0; i < flags.size(); ++i) {
    const Json& flag = flags[i];
    const std::string at = "flags[" + std::to_string(i) + "]";
    if (!flag.is_object()) throw wrong(at, "an object");
    if (!flag.contains("part") || !(flag["part"].is_string() || flag["part"].is_null())) throw wrong(at + ".part", "a part's name");
    if (!flag.contains("reason") || !flag["reason"].is_string()) throw wrong(at + ".reason", "a text");
    for (const char* key : {"t0_s", "t1_s"})
      if (!flag.contains(key) || !flag[key].is_number()) throw wrong(at + "." + key, "a number");
    if (flag.contains("value") && !flag["value"].is_number()) throw wrong(at + ".value", "a number");
    const Json* box = flag.contains("box_mm") ? &flag["box_mm"] : nullptr;
    if (box == nullptr || !box->is_array() || box->size() != 6 ||
        !std::all_of(box->begin(), box->end(), [](const Json& v) { return v.is_number(); }))
      throw wrong(at + ".box_mm", "a list of 6 numbers");
  }
}

Json read_summary(const fs::path& folder) {
  const fs::path path = folder / "summary.json";
  std::ifstream in(path);
  if (!in) throw core::InputError(folder.string() + ": not a results folder (no summary.json, no sweep.json)");
  Json summary = Json::parse(in, nullptr, false);
  if (summary.is_discarded() || !summary.is_object() || !summary.contains("config") || !summary.contains("flags") ||
      !summary.contains("engine"))
    throw core::InputError(path.string() + ": does not read as a results summary");
  check_summary_types(summary, path);
  if (summary["engine"] != "voxel")
    throw core::InputError(path.string() + ": a " + summary["engine"].get<std::string>() +
                           " result; refine re-runs the flags of voxel results");
  return summary;
}

std::string number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.4g", value);
  return text;
}

// Refines one results folder into `out`: refined.json and refined/ (the run with exact records).
// Returns the number of flags and of those that are real.
std::pair<std::size_t, std::size_t> refine_result(const fs::path& result, const fs::path& out,
                                                  const RefineOptions& options) {
  const bool quiet = options.quiet;
  const Json summary = read_summary(result);
  const std::string folder_of_config = summary.value("config_folder", std::string("."));
  core::Config config =
      core::resolve_config(summary.at("config"), (result / "summary.json").string(), {}, folder_of_config);
  const double margin_mm = std::max(1.0, 2 * config.voxel.size_mm);

  // The voxel run again, for every part's records at every step (the files keep fewer).
  const core::WallClock::time_point started = core::WallClock::now();
  const core::Case refined_case = engines::checked_case(config);
  core::RunResult voxel;
  {
    TerminalProgress progress(ProgressOptions::of("refine: voxel", quiet));
    voxel = core::run_simulation(refined_case, *engines::make_engine(engines::EngineKind::voxel, config), &progress);
  }
  const core::RunTiming timing{core::seconds_since(started), core::run_phases(voxel)};
  core::RunResult refined = voxel;
  refined.engine = refined_engine_name;
  const OrderedJson voxel_summary = core::summary_json(refined_case, voxel, timing);
  const double stored = summary.value("removed_volume_mm3", 0.0);
  const double rerun = voxel_summary.value("removed_volume_mm3", 0.0);

  // The flags as the plan takes them, each with its part's index.
  const Json& flag_list = summary.at("flags");
  std::vector<core::Flag> flags;
  for (const Json& flag : flag_list) {
    core::Flag f;
    if (flag.at("part").is_string())
      f.part = static_cast<int>(part_index(refined_case.bit(), flag.at("part").get<std::string>(), result));
    f.reason = flag.at("reason").get<std::string>();
    f.t0_s = flag.at("t0_s");
    f.t1_s = flag.at("t1_s");
    const Json& b = flag.at("box_mm");
    f.box.extend(core::Vec3(b.at(0), b.at(1), b.at(2)));
    f.box.extend(core::Vec3(b.at(3), b.at(4), b.at(5)));
    f.value = flag.value("value", 0.0);
    flags.push_back(f);
  }
  std::vector<core::FlagEffect> effects;
  for (const core::Flag& f : flags) effects.push_back(core::flag_effect(f, refined_case, voxel, config.voxel.size_mm));
  // The flags refined: all, or the `top` that could move the loads most.
  std::vector<core::Flag> chosen;
  std::vector<std::size_t> chosen_index;  // into flags
  for (const std::size_t f : options.top > 0 ? core::top_flags(effects, options.top) : all_indices(flags.size())) {
    chosen.push_back(flags[f]);
    chosen_index.push_back(f);
  }
  std::vector<core::ExactRunPlan> runs = core::region_runs(chosen, margin_mm);
  const bool whole = options.plan == RefinePlan::whole ||
                     (options.plan == RefinePlan::automatic && runs.size() >= core::whole_run_from_regions);
  if (whole && !chosen.empty()) runs = {core::whole_run(chosen)};
  if (!quiet && !chosen.empty())
    std::cout << "refine: " << chosen.size() << " of " << flags.size() << " flags in " << runs.size()
              << (whole ? " whole exact run" : " exact region runs") << "\n";

  std::vector<OrderedJson> flag_rows(flags.size());
  OrderedJson run_rows = OrderedJson::array();
  std::set<std::size_t> changed_steps;
  std::size_t real_count = 0;
  for (std::size_t r = 0; r < runs.size(); ++r) {
    const core::ExactRunPlan& plan = runs[r];
    brep::RegionOfInterest region;
    region.box = plan.box;
    region.t0_s = plan.t0_s;
    region.t1_s = plan.t1_s;
    for (const int part : plan.parts) region.parts.push_back(refined_case.bit().parts[static_cast<std::size_t>(part)].name);
    core::RunResult exact_run;
    {
      const core::Flag& first = chosen[plan.flags.front()];
      TerminalProgress progress(ProgressOptions::of("refine: run " + std::to_string(r + 1) + "/" + std::to_string(runs.size()) +
                                                        (whole ? " (whole)" : " " + refined_case.bit().parts[static_cast<std::size_t>(first.part)].name +
                                                                                  " " + first.reason),
                                                    quiet));
      exact_run = core::run_simulation(refined_case, *engines::make_exact_engine(config, region), &progress);
    }
    for (const std::size_t c : plan.flags) {
      const std::size_t f = chosen_index[c];
      const core::Flag& flag = flags[f];
      const auto part = static_cast<std::size_t>(flag.part);
      const core::WindowValues voxel_values = core::window_values(voxel, part, flag.t0_s, flag.t1_s);
      const core::WindowValues exact_values = core::window_values(exact_run, part, flag.t0_s, flag.t1_s);
      const bool cuts = core::removes_rock(refined_case.bit().parts[part].role);
      const bool real = cuts ? exact_values.removed_volume_mm3 > 0
                             : exact_values.max_penetration_mm >= brep::real_contact_penetration_mm(config.brep.tolerance_mm);
      real_count += real;
      // The exact records replace the voxel ones for this part over the flag's window.
      core::take_records(refined, exact_run, part, flag.t0_s, flag.t1_s, changed_steps);
      OrderedJson row = flag_row(flag_list[f], effects[f]);
      row["region_mm"] = box_json(plan.box);
      row["exact_run"] = r + 1;
      row["voxel"] = values_json(voxel_values);
      row["exact"] = values_json(exact_values);
      row["real"] = real;
      flag_rows[f] = row;
      if (!quiet) {
        std::cout << "flag " << f + 1 << "/" << flags.size() << " " << refined_case.bit().parts[part].name << " " << flag.reason
                  << ": " << (cuts ? "removed " + number(voxel_values.removed_volume_mm3) + " -> " +
                                         number(exact_values.removed_volume_mm3) + " mm3"
                                   : "penetration " + number(voxel_values.max_penetration_mm) + " -> " +
                                         number(exact_values.max_penetration_mm) + " mm, volume " +
                                         number(voxel_values.contact_volume_mm3) + " -> " +
                                         number(exact_values.contact_volume_mm3) + " mm3")
                  << (real ? " (real)" : " (not real)") << "\n";
      }
    }
    run_rows.push_back({{"run", r + 1},
                        {"box_mm", box_json(plan.box)},
                        {"t0_s", plan.t0_s},
                        {"t1_s", plan.t1_s},
                        {"parts", region.parts},
                        {"flags", plan.flags.size()},
                        {"wall_time_s", exact_run.times.total_s}});
  }
  // The flags left out by --top: their effect, no exact values.
  for (std::size_t f = 0; f < flags.size(); ++f) {
    if (!flag_rows[f].is_null()) continue;
    OrderedJson row = flag_row(flag_list[f], effects[f]);
    row["exact_run"] = nullptr;
    row["voxel"] = values_json(core::window_values(voxel, static_cast<std::size_t>(flags[f].part), flags[f].t0_s, flags[f].t1_s));
    row["exact"] = nullptr;
    row["real"] = nullptr;
    flag_rows[f] = row;
  }
  core::complete_steps(refined, changed_steps, refined_case);
  const OrderedJson refined_summary = core::write_results((out / "refined").string(), refined_case, refined, timing);

  OrderedJson content;
  content["bitsim_version"] = BITSIM_VERSION;
  content["result"] = fs::absolute(result).lexically_normal().string();
  content["voxel_rerun"] = {{"removed_volume_mm3", rerun},
                            {"stored_removed_volume_mm3", stored},
                            {"matches", std::abs(rerun - stored) <= 1e-9 * std::max(1.0, std::abs(stored))}};
  content["plan"] = {{"kind", chosen.empty() ? "none" : whole ? "whole" : "regions"},
                     {"refined_flags", chosen.size()},
                     {"top", options.top > 0 ? OrderedJson(options.top) : OrderedJson(nullptr)},
                     {"runs", run_rows}};
  content["flags"] = flag_rows;
  content["real_flags"] = real_count;
  content["loads"] = {{"voxel", voxel_summary.at("loads")}, {"refined", refined_summary.at("loads")}};
  content["refined_folder"] = "refined";
  core::write_file_atomically((out / "refined.json").string(),
                              [&content](std::ostream& stream) { stream << content.dump(2) << "\n"; });
  if (!quiet) {
    const auto mean = [](const OrderedJson& loads, const char* key) { return number(loads.at(key).at("mean")); };
    const OrderedJson& before = voxel_summary.at("loads");
    const OrderedJson& after = refined_summary.at("loads");
    std::cout << (out / "refined.json").string() << ": " << flags.size() << " flags, " << chosen.size()
              << " refined, " << real_count << " real; mean WOB " << mean(before, "wob_N") << " -> " << mean(after, "wob_N") << " N, mean TOB "
              << mean(before, "tob_Nm") << " -> " << mean(after, "tob_Nm") << " N·m\n";
  }
  return {flags.size(), real_count};
}

void refine(const RefineArguments& arguments) {
  const fs::path result(arguments.result);
  const fs::path out = arguments.out.empty() ? result : fs::path(arguments.out);
  if (!fs::exists(result / sweep_definition_name)) {
    refine_result(result, out, arguments.options);
    return;
  }
  // A sweep: each complete set into out/<its folder>.
  const core::CsvTable table = core::read_csv_file((result / sweep_table_name).string());
  const int set_column = table.column("set"), status_column = table.column("status"),
            folder_column = table.column("folder");
  if (set_column < 0 || status_column < 0 || folder_column < 0)
    throw core::InputError((result / sweep_table_name).string() + ": not a sweep table");
  // A set that cannot be refined (its folder lost its summary, say) does not stop the others:
  // it is listed with why, and the command fails at the end, naming the first.
  OrderedJson sets = OrderedJson::array();
  std::vector<std::string> failures;
  for (const std::vector<std::string>& row : table.rows) {
    if (row[static_cast<std::size_t>(status_column)] != "ok") continue;
    const std::string& set = row[static_cast<std::size_t>(set_column)];
    const std::string& folder = row[static_cast<std::size_t>(folder_column)];
    if (!arguments.options.quiet) std::cout << "set " << set << " (" << folder << ")\n";
    OrderedJson entry = {{"set", std::stoul(set)}};
    try {
      const auto [flag_count, real_count] = refine_result(result / folder, out / folder, arguments.options);
      entry["refined"] = (fs::path(folder) / "refined.json").string();
      entry["flags"] = flag_count;
      entry["real_flags"] = real_count;
    } catch (const core::Cancelled&) {
      throw;
    } catch (const std::runtime_error& e) {  // InputError or RunError: this set's own
      entry["error"] = e.what();
      failures.push_back("set " + set + ": " + e.what());
    }
    sets.push_back(entry);
  }
  OrderedJson content;
  content["bitsim_version"] = BITSIM_VERSION;
  content["sweep"] = fs::absolute(result).lexically_normal().string();
  content["sets"] = sets;
  core::write_file_atomically((out / "refined.json").string(),
                              [&content](std::ostream& stream) { stream << content.dump(2) << "\n"; });
  if (!failures.empty())
    throw core::RunError("refine: " + std::to_string(failures.size()) + " of " + std::to_string(sets.size()) +
                         " sets could not be refined (the others are): " + failures.front());
}

}  // namespace

void register_refine_command(CLI::App& app) {
  auto arguments = std::make_shared<RefineArguments>();
  auto* command = app.add_subcommand(
      "refine", "re-run a voxel result's flags on the exact engine (in their boxes, or in one whole run)");
  command->add_option("result_dir", arguments->result, "a simulate or sweep results folder")->required();
  command->add_option("--out", arguments->out,
                      "where refined.json and refined/ (the run with the exact records) go "
                      "(default: the result folder)")
      ->type_name("DIR");
  const std::map<std::string, RefinePlan> plans{
      {"auto", RefinePlan::automatic}, {"regions", RefinePlan::regions}, {"whole", RefinePlan::whole}};
  command->add_option("--plan", arguments->options.plan,
                      "which exact runs answer the flags: regions (one per part's chain of flags, in their boxes), "
                      "whole (one run of the whole rock measuring the flagged parts), or auto (whole from " +
                          std::to_string(core::whole_run_from_regions) + " region runs on)")
      ->transform(CLI::CheckedTransformer(plans))
      ->default_str("auto");
  command->add_option("--top", arguments->options.top,
                      "refine only the K flags that could move the loads most (refined.json gives each flag's "
                      "estimate and its basis)")
      ->type_name("K")
      ->check(whole_number_check());
  command->add_flag("-q,--quiet", arguments->options.quiet, "no progress bars and no summary on stdout");
  command->callback([arguments]() {
    if (!fs::is_directory(arguments->result))
      throw core::InputError(arguments->result + ": no such results folder");
    refine(*arguments);
  });
}

}  // namespace bitsim::tools
