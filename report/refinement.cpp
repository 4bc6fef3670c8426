#include "report/refinement.hpp"

#include <fstream>
#include <map>

#include "core/base/error.hpp"

namespace bitsim::report {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

constexpr const char* refined_name = "refined.json";

Json read_refined(const fs::path& folder) {
  const fs::path path = folder / refined_name;
  std::ifstream in(path);
  Json refined = Json::parse(in, nullptr, false);
  const auto bad = [&](const std::string& what) {
    return core::InputError(path.string() + ": " + what + " (not refine's refined.json? refine again)");
  };
  if (refined.is_discarded() || !refined.is_object()) throw bad("does not read as JSON");
  if (refined.contains("sets"))
    throw core::InputError(path.string() + ": the refinement of a sweep: report its sets' folders (" +
                           (folder / "sets").string() + "/NNN), one refine folder each");
  if (!refined.contains("flags") || !refined["flags"].is_array()) throw bad("has no flags list");
  if (!refined.contains("refined_folder") || !refined["refined_folder"].is_string()) throw bad("has no refined_folder");
  for (const Json& flag : refined["flags"])
    for (const char* key : {"part", "reason", "real", "voxel", "exact"})
      if (!flag.is_object() || !flag.contains(key)) throw bad(std::string("has a flag without ") + key);
  // refine writes into the result's own folder unless told otherwise; a result simulated there
  // again since has other flags than these.
  const fs::path summary_path = folder / "summary.json";
  if (fs::exists(summary_path)) {
    std::ifstream summary_in(summary_path);
    const Json summary = Json::parse(summary_in, nullptr, false);
    const Json stored = refined.contains("voxel_rerun") ? refined["voxel_rerun"].value("stored_removed_volume_mm3", Json())
                                                         : Json();
    if (summary.is_object() && stored.is_number() && summary.value("removed_volume_mm3", Json()) != stored)
      throw core::InputError(path.string() + ": is the refinement of an earlier result than " + summary_path.string() +
                             " (removed volume " + stored.dump() + " mm3, now " +
                             summary.value("removed_volume_mm3", Json()).dump() + "): refine it again");
  }
  return refined;
}

}  // namespace

bool is_refine_folder(const fs::path& folder) { return fs::exists(folder / refined_name); }

fs::path refined_results(const fs::path& folder) {
  return folder / read_refined(folder)["refined_folder"].get<std::string>();
}

nlohmann::ordered_json refinement(const fs::path& folder) {
  const Json refined = read_refined(folder);
  struct Counts {
    int flags = 0, refined = 0, real = 0;
  };
  std::map<std::string, Counts> by_reason;
  Json rows = Json::array();
  for (const Json& flag : refined["flags"]) {
    // A flag `refine --top` left out has no exact values and no verdict.
    const bool was_refined = flag["real"].is_boolean();
    Counts& counts = by_reason[flag["reason"].get<std::string>()];
    ++counts.flags;
    counts.refined += was_refined;
    counts.real += was_refined && flag["real"].get<bool>();
    Json row = Json::object();
    for (const char* key : {"part", "reason", "t0_s", "t1_s", "value", "real", "voxel", "exact", "effect"})
      row[key] = flag.contains(key) ? flag[key] : Json(nullptr);
    rows.push_back(row);
  }
  Json reasons = Json::array();
  int real_flags = 0, refined_flags = 0;
  for (const auto& [reason, counts] : by_reason) {
    reasons.push_back(Json{{"reason", reason}, {"flags", counts.flags}, {"refined", counts.refined}, {"real", counts.real}});
    real_flags += counts.real;
    refined_flags += counts.refined;
  }
  Json loads = Json::object();
  if (refined.contains("loads") && refined["loads"].is_object())
    for (const char* run : {"voxel", "refined"}) {
      const Json& of = refined["loads"].value(run, Json::object());
      Json means = Json::object();
      for (const char* key : {"wob_N", "tob_Nm", "side_force_N", "mse_MPa"})
        means[key] = of.contains(key) && of[key].is_object() ? of[key].value("mean", Json(nullptr)) : Json(nullptr);
      loads[run] = means;
    }
  return Json{{"flags", rows.size()}, {"refined_flags", refined_flags}, {"real_flags", real_flags},
              {"by_reason", reasons}, {"rows", rows}, {"loads", loads}};
}

}  // namespace bitsim::report
