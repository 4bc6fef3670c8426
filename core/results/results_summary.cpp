// summary.json of a results folder (results.hpp): sums and statistics over the measured steps.
#include <algorithm>
#include <cassert>
#include <cmath>
#include <filesystem>
#include <numeric>

#include "core/results/results.hpp"

#include "core/results/flags.hpp"
#include "core/results/rubbing_map.hpp"
#include "core/base/units.hpp"

#ifndef BITSIM_VERSION
#define BITSIM_VERSION "unknown"  // CMake defines it for bitsim_core; hand builds may not
#endif

namespace bitsim::core {
namespace {

using Json = nlohmann::ordered_json;

constexpr double Nm_per_Nmm = 1e-3;

void check_inputs([[maybe_unused]] const Case& c, [[maybe_unused]] const RunResult& run) {
  for ([[maybe_unused]] const StepResult& step : run.steps) {
    assert(step.interactions.parts.size() == c.bit().parts.size());
    assert(step.forces.size() == c.bit().parts.size());
  }
}

Json statistics_json(std::vector<double> values) {
  const Statistics s = statistics(std::move(values));
  return Json{{"mean", s.mean}, {"median", s.median}, {"min", s.min}, {"max", s.max},
              {"p2p", s.p2p},     {"std", s.std_dev},       {"cv", std::isnan(s.cv) ? Json(nullptr) : Json(s.cv)}};
}

std::vector<const StepResult*> measured_steps(const RunResult& run) {
  std::vector<const StepResult*> out;
  for (const StepResult& step : run.steps)
    if (step.measured) out.push_back(&step);
  return out;
}

// Over the whole step the table is inside the rock's X span, so the cut section is the full
// one: entry and exit are excluded (results.hpp).
bool fully_engaged(const Part& table, const Motion& motion, const StepResult& step, double rock_length_mm) {
  for (const double t : {step.t0_s, step.t1_s}) {
    const Pose pose = motion.pose(t);
    for (const Vec3& v : table.mesh.vertices) {
      const double x = pose.apply(v).x();
      if (x < 0 || x > rock_length_mm) return false;
    }
  }
  return true;
}

Json loads_json(const std::vector<const StepResult*>& measured) {
  std::vector<double> wob, tob, side, imbalance, bending, mse, aggressiveness, walk, doc;
  for (const StepResult* step : measured) {
    const StepLoads& l = step->loads;
    wob.push_back(l.wob_N);
    tob.push_back(l.tob_Nmm * Nm_per_Nmm);
    side.push_back(l.side_force_N);
    imbalance.push_back(100 * l.imbalance);
    bending.push_back(l.bending_moment_Nmm * Nm_per_Nmm);
    mse.push_back(l.mse_MPa);
    aggressiveness.push_back(l.aggressiveness);
    if (l.side_force_N > 0) walk.push_back(l.walk_angle_rad / deg);
    doc.push_back(l.doc_per_rev_mm);
  }
  Json loads;
  loads["wob_N"] = statistics_json(wob);
  loads["tob_Nm"] = statistics_json(tob);
  loads["side_force_N"] = statistics_json(side);
  loads["imbalance_pct"] = statistics_json(imbalance);
  loads["bending_moment_Nm"] = statistics_json(bending);
  loads["mse_MPa"] = statistics_json(mse);
  loads["aggressiveness"] = statistics_json(aggressiveness);
  loads["walk_angle_deg"] = statistics_json(walk);
  loads["doc_per_rev_mm"] = statistics(doc).mean;
  // Who bears them: the cutters cutting and the contact parts rubbing, all and by role.
  std::array<std::vector<double>, reported_share_count> share_wob, share_tob, share_side;
  for (const StepResult* step : measured) {
    const std::array<LoadShare, reported_share_count> shares = reported_shares(step->loads);
    for (std::size_t i = 0; i < reported_share_count; ++i) {
      share_wob[i].push_back(shares[i].wob_N);
      share_tob[i].push_back(shares[i].tob_Nmm * Nm_per_Nmm);
      share_side[i].push_back(shares[i].side_force_N);
    }
  }
  Json shares = Json::object();
  for (std::size_t i = 0; i < reported_share_count; ++i)
    shares[reported_share_names()[i]] = Json{{"wob_N", statistics_json(share_wob[i])},
                                             {"tob_Nm", statistics_json(share_tob[i])},
                                             {"side_force_N", statistics_json(share_side[i])}};
  loads["shares"] = shares;
  // The rubbing's part of the mean WOB, the share a bit designer reads first.
  const double mean_wob = statistics(wob).mean;
  loads["rubbing_wob_pct"] = mean_wob > 0 ? 100 * statistics(share_wob[rubbing_share_index]).mean / mean_wob : 0.0;
  return loads;
}

// Overlap volume of cutter `cutter_index`'s substrate parts over one step.
double substrate_overlap_mm3(const Bit& bit, const StepResult& step, int cutter_index) {
  double volume = 0;
  for (std::size_t p = 0; p < bit.parts.size(); ++p)
    if (bit.parts[p].role == PartRole::substrate && bit.parts[p].cutter == cutter_index)
      volume += step.interactions.parts[p].contact.overlap_volume_mm3;
  return volume;
}

Json cutter_json(const Case& c, const RunResult& run, int cutter_index,
                 const std::vector<const StepResult*>& measured) {
  const Bit& bit = c.bit();
  const Cutter& cutter = bit.cutters[static_cast<std::size_t>(cutter_index)];
  const int part = bit.cutter_part(cutter_index);

  double removed = 0, rubbing = 0;
  for (const StepResult* step : measured) {
    if (part >= 0) removed += step->interactions.parts[static_cast<std::size_t>(part)].cut.removed_volume_mm3;
    rubbing += substrate_overlap_mm3(bit, *step, cutter_index);
  }
  std::vector<double> section, depth, ft, fn;
  std::size_t out_of_rock = 0;
  for (const std::size_t k : cutter_statistics_steps(c, run, cutter_index)) {
    const StepResult& step = run.steps[k];
    const CutRecord* cut = part >= 0 ? &step.interactions.parts[static_cast<std::size_t>(part)].cut : nullptr;
    if (!cut || !(cut->removed_volume_mm3 > 0)) ++out_of_rock;
    const PartForce* force = part >= 0 ? &step.forces[static_cast<std::size_t>(part)] : nullptr;
    section.push_back(cut ? cut->section_mm2 : 0.0);
    depth.push_back(cut ? cut->depth_mm : 0.0);
    ft.push_back(force ? force->tangential_N : 0.0);
    fn.push_back(force ? force->normal_N : 0.0);
  }
  Json j;
  j["id"] = cutter.id;
  j["blade"] = cutter.blade;
  j["row"] = cutter.row;
  j["radius_mm"] = cutter.radius_mm;
  j["height_mm"] = cutter.height_mm;
  j["diameter_mm"] = cutter.design.diameter_mm;
  j["profile_angle_deg"] = cutter.profile_angle_rad / deg;
  j["reach_mm"] = Json::array({cutter.reach_min_mm, cutter.reach_max_mm});
  j["removed_volume_mm3"] = removed;
  j["section_mm2"] = statistics_json(section);
  j["depth_mm"] = statistics_json(depth);
  j["ft_N"] = statistics_json(ft);
  j["fn_N"] = statistics_json(fn);
  j["out_of_rock_pct"] = section.empty() ? 0.0 : 100.0 * static_cast<double>(out_of_rock) / static_cast<double>(section.size());
  j["substrate_rubbing_mm3"] = rubbing;
  return j;
}

Json contacts_json(const Bit& bit, const std::vector<const StepResult*>& measured, const RubbingMap& map) {
  Json contacts = Json::array();
  for (std::size_t p = 0; p < bit.parts.size(); ++p) {
    const Part& part = bit.parts[p];
    if (removes_rock(part.role)) continue;
    double volume = 0, area = 0, penetration = 0, force = 0, force_sum = 0;
    std::size_t in_contact = 0;
    for (const StepResult* step : measured) {
      const ContactRecord& c = step->interactions.parts[p].contact;
      volume = std::max(volume, c.overlap_volume_mm3);
      area = std::max(area, c.area_mm2);
      penetration = std::max(penetration, c.max_penetration_mm);
      force = std::max(force, step->forces[p].normal_N);
      force_sum += step->forces[p].normal_N;
      if (c.area_mm2 > 0) ++in_contact;
    }
    contacts.push_back(Json{{"part", part.name},
                            {"role", to_string(part.role)},
                            {"max_volume_mm3", volume},
                            {"max_area_mm2", area},
                            {"max_penetration_mm", penetration},
                            {"max_fn_N", force},
                            {"mean_fn_N", measured.empty() ? 0.0 : force_sum / static_cast<double>(measured.size())},
                            {"steps_in_contact", in_contact},
                            {"rubbing_work_J", std::accumulate(map.work_J[p].begin(), map.work_J[p].end(), 0.0)}});
  }
  return contacts;
}

Json flags_json(const Bit& bit, const RunResult& run) {
  Json flags = Json::array();
  for (const Flag& flag : merged_flags(run)) {
    assert(flag.part >= -1 && flag.part < static_cast<int>(bit.parts.size()));
    Json j;
    j["part"] = flag.part >= 0 ? Json(bit.parts[static_cast<std::size_t>(flag.part)].name) : Json(nullptr);
    j["reason"] = flag.reason;
    j["t0_s"] = flag.t0_s;
    j["t1_s"] = flag.t1_s;
    j["box_mm"] = Json::array({flag.box.min.x(), flag.box.min.y(), flag.box.min.z(),
                               flag.box.max.x(), flag.box.max.y(), flag.box.max.z()});
    j["value"] = flag.value;
    flags.push_back(std::move(j));
  }
  return flags;
}

}  // namespace

double removed_volume_mm3(const Bit& bit, const StepResult& step) {
  assert(step.interactions.parts.size() == bit.parts.size());
  double volume = 0;
  for (std::size_t p = 0; p < bit.parts.size(); ++p)
    if (removes_rock(bit.parts[p].role)) volume += step.interactions.parts[p].cut.removed_volume_mm3;
  return volume;
}

std::vector<std::size_t> cutter_statistics_steps(const Case& c, const RunResult& run, int cutter_index) {
  check_inputs(c, run);
  assert(cutter_index >= 0 && cutter_index < static_cast<int>(c.bit().cutters.size()));
  std::vector<std::size_t> measured;
  for (std::size_t k = 0; k < run.steps.size(); ++k)
    if (run.steps[k].measured) measured.push_back(k);

  const int part = c.bit().cutter_part(cutter_index);
  const auto* linear = std::get_if<LinearOptions>(&c.config().motion);
  if (!linear || part < 0) return measured;

  const Part& table = c.bit().parts[static_cast<std::size_t>(part)];
  std::vector<std::size_t> engaged, cutting;
  for (const std::size_t k : measured) {
    if (fully_engaged(table, c.motion(), run.steps[k], linear->length_mm)) engaged.push_back(k);
    if (run.steps[k].interactions.parts[static_cast<std::size_t>(part)].cut.removed_volume_mm3 > 0) cutting.push_back(k);
  }
  return engaged.empty() ? cutting : engaged;
}

nlohmann::ordered_json summary_json(const Case& c, const RunResult& run, const RunTiming& timing) {
  check_inputs(c, run);
  return summary_json(c, run, timing, rubbing_map(c, run));
}

nlohmann::ordered_json summary_json(const Case& c, const RunResult& run, const RunTiming& timing,
                                    const RubbingMap& map) {
  check_inputs(c, run);
  const Bit& bit = c.bit();
  const std::vector<const StepResult*> measured = measured_steps(run);

  double measured_time = 0, removed = 0;
  for (const StepResult* step : measured) {
    measured_time += step->t1_s - step->t0_s;
    removed += removed_volume_mm3(bit, *step);
  }
  const double revolutions = measured_time * c.motion().spin_rate_rad_s() / (2 * pi);

  Json s;
  s["bitsim_version"] = BITSIM_VERSION;
  s["engine"] = run.engine;
  s["config"] = Json(c.config().resolved);
  // Where the config's relative file paths lead, so the result can be rerun (refine) from anywhere.
  // Written without a trailing separator whether the folder was named so ("." gives "cwd/.").
  std::filesystem::path config_folder = std::filesystem::absolute(c.config().base_dir).lexically_normal();
  if (config_folder.has_relative_path() && config_folder.filename().empty()) config_folder = config_folder.parent_path();
  s["config_folder"] = config_folder.string();
  s["steps"] = run.steps.size();
  s["measured_steps"] = measured.size();
  s["simulated_time_s"] = run.steps.empty() ? 0.0 : run.steps.back().t1_s - run.steps.front().t0_s;
  s["wall_time_s"] = timing.wall_time_s;
  Json phases = Json::object();
  for (const auto& [name, seconds] : timing.phases_s) phases[name] = seconds;
  s["phase_times_s"] = std::move(phases);
  s["measured_revolutions"] = revolutions;
  s["removed_volume_mm3"] = removed;
  s["removed_volume_per_rev_mm3"] = revolutions > 0 ? Json(removed / revolutions) : Json(nullptr);
  s["bit"] = Json{{"name", bit.name},
                  {"diameter_mm", bit.diameter_mm},
                  {"cutters", bit.cutters.size()},
                  {"blades", bit.blade_count},
                  {"reach_radius_mm", bit.reach_radius_mm()}};
  s["loads"] = loads_json(measured);
  Json cutters = Json::array();
  for (std::size_t k = 0; k < bit.cutters.size(); ++k) cutters.push_back(cutter_json(c, run, static_cast<int>(k), measured));
  s["cutters"] = std::move(cutters);
  s["contacts"] = contacts_json(bit, measured, map);
  s["flags"] = flags_json(bit, run);
  return s;
}

}  // namespace bitsim::core
