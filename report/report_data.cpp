#include "report/report_data.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>

#include "core/base/csv.hpp"
#include "core/base/error.hpp"
#include "core/base/units.hpp"
#include "core/physics/loads.hpp"
#include "report/refinement.hpp"
#include "report/rubbing_view.hpp"

namespace bitsim::report {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;
constexpr double nan = std::numeric_limits<double>::quiet_NaN();

// Every key of summary.json the report reads (beyond those field() lets be missing) and what
// it holds: checked once, so that no read below meets a missing key or a value of another kind
// (a file changed by hand).
enum class Kind { text, number, list };
struct Key {
  const char* pointer;
  Kind kind;
};
constexpr Key summary_keys[] = {
    {"/engine", Kind::text}, {"/bitsim_version", Kind::text}, {"/measured_steps", Kind::number},
    {"/measured_revolutions", Kind::number}, {"/bit/name", Kind::text}, {"/bit/diameter_mm", Kind::number},
    {"/bit/cutters", Kind::number}, {"/bit/blades", Kind::number}, {"/config/motion/type", Kind::text},
    {"/config/rock/layers", Kind::list}, {"/config/rock/initial", Kind::text},
    {"/config/models/cutting/epsilon", Kind::number}, {"/config/voxel/size", Kind::number},
    {"/config/run/step_deg", Kind::number}, {"/config/run/warmup_revolutions", Kind::number},
    {"/cutters", Kind::list}, {"/contacts", Kind::list}, {"/flags", Kind::list}, {"/loads/wob_N/mean", Kind::number},
    {"/loads/tob_Nm/mean", Kind::number}, {"/loads/tob_Nm/p2p", Kind::number},
    {"/loads/side_force_N/mean", Kind::number}, {"/loads/mse_MPa/mean", Kind::number},
    {"/loads/aggressiveness/mean", Kind::number}, {"/loads/imbalance_pct/mean", Kind::number},
    {"/loads/rubbing_wob_pct", Kind::number}};
constexpr Key cutter_keys[] = {{"/section_mm2/mean", Kind::number}, {"/section_mm2/p2p", Kind::number},
                               {"/id", Kind::number}, {"/blade", Kind::number}, {"/radius_mm", Kind::number}};
constexpr Key contact_keys[] = {{"/part", Kind::text}, {"/role", Kind::text}, {"/max_area_mm2", Kind::number},
                                {"/steps_in_contact", Kind::number}};

template <std::size_t count>
void require(const Json& object, const Key (&keys)[count], const std::string& where, const fs::path& path) {
  for (const Key& key : keys) {
    const Json::json_pointer pointer(key.pointer);
    if (!object.is_object() || !object.contains(pointer) || object[pointer].is_null())
      throw core::InputError(path.string() + ": has no " + where + std::string(key.pointer + 1) +
                             " (written by an older bitsim? run the case again)");
    const Json& value = object[pointer];
    const bool fits = key.kind == Kind::text ? value.is_string() : key.kind == Kind::number ? value.is_number()
                                                                                          : value.is_array();
    if (!fits)
      throw core::InputError(path.string() + ": " + where + std::string(key.pointer + 1) + " is not " +
                             (key.kind == Kind::text ? "a text" : key.kind == Kind::number ? "a number" : "a list") +
                             " (not as bitsim writes it)");
  }
}

Json read_summary(const fs::path& folder) {
  const fs::path path = folder / "summary.json";
  std::ifstream in(path);
  if (!in) throw core::InputError(folder.string() + ": not a complete results folder (no summary.json)");
  Json summary = Json::parse(in, nullptr, false);
  if (summary.is_discarded() || !summary.is_object())
    throw core::InputError(path.string() + ": does not read as a bitsim summary");
  require(summary, summary_keys, "", path);
  for (const Json& c : summary["cutters"]) require(c, cutter_keys, "cutters[]", path);
  for (const Json& c : summary["contacts"]) require(c, contact_keys, "contacts[]", path);
  return summary;
}

// A CSV column as numbers, NaN for a blank cell (a step the engine did not measure).
std::vector<double> numbers(const core::CsvTable& table, const std::string& name, const std::string& file) {
  const int c = table.column(name);
  if (c < 0) throw core::InputError(file + ": no column " + name);
  std::vector<double> out;
  out.reserve(table.rows.size());
  for (std::size_t r = 0; r < table.rows.size(); ++r) {
    const std::string& cell = table.rows[r][static_cast<std::size_t>(c)];
    double v = nan;
    if (!cell.empty()) {
      const auto [end, error] = std::from_chars(cell.data(), cell.data() + cell.size(), v);
      // A value below the smallest normal double reads as out of range, and is as good as 0.
      if (error == std::errc::result_out_of_range) v = 0;
      else if (error != std::errc() || end != cell.data() + cell.size())
        throw core::InputError(file + ": row " + std::to_string(r + 2) + ", column " + name + ": '" + cell +
                               "' is not a number");
    }
    out.push_back(v);
  }
  return out;
}

Json number_or_null(double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); }

// `object`'s `key`, null where it has none (a summary an older bitsim wrote lacks newer keys).
Json field(const Json& object, const char* key) {
  return object.is_object() && object.contains(key) ? object[key] : Json(nullptr);
}

double number(const Json& value) { return value.is_number() ? value.get<double>() : nan; }

Json series(const std::vector<double>& values) {
  Json out = Json::array();
  for (double v : values) out.push_back(number_or_null(v));
  return out;
}

// Runs of consecutive values: `values` (index i) cut into `runs` runs, each given to `take` as
// [from, to).
template <class Take>
void in_runs(std::size_t size, std::size_t runs, Take&& take) {
  for (std::size_t k = 0; k < runs; ++k) take(k * size / runs, (k + 1) * size / runs);
}

// A series of times and values at most `points` long: as it is when short enough; otherwise, per
// run of consecutive steps, the time of the run's middle twice, with its least and its largest
// value, so that the peaks the page is read for survive (NaN skipped; a run of NaN stays NaN).
std::pair<std::vector<double>, std::vector<double>> envelope(const std::vector<double>& t,
                                                             const std::vector<double>& values, std::size_t points) {
  if (values.size() <= points) return {t, values};
  std::vector<double> out_t, out_v;
  in_runs(values.size(), points / 2, [&](std::size_t from, std::size_t to) {
    double lo = nan, hi = nan;
    for (std::size_t i = from; i < to; ++i)
      if (!std::isnan(values[i])) {
        lo = std::isnan(lo) ? values[i] : std::min(lo, values[i]);
        hi = std::isnan(hi) ? values[i] : std::max(hi, values[i]);
      }
    const double middle = t[(from + to) / 2];
    out_t.insert(out_t.end(), {middle, middle});
    out_v.insert(out_v.end(), {lo, hi});
  });
  return {out_t, out_v};
}

Json header(const fs::path& folder, const Json& summary) {
  const Json& config = summary["config"];
  Json rock = Json::array();
  for (const Json& layer : config["rock"]["layers"]) rock.push_back(field(layer, "name"));
  return Json{{"folder", folder.string()},
              {"bit", summary["bit"]["name"]},
              {"diameter_mm", summary["bit"]["diameter_mm"]},
              {"cutters", summary["bit"]["cutters"]},
              {"blades", summary["bit"]["blades"]},
              {"motion", config["motion"]["type"]},
              {"engine", summary["engine"]},
              {"rock", rock},
              {"rock_initial", config["rock"]["initial"]},
              {"voxel_size_mm", config["voxel"]["size"]},
              {"step_deg", config["run"]["step_deg"]},
              {"warmup_revolutions", config["run"]["warmup_revolutions"]},
              {"measured_revolutions", summary["measured_revolutions"]},
              {"flags", summary["flags"].size()},
              {"bitsim_version", summary["bitsim_version"]}};
}

// The walk angle's circular statistics over the measured steps with a side force: the mean
// direction atan2(sum sin, sum cos) and the circular standard deviation sqrt(-2 ln R), R the
// mean resultant length (angles wrap at +-180 deg; a plain mean of -179 and 179 would be 0).
Json circular_walk(const std::vector<double>& walk_deg, const std::vector<double>& side, const std::vector<double>& measured) {
  double s = 0, c = 0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < walk_deg.size(); ++i) {
    if (measured[i] != 1 || !(side[i] > 0) || std::isnan(walk_deg[i])) continue;
    s += std::sin(walk_deg[i] * core::deg);
    c += std::cos(walk_deg[i] * core::deg);
    ++n;
  }
  if (n == 0) return Json{{"mean_deg", nullptr}, {"spread_deg", nullptr}, {"steps", 0}};
  const double r = std::min(1.0, std::hypot(s, c) / static_cast<double>(n));
  return Json{{"mean_deg", std::atan2(s, c) / core::deg},
              {"spread_deg", number_or_null(std::sqrt(-2 * std::log(r)) / core::deg)},
              {"steps", n}};
}

struct Steps {
  std::vector<double> step, t, measured, side, walk;
};

// Bit loads over time, every step (the warm-up's shaded on the page): a min-max envelope beyond
// max_series_points.
Json loads_over_time(const core::CsvTable& table, const Steps& steps, const std::string& file) {
  double warmup_end = nan;
  for (std::size_t i = 0; i < steps.t.size(); ++i)
    if (steps.measured[i] == 0) warmup_end = steps.t[i];
  Json out{{"warmup_end_s", number_or_null(warmup_end)}};
  Json columns = Json::object();
  for (const char* column :
       {"wob_N", "tob_Nm", "side_force_N", "mse_MPa", "aggressiveness", "cutting_wob_N", "rubbing_wob_N"}) {
    const auto [t, v] = envelope(steps.t, numbers(table, column, file), max_series_points);
    if (!out.contains("t_s")) out["t_s"] = series(t);
    columns[column] = series(v);
  }
  for (auto& [name, values] : columns.items()) out[name] = values;
  // The side force's direction: its components together, and the walk angle, sampled (a step
  // every so many) rather than enveloped, which would pair values of different steps.
  const std::vector<double> x = numbers(table, "side_force_x_N", file), y = numbers(table, "side_force_y_N", file);
  Json trace{{"t_s", Json::array()}, {"measured", Json::array()}, {"side_force_x_N", Json::array()},
             {"side_force_y_N", Json::array()}, {"walk_angle_deg", Json::array()}};
  in_runs(steps.t.size(), std::min(steps.t.size(), max_series_points), [&](std::size_t from, std::size_t) {
    trace["t_s"].push_back(steps.t[from]);
    trace["measured"].push_back(steps.measured[from] == 1);
    trace["side_force_x_N"].push_back(number_or_null(x[from]));
    trace["side_force_y_N"].push_back(number_or_null(y[from]));
    trace["walk_angle_deg"].push_back(number_or_null(steps.walk[from]));
  });
  out["trace"] = trace;
  return out;
}

// The load swing: each cutter's section over the measured steps, in columns of consecutive steps
// (their largest section), rows in the cutters' order.
Json load_swing(const Steps& steps, const core::CsvTable& cutters, const std::string& cutters_file,
                const Json& summary_cutters) {
  std::vector<long> measured_steps;
  std::vector<double> t;
  for (std::size_t i = 0; i < steps.step.size(); ++i)
    if (steps.measured[i] == 1) {
      measured_steps.push_back(std::lround(steps.step[i]));
      t.push_back(steps.t[i]);
    }
  std::vector<long> ids;
  for (const Json& c : summary_cutters) ids.push_back(c["id"].get<long>());
  std::vector<std::vector<double>> rows(ids.size(), std::vector<double>(t.size(), nan));
  const std::vector<double> step = numbers(cutters, "step", cutters_file), id = numbers(cutters, "cutter", cutters_file),
                            section = numbers(cutters, "section_mm2", cutters_file);
  for (std::size_t i = 0; i < step.size(); ++i) {
    const auto col = std::lower_bound(measured_steps.begin(), measured_steps.end(), std::lround(step[i]));
    const auto row = std::find(ids.begin(), ids.end(), std::lround(id[i]));
    if (col == measured_steps.end() || *col != std::lround(step[i]) || row == ids.end()) continue;
    rows[static_cast<std::size_t>(row - ids.begin())][static_cast<std::size_t>(col - measured_steps.begin())] = section[i];
  }
  const std::size_t columns = std::min(t.size(), max_swing_columns);
  std::vector<double> column_t;
  in_runs(t.size(), columns, [&](std::size_t from, std::size_t to) { column_t.push_back(0.5 * (t[from] + t[to - 1])); });
  Json out_rows = Json::array();
  for (const auto& row : rows) {
    std::vector<double> reduced;
    in_runs(row.size(), columns, [&](std::size_t from, std::size_t to) {
      double largest = nan;
      for (std::size_t i = from; i < to; ++i)
        if (!std::isnan(row[i])) largest = std::isnan(largest) ? row[i] : std::max(largest, row[i]);
      reduced.push_back(largest);
    });
    out_rows.push_back(series(reduced));
  }
  return Json{{"t_s", series(column_t)}, {"cutters", ids}, {"section_mm2", out_rows}};
}

Json cutter_entries(const Json& summary) {
  Json out = Json::array();
  for (const Json& c : summary["cutters"]) {
    const Json& s = c["section_mm2"];
    const double mean = s["mean"].get<double>();
    out.push_back(Json{{"id", c["id"]},
                       {"blade", c["blade"]},
                       {"row", field(c, "row")},
                       {"radius_mm", c["radius_mm"]},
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
    out.push_back(Json{{"part", c["part"]},
                       {"role", c["role"]},
                       {"max_area_mm2", c["max_area_mm2"]},
                       {"max_penetration_mm", field(c, "max_penetration_mm")},
                       {"max_fn_N", field(c, "max_fn_N")},
                       {"mean_fn_N", field(c, "mean_fn_N")},
                       {"rubbing_work_J", field(c, "rubbing_work_J")},
                       {"contact_pct", measured > 0 ? 100 * number(c["steps_in_contact"]) / measured : 0.0}});
  return out;
}

Json metric(double value, const char* formula) { return Json{{"value", number_or_null(value)}, {"formula", formula}}; }

// The spider graph's axes: each a number of the run with the formula it comes from.
Json metrics(const Json& summary, const Json& walk, const Steps& steps) {
  const Json& loads = summary["loads"];
  // Over the cutters that cut in at least half the measured steps: one that rarely touches the
  // rock (a gauge cutter) swings from nothing to little, which says nothing of the design's loads.
  std::vector<double> means;
  double worst_swing = nan;
  for (const Json& c : summary["cutters"]) {
    const double mean = c["section_mm2"]["mean"].get<double>();
    const double out = number(field(c, "out_of_rock_pct"));
    if (!(mean > 0) || out > 50) continue;
    means.push_back(mean);
    const double swing = c["section_mm2"]["p2p"].get<double>() / mean;
    worst_swing = std::isnan(worst_swing) ? swing : std::max(worst_swing, swing);
  }
  const Json& config = summary["config"];
  const bool layered = !config["rock"]["layers"].empty();
  Json out{
      {"aggressiveness", metric(number(loads["aggressiveness"]["mean"]), "mean over the measured steps of aggressiveness")},
      {"imbalance_pct", metric(number(loads["imbalance_pct"]["mean"]), "mean over the measured steps of imbalance_pct")},
      {"walk_angle_spread_deg",
       metric(number(walk["spread_deg"]), "circular standard deviation of walk_angle_deg, sqrt(-2 ln R)")},
      {"cutter_section_cv",
       metric(means.empty() ? nan : core::statistics(means).cv,
              "std / mean of the mean section_mm2 of the cutters cutting in half the steps or more")},
      {"worst_cutter_swing",
       metric(worst_swing, "largest section_mm2 p2p / mean of the cutters cutting in half the steps or more")},
      {"mse_over_epsilon",
       metric(layered ? nan : number(loads["mse_MPa"]["mean"]) / config["models"]["cutting"]["epsilon"].get<double>(),
              "mean of mse_MPa / models.cutting.epsilon (none for layered rock)")},
      {"rubbing_wob_pct", metric(number(loads["rubbing_wob_pct"]), "100 mean(rubbing WOB) / mean(WOB)")}};
  const Json& motion = config["motion"];
  const bool tilted = motion["type"] == "build" || motion["type"] == "kickoff";
  const double tilt_deg = number(field(motion, "tilt"));
  if (tilted && tilt_deg > 0) {
    // The side force's part along the build direction: the walk angle is measured from it.
    std::vector<double> along;
    for (std::size_t i = 0; i < steps.side.size(); ++i)
      if (steps.measured[i] == 1 && !std::isnan(steps.side[i]))
        along.push_back(steps.side[i] * (std::isnan(steps.walk[i]) ? 0.0 : std::cos(steps.walk[i] * core::deg)));
    out["steerability_N_per_deg"] =
        metric(along.empty() ? nan : core::statistics(along).mean / tilt_deg,
               "mean over the measured steps of side_force_N cos(walk_angle_deg), / motion.tilt");
  }
  return out;
}

Json result_entry(const fs::path& folder) {
  const Json summary = read_summary(folder);
  const std::string steps_file = (folder / "steps.csv").string(), cutters_file = (folder / "cutters.csv").string();
  const core::CsvTable steps_table = core::read_csv_file(steps_file);
  const core::CsvTable cutters = core::read_csv_columns(cutters_file, {"step", "cutter", "section_mm2"});
  Steps steps{numbers(steps_table, "step", steps_file), numbers(steps_table, "t_s", steps_file),
              numbers(steps_table, "measured", steps_file), numbers(steps_table, "side_force_N", steps_file),
              numbers(steps_table, "walk_angle_deg", steps_file)};
  const Json walk = circular_walk(steps.walk, steps.side, steps.measured);
  const double tob_mean = number(summary["loads"]["tob_Nm"]["mean"]);
  return Json{{"header", header(folder, summary)},
              {"cutters", cutter_entries(summary)},
              {"loads", loads_over_time(steps_table, steps, steps_file)},
              {"swing", load_swing(steps, cutters, cutters_file, summary["cutters"])},
              {"dynamic",
               Json{{"walk_angle", walk},
                    {"tob_p2p_over_mean",
                     number_or_null(tob_mean != 0 ? number(summary["loads"]["tob_Nm"]["p2p"]) / tob_mean : nan)},
                    {"side_force_N", summary["loads"]["side_force_N"]}}},
              {"rubbing", rubbing_entries(summary)},
              {"metrics", metrics(summary, walk, steps)},
              {"flags", summary["flags"]},
              {"rubbing_view", rubbing_view(folder)}};
}

// The columns of sweep.csv a sweep's table shows, after its swept keys: its loads, and per
// contact role what sweep.csv gives (tools/sweep_files.cpp).
std::vector<std::string> sweep_columns() {
  std::vector<std::string> out{"doc_per_rev_mm", "wob_N_mean", "tob_Nm_mean", "side_force_N_mean", "mse_MPa_mean",
                               "aggressiveness_mean", "imbalance_pct_mean", "rubbing_wob_pct"};
  for (const std::string& role : core::contact_share_names())
    for (const char* what : {"_max_area_mm2", "_max_penetration_mm", "_wob_pct"}) out.push_back(role + what);
  out.emplace_back("flags");
  return out;
}

// A sweep folder: its table, and the rubbing curves, the largest contact area and the rubbing
// share of WOB. With the ROP or the RPM swept, against the depth of cut per revolution, one
// curve per value of the other swept keys (with both swept, one per RPM); with neither, against
// the first swept key, one curve per value of the others.
Json sweep_entry(const fs::path& folder) {
  const std::string file = (folder / "sweep.csv").string();
  if (!fs::exists(file)) throw core::InputError(folder.string() + ": a sweep folder without sweep.csv (run the sweep again)");
  const core::CsvTable table = core::read_csv_file(file);
  const int status = table.column("status");
  if (status < 2 || table.column("set") != 0) throw core::InputError(file + ": does not read as a sweep table");
  const std::vector<std::string> keys(table.header.begin() + 1, table.header.begin() + status);
  const auto swept = [&keys](const char* key) { return std::find(keys.begin(), keys.end(), key) != keys.end(); };
  const bool by_doc = swept("motion.rop") || swept("motion.rpm");
  // The key along the curves: the ROP (with the RPM, or alone), the RPM alone, else the first.
  const std::string along = swept("motion.rop") ? "motion.rop" : swept("motion.rpm") ? "motion.rpm" : keys.front();
  const std::vector<std::string> columns = sweep_columns();
  std::vector<std::vector<double>> values;
  for (const std::string& column : columns) values.push_back(numbers(table, column, file));
  const std::vector<double> doc = numbers(table, "doc_per_rev_mm", file), share = numbers(table, "rubbing_wob_pct", file);
  const std::size_t key_column = static_cast<std::size_t>(std::find(keys.begin(), keys.end(), along) - keys.begin()) + 1;

  Json rows = Json::array();
  std::vector<std::pair<std::string, Json>> curves;  // label, points; in the order the sweep first has them
  for (std::size_t i = 0; i < table.rows.size(); ++i) {
    const auto& row = table.rows[i];
    Json swept_values = Json::object();
    std::string group;
    for (std::size_t k = 0; k < keys.size(); ++k) {
      swept_values[keys[k]] = row[k + 1];
      if (keys[k] != along) group += (group.empty() ? "" : ", ") + keys[k] + " = " + row[k + 1];
    }
    if (group.empty()) group = "all sets";
    Json numbers_of_row = Json::object();
    for (std::size_t c = 0; c < columns.size(); ++c) numbers_of_row[columns[c]] = number_or_null(values[c][i]);
    rows.push_back(Json{{"set", row[0]}, {"keys", swept_values}, {"status", row[static_cast<std::size_t>(status)]},
                        {"values", numbers_of_row}});
    double x = by_doc ? doc[i] : nan;
    if (!by_doc) {
      const std::string& cell = row[key_column];
      std::from_chars(cell.data(), cell.data() + cell.size(), x);
    }
    double area = nan;
    for (const std::string& role : core::contact_share_names()) {
      const double a = values[static_cast<std::size_t>(
          std::find(columns.begin(), columns.end(), role + "_max_area_mm2") - columns.begin())][i];
      if (!std::isnan(a)) area = std::isnan(area) ? a : std::max(area, a);
    }
    if (row[static_cast<std::size_t>(status)] != "ok" || std::isnan(x) || std::isnan(area)) continue;
    auto curve = std::find_if(curves.begin(), curves.end(), [&](const auto& c) { return c.first == group; });
    if (curve == curves.end()) curve = curves.insert(curves.end(), {group, Json::array()});
    curve->second.push_back(Json{{"set", row[0]}, {"x", x}, {"largest_contact_area_mm2", area},
                                 {"rubbing_wob_pct", number_or_null(share[i])}});
  }
  Json curve_list = Json::array();
  for (auto& [label, points] : curves) {
    std::sort(points.begin(), points.end(),
              [](const Json& a, const Json& b) { return a["x"].get<double>() < b["x"].get<double>(); });
    curve_list.push_back(Json{{"label", label}, {"points", points}});
  }
  return Json{{"folder", folder.string()},
              {"keys", keys},
              {"x", by_doc ? "doc_per_rev_mm" : along},
              {"rows", rows},
              {"curves", curve_list},
              {"largest_contact_area", "the largest of blade, gauge, substrate and body max_area_mm2"}};
}

}  // namespace

nlohmann::ordered_json report_data(const std::vector<std::string>& folders) {
  Json results = Json::array(), sweeps = Json::array();
  for (const std::string& folder : folders) {
    // The keys read are checked to be there (require); a value of another type than bitsim
    // writes (a file changed by hand) is told here rather than as the JSON library's error.
    try {
      if (fs::exists(fs::path(folder) / "sweep.json")) {
        sweeps.push_back(sweep_entry(folder));
      } else if (is_refine_folder(folder)) {
        // A refine folder: its refined result, with what refine made of each flag of the voxel one.
        Json entry = result_entry(refined_results(folder));
        entry["refinement"] = refinement(folder);
        results.push_back(std::move(entry));
      } else {
        results.push_back(result_entry(folder));
      }
    } catch (const nlohmann::json::type_error& e) {
      throw core::InputError(folder + ": a results file holds a value of another type than bitsim writes (" +
                             std::string(e.what()) + ")");
    }
  }
  return Json{{"report", "bitsim"}, {"results", results}, {"sweeps", sweeps}};
}

}  // namespace bitsim::report
