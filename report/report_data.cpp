#include "report/report_data.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>

#include "core/base/csv.hpp"
#include "core/base/error.hpp"

namespace bitsim::report {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;
constexpr double nan = std::numeric_limits<double>::quiet_NaN();

Json read_summary(const fs::path& folder) {
  const fs::path path = folder / "summary.json";
  std::ifstream in(path);
  if (!in) throw core::InputError(folder.string() + ": not a complete results folder (no summary.json)");
  Json summary = Json::parse(in, nullptr, false);
  if (summary.is_discarded() || !summary.is_object())
    throw core::InputError(path.string() + ": does not read as a bitsim summary");
  // What the report reads beyond what field() lets be missing.
  for (const char* key : {"/config/motion/type", "/config/rock/layers", "/config/models/cutting/epsilon", "/bit",
                          "/measured_steps", "/cutters", "/contacts", "/flags", "/loads/wob_N/mean",
                          "/loads/tob_Nm/p2p", "/loads/side_force_N/mean", "/loads/mse_MPa/mean",
                          "/loads/aggressiveness/mean", "/loads/imbalance_pct/mean", "/loads/walk_angle_deg/std",
                          "/loads/rubbing_wob_pct"})
    if (!summary.contains(Json::json_pointer(key)))
      throw core::InputError(path.string() + ": has no " + std::string(key + 1) +
                             " (written by an older bitsim? run the case again)");
  for (const Json& c : summary["cutters"])
    if (!c.is_object() || !c.contains("section_mm2") || !c["section_mm2"].contains("p2p"))
      throw core::InputError(path.string() + ": a cutter without section_mm2 statistics");
  return summary;
}

// A CSV column as numbers, NaN for a blank cell (a step the engine did not measure).
std::vector<double> numbers(const core::CsvTable& table, const std::string& name, const std::string& file) {
  const int c = table.column(name);
  if (c < 0) throw core::InputError(file + ": no column " + name);
  std::vector<double> out;
  out.reserve(table.rows.size());
  for (const auto& row : table.rows) {
    const std::string& cell = row[static_cast<std::size_t>(c)];
    out.push_back(cell.empty() ? nan : std::stod(cell));
  }
  return out;
}

Json number_or_null(double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); }

// `object`'s `key`, null where it has none (a summary an older bitsim wrote lacks newer keys).
Json field(const Json& object, const char* key) {
  return object.is_object() && object.contains(key) ? object[key] : Json(nullptr);
}

// `values` reduced to at most `points` by `combine` over runs of consecutive values (NaN skipped).
template <class Combine>
std::vector<double> reduced(const std::vector<double>& values, std::size_t points, Combine combine) {
  if (values.size() <= points) return values;
  std::vector<double> out;
  out.reserve(points);
  for (std::size_t k = 0; k < points; ++k) {
    const std::size_t from = k * values.size() / points, to = (k + 1) * values.size() / points;
    std::vector<double> run;
    for (std::size_t i = from; i < to; ++i)
      if (!std::isnan(values[i])) run.push_back(values[i]);
    out.push_back(run.empty() ? nan : combine(run));
  }
  return out;
}

double mean_of(const std::vector<double>& v) {
  double sum = 0;
  for (double x : v) sum += x;
  return v.empty() ? nan : sum / static_cast<double>(v.size());
}
double max_of(const std::vector<double>& v) { return v.empty() ? nan : *std::max_element(v.begin(), v.end()); }

Json series(const std::vector<double>& values) {
  Json out = Json::array();
  for (double v : values) out.push_back(number_or_null(v));
  return out;
}

Json header(const fs::path& folder, const Json& summary) {
  const Json& config = summary["config"];
  Json rock = Json::array();
  for (const Json& layer : config["rock"]["layers"]) rock.push_back(layer.value("name", ""));
  return Json{{"folder", folder.string()},
              {"bit", field(summary["bit"], "name")},
              {"diameter_mm", field(summary["bit"], "diameter_mm")},
              {"cutters", field(summary["bit"], "cutters")},
              {"blades", field(summary["bit"], "blades")},
              {"motion", config["motion"]["type"]},
              {"engine", field(summary, "engine")},
              {"rock", rock},
              {"rock_initial", config["rock"]["initial"]},
              {"voxel_size_mm", config["voxel"]["size"]},
              {"step_deg", config["run"]["step_deg"]},
              {"warmup_revolutions", config["run"]["warmup_revolutions"]},
              {"measured_revolutions", field(summary, "measured_revolutions")},
              {"flags", summary["flags"].size()},
              {"bitsim_version", field(summary, "bitsim_version")}};
}

// Bit loads over time, every step (the warm-up's shaded on the page), reduced to max_series_points.
Json loads_over_time(const core::CsvTable& steps, const std::string& file) {
  const std::vector<double> t = numbers(steps, "t_s", file), measured = numbers(steps, "measured", file);
  double warmup_end = t.empty() ? 0 : t.front();
  for (std::size_t i = 0; i < t.size(); ++i)
    if (measured[i] == 0) warmup_end = t[i];
  Json out{{"t_s", series(reduced(t, max_series_points, mean_of))}, {"warmup_end_s", warmup_end}};
  for (const char* column : {"wob_N", "tob_Nm", "side_force_N", "mse_MPa", "aggressiveness", "cutting_wob_N",
                             "rubbing_wob_N", "side_force_x_N", "side_force_y_N", "walk_angle_deg"})
    out[column] = series(reduced(numbers(steps, column, file), max_series_points, mean_of));
  return out;
}

// The load swing: each cutter's section over the measured steps, columns reduced to the largest
// section of their run of steps.
Json load_swing(const core::CsvTable& steps, const core::CsvTable& cutters, const std::string& steps_file,
                const std::string& cutters_file) {
  const std::vector<double> step_t = numbers(steps, "t_s", steps_file), measured = numbers(steps, "measured", steps_file);
  std::map<long, std::size_t> column_of_step;  // measured step number -> column
  const std::vector<double> step_numbers = numbers(steps, "step", steps_file);
  std::vector<double> t;
  for (std::size_t i = 0; i < step_numbers.size(); ++i)
    if (measured[i] == 1) {
      column_of_step[std::lround(step_numbers[i])] = t.size();
      t.push_back(step_t[i]);
    }
  const std::vector<double> step = numbers(cutters, "step", cutters_file), id = numbers(cutters, "cutter", cutters_file),
                            section = numbers(cutters, "section_mm2", cutters_file);
  std::map<long, std::vector<double>> by_cutter;
  for (std::size_t i = 0; i < step.size(); ++i) {
    const auto col = column_of_step.find(std::lround(step[i]));
    if (col == column_of_step.end()) continue;
    auto& row = by_cutter[std::lround(id[i])];
    row.resize(t.size(), nan);
    row[col->second] = section[i];
  }
  Json ids = Json::array(), rows = Json::array();
  for (auto& [cutter, row] : by_cutter) {
    row.resize(t.size(), nan);
    ids.push_back(cutter);
    rows.push_back(series(reduced(row, max_swing_columns, max_of)));
  }
  return Json{{"t_s", series(reduced(t, max_swing_columns, mean_of))}, {"cutters", ids}, {"section_mm2", rows}};
}

Json cutter_entries(const Json& summary) {
  Json out = Json::array();
  for (const Json& c : summary["cutters"]) {
    const Json& s = c["section_mm2"];
    const double mean = s["mean"].get<double>();
    out.push_back(Json{{"id", field(c, "id")},
                       {"blade", field(c, "blade")},
                       {"row", field(c, "row")},
                       {"radius_mm", field(c, "radius_mm")},
                       {"height_mm", field(c, "height_mm")},
                       {"diameter_mm", field(c, "diameter_mm")},
                       {"profile_angle_deg", field(c, "profile_angle_deg")},
                       {"section_mm2", s},
                       {"depth_mm", field(c, "depth_mm")},
                       {"ft_N", field(c, "ft_N")},
                       {"fn_N", field(c, "fn_N")},
                       {"removed_volume_mm3", field(c, "removed_volume_mm3")},
                       {"substrate_rubbing_mm3", field(c, "substrate_rubbing_mm3")},
                       {"section_p2p_over_mean", number_or_null(mean > 0 ? s["p2p"].get<double>() / mean : nan)},
                       {"out_of_rock_pct", field(c, "out_of_rock_pct")}});
  }
  return out;
}

Json rubbing_entries(const Json& summary) {
  const double measured = summary["measured_steps"].get<double>();
  Json out = Json::array();
  for (const Json& c : summary["contacts"])
    out.push_back(Json{{"part", field(c, "part")},
                       {"role", field(c, "role")},
                       {"max_area_mm2", field(c, "max_area_mm2")},
                       {"max_penetration_mm", field(c, "max_penetration_mm")},
                       {"max_fn_N", field(c, "max_fn_N")},
                       {"mean_fn_N", field(c, "mean_fn_N")},
                       {"contact_pct", measured > 0 ? 100 * c["steps_in_contact"].get<double>() / measured : 0.0}});
  return out;
}

Json metric(double value, const char* formula) { return Json{{"value", number_or_null(value)}, {"formula", formula}}; }

// The spider graph's axes: each a number of the run with the formula it comes from.
Json metrics(const Json& summary) {
  const Json& loads = summary["loads"];
  // Over the cutters that cut in at least half the measured steps: one that rarely touches the
  // rock (a gauge cutter) swings from nothing to little, which says nothing of the design's loads.
  std::vector<double> means;
  double worst_swing = 0;
  for (const Json& c : summary["cutters"]) {
    const double mean = c["section_mm2"]["mean"].get<double>();
    const Json out = field(c, "out_of_rock_pct");
    if (!(mean > 0) || (out.is_number() && out.get<double>() > 50)) continue;
    means.push_back(mean);
    worst_swing = std::max(worst_swing, c["section_mm2"]["p2p"].get<double>() / mean);
  }
  double spread = 0;
  const double mean_section = mean_of(means);
  for (double m : means) spread += (m - mean_section) * (m - mean_section);
  const double uniformity = means.empty() ? nan : std::sqrt(spread / static_cast<double>(means.size())) / mean_section;
  const Json& config = summary["config"];
  const double epsilon = config["models"]["cutting"]["epsilon"].get<double>();
  Json out{{"aggressiveness", metric(loads["aggressiveness"]["mean"].get<double>(), "mean of aggressiveness")},
           {"imbalance_pct", metric(loads["imbalance_pct"]["mean"].get<double>(), "mean of imbalance_pct")},
           {"walk_angle_spread_deg", metric(loads["walk_angle_deg"]["std"].get<double>(), "std of walk_angle_deg")},
           {"cutter_load_uniformity",
            metric(uniformity, "std / mean of the mean section_mm2 of the cutters cutting in half the steps or more")},
           {"worst_cutter_swing",
            metric(worst_swing, "largest section_mm2 p2p / mean of the cutters cutting in half the steps or more")},
           {"mse_over_epsilon", metric(loads["mse_MPa"]["mean"].get<double>() / epsilon,
                                       "mean of mse_MPa / models.cutting.epsilon")},
           {"rubbing_wob_pct", metric(loads["rubbing_wob_pct"].get<double>(), "rubbing_wob_pct")}};
  const Json& motion = config["motion"];
  const bool tilted = motion["type"] == "build" || motion["type"] == "kickoff";
  if (tilted && motion.contains("tilt") && motion["tilt"].is_number() && motion["tilt"].get<double>() > 0)
    out["steerability_N_per_deg"] = metric(loads["side_force_N"]["mean"].get<double>() / motion["tilt"].get<double>(),
                                           "mean of side_force_N / motion.tilt");
  return out;
}

Json result_entry(const fs::path& folder) {
  const Json summary = read_summary(folder);
  const std::string steps_file = (folder / "steps.csv").string(), cutters_file = (folder / "cutters.csv").string();
  const core::CsvTable steps = core::read_csv_file(steps_file);
  const core::CsvTable cutters = core::read_csv_file(cutters_file);
  return Json{{"header", header(folder, summary)},
              {"cutters", cutter_entries(summary)},
              {"loads", loads_over_time(steps, steps_file)},
              {"swing", load_swing(steps, cutters, steps_file, cutters_file)},
              {"dynamic",
               Json{{"walk_angle_deg", summary["loads"]["walk_angle_deg"]},
                    {"tob_p2p_over_mean",
                     number_or_null(summary["loads"]["tob_Nm"]["p2p"].get<double>() /
                                    summary["loads"]["tob_Nm"]["mean"].get<double>())},
                    {"side_force_N", summary["loads"]["side_force_N"]}}},
              {"rubbing", rubbing_entries(summary)},
              {"metrics", metrics(summary)},
              {"flags", summary["flags"]}};
}

// The columns of sweep.csv a sweep's table shows, after its swept keys.
const char* const sweep_columns[] = {"doc_per_rev_mm", "wob_N_mean", "tob_Nm_mean", "side_force_N_mean",
                                     "mse_MPa_mean", "aggressiveness_mean", "imbalance_pct_mean", "rubbing_wob_pct",
                                     "blade_max_area_mm2", "blade_max_penetration_mm", "gauge_max_area_mm2",
                                     "gauge_max_penetration_mm", "substrate_max_area_mm2",
                                     "substrate_max_penetration_mm", "body_max_area_mm2", "flags"};
const char* const contact_area_columns[] = {"blade_max_area_mm2", "gauge_max_area_mm2", "substrate_max_area_mm2",
                                            "body_max_area_mm2"};

// A sweep folder: its table, and the rubbing curves, contact area and rubbing share of WOB
// against the depth of cut per revolution: with motion.rop swept, one curve per value of the
// other swept keys (one per RPM, say); otherwise one curve through every set.
Json sweep_entry(const fs::path& folder) {
  const std::string file = (folder / "sweep.csv").string();
  if (!fs::exists(file)) throw core::InputError(folder.string() + ": a sweep folder without sweep.csv (run the sweep again)");
  const core::CsvTable table = core::read_csv_file(file);
  const int status = table.column("status");
  if (status < 1 || table.column("set") != 0) throw core::InputError(file + ": does not read as a sweep table");
  const std::vector<std::string> keys(table.header.begin() + 1, table.header.begin() + status);
  const bool rop_swept = std::find(keys.begin(), keys.end(), "motion.rop") != keys.end();
  std::vector<std::vector<double>> values;
  for (const char* column : sweep_columns) values.push_back(numbers(table, column, file));
  std::vector<std::vector<double>> areas;
  for (const char* column : contact_area_columns) areas.push_back(numbers(table, column, file));
  const std::vector<double> doc = numbers(table, "doc_per_rev_mm", file), share = numbers(table, "rubbing_wob_pct", file);

  Json rows = Json::array();
  std::vector<std::pair<std::string, Json>> curves;  // label, points; in the order the sweep first has them
  for (std::size_t i = 0; i < table.rows.size(); ++i) {
    const auto& row = table.rows[i];
    Json swept = Json::object();
    std::string group;
    for (std::size_t k = 0; k < keys.size(); ++k) {
      swept[keys[k]] = row[k + 1];
      if (rop_swept && keys[k] != "motion.rop") group += (group.empty() ? "" : ", ") + keys[k] + " = " + row[k + 1];
    }
    if (group.empty()) group = "all sets";
    Json numbers_of_row = Json::object();
    for (std::size_t c = 0; c < std::size(sweep_columns); ++c) numbers_of_row[sweep_columns[c]] = number_or_null(values[c][i]);
    rows.push_back(Json{{"set", row[0]}, {"keys", swept}, {"status", row[static_cast<std::size_t>(status)]},
                        {"values", numbers_of_row}});
    if (row[static_cast<std::size_t>(status)] != "ok") continue;
    double area = 0;
    for (const auto& column : areas) area = std::max(area, column[i]);
    auto curve = std::find_if(curves.begin(), curves.end(), [&](const auto& c) { return c.first == group; });
    if (curve == curves.end()) curve = curves.insert(curves.end(), {group, Json::array()});
    curve->second.push_back(Json{{"set", row[0]}, {"doc_per_rev_mm", doc[i]}, {"largest_contact_area_mm2", area},
                                 {"rubbing_wob_pct", share[i]}});
  }
  Json curve_list = Json::array();
  for (auto& [label, points] : curves) {
    std::sort(points.begin(), points.end(), [](const Json& a, const Json& b) {
      return a["doc_per_rev_mm"].get<double>() < b["doc_per_rev_mm"].get<double>();
    });
    curve_list.push_back(Json{{"label", label}, {"points", points}});
  }
  return Json{{"folder", folder.string()}, {"keys", keys}, {"rows", rows}, {"curves", curve_list},
              {"largest_contact_area", "the largest of blade, gauge, substrate and body max_area_mm2"}};
}

}  // namespace

nlohmann::ordered_json report_data(const std::vector<std::string>& folders) {
  Json results = Json::array(), sweeps = Json::array();
  for (const std::string& folder : folders) {
    if (fs::exists(fs::path(folder) / "sweep.json"))
      sweeps.push_back(sweep_entry(folder));
    else
      results.push_back(result_entry(folder));
  }
  return Json{{"report", "bitsim"}, {"results", results}, {"sweeps", sweeps}};
}

}  // namespace bitsim::report
