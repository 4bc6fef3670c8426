// The files of a sweep folder (sweep_files.hpp).
#include "tools/sweep_files.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>

#include "core/base/error.hpp"
#include "core/base/file_output.hpp"
#include "core/physics/loads.hpp"
#include "tools/case_run.hpp"
#include "tools/sweep.hpp"

namespace bitsim::tools {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

// The loads whose mean, min and max a row gives, as summary.json names them.
const char* const row_loads[] = {"wob_N",  "tob_Nm",         "side_force_N",  "imbalance_pct",
                                 "mse_MPa", "aggressiveness", "walk_angle_deg"};

// A row gives, per contact role (core::contact_share_names), its largest area and penetration and
// its part of the mean WOB: the rubbing curve of a sweep.

std::vector<std::string> result_columns() {
  std::vector<std::string> columns{"status", "removed_volume_per_rev_mm3", "removed_volume_mm3", "doc_per_rev_mm"};
  for (const char* load : row_loads)
    for (const char* statistic : {"mean", "min", "max"}) columns.push_back(std::string(load) + "_" + statistic);
  columns.emplace_back("rubbing_wob_pct");
  for (const std::string& role : core::contact_share_names())
    for (const char* what : {"_max_area_mm2", "_max_penetration_mm", "_wob_pct"}) columns.push_back(role + what);
  for (const char* column : {"flags", "steps", "wall_time_s", "folder", "error"}) columns.emplace_back(column);
  return columns;
}

void number_or_empty(core::CsvWriter& csv, const Json& value) {
  if (value.is_number())
    csv.number(value.get<double>());
  else
    csv.text("");
}

// Per contact role: the largest area and penetration of its parts, and its part of the mean WOB;
// blank where the summary lacks them (a set not complete).
void write_contact_fields(core::CsvWriter& csv, const Json& loads, const Json& contacts) {
  const auto number_at = [&loads](const std::string& pointer) {
    const Json::json_pointer at(pointer);
    return loads.is_object() && loads.contains(at) && loads[at].is_number() ? loads[at].get<double>() : NAN;
  };
  const double wob = number_at("/wob_N/mean");
  for (const std::string& role : core::contact_share_names()) {
    const double share = number_at("/shares/" + role + "/wob_N/mean");
    if (!contacts.is_array() || std::isnan(wob) || std::isnan(share)) {
      for (int i = 0; i < 3; ++i) csv.text("");
      continue;
    }
    double area = 0, penetration = 0;
    for (const Json& part : contacts)
      if (part.is_object() && part.value("role", "") == role) {
        area = std::max(area, part.value("max_area_mm2", 0.0));
        penetration = std::max(penetration, part.value("max_penetration_mm", 0.0));
      }
    csv.number(area);
    csv.number(penetration);
    csv.number(wob > 0 ? 100 * share / wob : 0.0);
  }
}

}  // namespace

const std::vector<std::string> sweep_result_columns = result_columns();

void write_summary_fields(core::CsvWriter& csv, const Json& summary) {
  const auto field = [&summary](const char* key) { return summary.is_object() ? summary.value(key, Json()) : Json(); };
  number_or_empty(csv, field("removed_volume_per_rev_mm3"));
  number_or_empty(csv, field("removed_volume_mm3"));
  const Json loads = field("loads");
  number_or_empty(csv, loads.is_object() ? loads.value("doc_per_rev_mm", Json()) : Json());
  for (const char* load : row_loads) {
    const Json statistics = loads.is_object() ? loads.value(load, Json()) : Json();
    for (const char* statistic : {"mean", "min", "max"})
      number_or_empty(csv, statistics.is_object() ? statistics.value(statistic, Json()) : Json());
  }
  number_or_empty(csv, loads.is_object() ? loads.value("rubbing_wob_pct", Json()) : Json());
  write_contact_fields(csv, loads, field("contacts"));
  const Json flags = field("flags");
  if (flags.is_array())
    csv.count(static_cast<long long>(flags.size()));
  else
    csv.text("");
  number_or_empty(csv, field("steps"));
  number_or_empty(csv, field("wall_time_s"));
}

Json read_sweep_definition(const fs::path& folder) {
  const fs::path path = folder / sweep_definition_name;
  std::ifstream in(path);
  if (!in) throw core::InputError(folder.string() + ": not a sweep folder (no " + sweep_definition_name + ")");
  Json definition = Json::parse(in, nullptr, false);
  if (definition.is_discarded() || !definition.is_object() || !definition.contains("sweep") ||
      !definition.contains("shard"))
    throw core::InputError(path.string() + ": does not read as a sweep definition");
  return definition;
}

void claim_sweep_folder(const fs::path& folder, const nlohmann::ordered_json& definition, const core::Shard& shard) {
  check_results_folder(folder.string());
  std::error_code ec;
  if (fs::exists(folder / sweep_definition_name, ec)) {
    const Json earlier = read_sweep_definition(folder);
    const Json now(definition);
    std::string differs;
    for (const auto& [key, value] : now.items())
      if (differs.empty() && (!earlier["sweep"].contains(key) || earlier["sweep"][key] != value)) differs = key;
    if (earlier["sweep"].size() != now.size() && differs.empty()) differs = "its fields";
    if (differs.empty() && earlier["shard"] != shard.text()) differs = "the share (" + earlier["shard"].dump() + ")";
    if (!differs.empty())
      throw core::InputError(folder.string() + ": holds another sweep (" + differs + " differs from this one's); " +
                             "choose another --out, or remove the folder to start again");
    return;
  }
  if (fs::exists(folder, ec) && !fs::is_empty(folder, ec))
    throw core::InputError(folder.string() + ": is not empty and holds no sweep; choose another --out");
  fs::create_directories(folder, ec);
  if (ec) throw core::RunError(folder.string() + ": cannot create the sweep folder: " + ec.message());
  nlohmann::ordered_json content;
  content["bitsim_version"] = BITSIM_VERSION;
  content["sweep"] = definition;
  content["shard"] = shard.text();
  core::write_file_atomically((folder / sweep_definition_name).string(),
                              [&content](std::ostream& out) { out << content.dump(2) << "\n"; });
}

}  // namespace bitsim::tools
