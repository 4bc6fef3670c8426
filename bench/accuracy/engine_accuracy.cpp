// How far can the voxel engine be trusted? The same cases on the exact engine and on the voxel
// engine at several voxel sizes, compared step by step and part by part:
//   - removed volume: in all, and per cutter (mean and largest |error| over the cutters that
//     remove at least 0.1 % of the total);
//   - contacts: volume and area over every (part, step) in contact, as the summed |difference|
//     over the summed exact value;
//   - contact recall: of the (part, step) pairs where the exact engine finds a penetration of
//     at least 0.01 mm (0.4 brep.tolerance where that is more, as refine counts a contact real:
//     brep::real_contact_penetration_mm), the share
//     the voxel engine found in contact or flagged (target 100 %);
//   - false flags: of the voxel engine's flags (part, step, reason), the share the exact engine
//     contradicts (a contact flag where it finds no penetration of 0.01 mm, a chip or sliver
//     flag where the part removed nothing);
//   - recall and false flags again at the exact engine's window ends only, where it measures its
//     contact parts against the rock of that step: within a window it measures them against the
//     rock the whole window leaves, and misses what the window's later cuts take away;
//   - the time ratio exact / voxel.
// Usage: bitsim_engine_accuracy [--csv FILE] [--sizes 0.5,0.25,0.1] [CASE...]
//   cases: cut0, cut20 (straight cuts, no rake and 20 deg), single (single-cutter helix),
//          helix, build, motor, whirl (the default bit on examples/<case>.json, a tenth of a
//          revolution from a steady hole, the exact engine at brep.tolerance 0.05), and
//          helix-rev, build-rev, motor-rev, whirl-rev (the same on 1 warm-up + 1 measured
//          revolution at 3 deg steps, by name only). Default: all the others.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "core/base/csv.hpp"
#include "core/bit/bit.hpp"
#include "core/config/config.hpp"
#include "core/run/case.hpp"
#include "core/run/simulation.hpp"
#include "engines/engine_factory.hpp"
#include "tools/huge_pages.hpp"

namespace {

using namespace bitsim;


struct Case {
  std::string name;
  std::string config;  ///< an example config (examples/), or "" for the default case
  std::vector<std::string> overrides;
  double exact_tolerance_mm = 0.01;  ///< brep.tolerance of the exact run
  bool by_name_only = false;         ///< left out of the default list (its exact run takes minutes)
};

std::string example(const char* name) { return std::string(BITSIM_SOURCE_DIR) + "/examples/" + name; }


std::vector<Case> all_cases() {
  const std::vector<std::string> cut = {"bit.template=single-cutter", "bit.cutter.chamfer=0", "motion.type=linear",
                                        "motion.depth=2",             "motion.length=20",     "rock.initial=flat",
                                        "run.step_mm=0.5"};
  auto with = [](std::vector<std::string> base, std::initializer_list<const char*> more) {
    base.insert(base.end(), more.begin(), more.end());
    return base;
  };
  const std::vector<std::string> tenth = {"run.warmup_revolutions=0", "run.revolutions=0.1", "run.step_deg=6"};
  const std::vector<std::string> whole = {"run.warmup_revolutions=1", "run.revolutions=1", "run.step_deg=3"};
  return {
      {"cut0", "", with(cut, {"bit.cutter.back_rake=0"})},
      {"cut20", "", with(cut, {"bit.cutter.back_rake=20"})},
      {"single", example("single-cutter-helix.json"), {"run.step_deg=6"}},
      // The whole bit at the default 0.01 mm took over a quarter of an hour a case (corefinement
      // on the finer rock); 0.05 mm keeps each to a minute or two.
      {"helix", example("helix.json"), tenth, 0.05},
      {"build", example("build.json"), tenth, 0.05},
      {"motor", example("case1-motor-deep-cone.json"), with(tenth, {"bit.template=pdc-8.5in-6blade"}), 0.05},
      {"whirl", example("whirl.json"), tenth, 0.05},
      // The same on whole revolutions after a warm-up, where each engine cuts the rock it left
      // itself: what a screening run reads (3 deg steps keep the exact runs to a few minutes).
      {"helix-rev", example("helix.json"), whole, 0.05, true},
      {"build-rev", example("build.json"), whole, 0.05, true},
      {"motor-rev", example("case1-motor-deep-cone.json"), with(whole, {"bit.template=pdc-8.5in-6blade"}), 0.05, true},
      {"whirl-rev", example("whirl.json"), whole, 0.05, true},
  };
}

struct Run {
  core::Config config;
  core::Bit bit;
  core::RunResult result;
  double seconds = 0;
  std::size_t window_steps = 1;  ///< the engine's steps per window (the exact engine's measure at their ends)
};

Run simulate(const Case& c, const std::string& engine_name, const std::vector<std::string>& settings) {
  std::vector<std::string> overrides = c.overrides;
  overrides.insert(overrides.end(), settings.begin(), settings.end());
  Run r;
  r.config = core::load_config(c.config, overrides);
  const core::Case run_case(r.config);
  r.bit = run_case.bit();
  const std::unique_ptr<core::Engine> engine = engines::make_engine(*engines::engine_kind(engine_name), r.config);
  const auto t0 = std::chrono::steady_clock::now();
  r.result = core::run_simulation(run_case, *engine);
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.window_steps = std::max<std::size_t>(1, engine->window_steps(run_case.motion(), r.result.schedule));
  return r;
}

struct Row {
  std::string name;
  double size_mm = 0;
  double volume_error = 0;               // relative, signed
  double cutter_error_mean = 0, cutter_error_max = 0;
  double contact_volume_error = NAN, contact_area_error = NAN;
  std::size_t exact_contacts = 0, recalled = 0;
  std::size_t flags = 0, false_flags = 0;
  // The same at the exact engine's window ends only, where its contact parts meet the rock of
  // that very step (within a window they meet the rock the window leaves: exact-engine.md).
  std::size_t end_contacts = 0, end_recalled = 0, end_flags = 0, end_false_flags = 0;
  std::map<std::string, std::pair<std::size_t, std::size_t>> by_kind;  ///< "reason on role": flags, false ones
  double voxel_s = 0, exact_s = 0;
};

bool contact_reason(const std::string& reason) {
  return reason == "thin_contact" || reason == "near_miss" || reason == "deep_contact";
}

Row compare(const std::string& name, double size, const Run& voxel, const Run& exact, double threshold_mm) {
  Row row;
  row.name = name;
  row.size_mm = size;
  row.voxel_s = voxel.seconds;
  row.exact_s = exact.seconds;
  const std::vector<core::StepResult>& vs = voxel.result.steps;
  const std::vector<core::StepResult>& es = exact.result.steps;
  if (vs.size() != es.size()) {
    std::fprintf(stderr, "%s: %zu voxel steps, %zu exact\n", name.c_str(), vs.size(), es.size());
    std::exit(1);
  }
  const std::size_t parts = voxel.bit.parts.size();
  std::vector<double> voxel_cut(parts, 0), exact_cut(parts, 0);
  double contact_volume_difference = 0, contact_volume = 0, contact_area_difference = 0, contact_area = 0;
  for (std::size_t k = 0; k < vs.size(); ++k) {
    if (!vs[k].measured) continue;
    const bool window_end = (k + 1) % exact.window_steps == 0 || k + 1 == vs.size();
    // Which parts the voxel engine flagged at this step, by reason.
    std::map<int, std::set<std::string>> flagged;
    for (const core::Flag& flag : vs[k].interactions.flags) flagged[flag.part].insert(flag.reason);
    for (std::size_t p = 0; p < parts; ++p) {
      const core::Interaction& v = vs[k].interactions.parts[p];
      const core::Interaction& e = es[k].interactions.parts[p];
      if (core::removes_rock(voxel.bit.parts[p].role)) {
        voxel_cut[p] += v.cut.removed_volume_mm3;
        exact_cut[p] += e.cut.removed_volume_mm3;
      } else {
        contact_volume_difference += std::abs(v.contact.overlap_volume_mm3 - e.contact.overlap_volume_mm3);
        contact_volume += e.contact.overlap_volume_mm3;
        contact_area_difference += std::abs(v.contact.area_mm2 - e.contact.area_mm2);
        contact_area += e.contact.area_mm2;
        if (e.contact.max_penetration_mm >= threshold_mm) {
          const bool recalled = v.contact.area_mm2 > 0 || flagged.count(static_cast<int>(p)) > 0;
          ++row.exact_contacts;
          row.recalled += recalled;
          row.end_contacts += window_end;
          row.end_recalled += window_end && recalled;
        }
      }
      const auto it = flagged.find(static_cast<int>(p));
      if (it == flagged.end()) continue;
      for (const std::string& reason : it->second) {
        ++row.flags;
        const bool confirmed = contact_reason(reason) ? e.contact.max_penetration_mm >= threshold_mm
                                                      : e.cut.removed_volume_mm3 > 0;
        row.false_flags += !confirmed;
        row.end_flags += window_end;
        row.end_false_flags += window_end && !confirmed;
        auto& kind = row.by_kind[reason + " on " + core::to_string(voxel.bit.parts[p].role)];
        ++kind.first;
        kind.second += !confirmed;
      }
    }
  }
  double voxel_total = 0, exact_total = 0;
  for (std::size_t p = 0; p < parts; ++p) {
    voxel_total += voxel_cut[p];
    exact_total += exact_cut[p];
  }
  row.volume_error = exact_total > 0 ? voxel_total / exact_total - 1 : NAN;
  int counted = 0;
  for (std::size_t p = 0; p < parts; ++p) {
    if (exact_cut[p] < 1e-3 * exact_total) continue;
    const double error = std::abs(voxel_cut[p] / exact_cut[p] - 1);
    row.cutter_error_mean += error;
    row.cutter_error_max = std::max(row.cutter_error_max, error);
    ++counted;
  }
  if (counted > 0) row.cutter_error_mean /= counted;
  if (contact_volume > 0) row.contact_volume_error = contact_volume_difference / contact_volume;
  if (contact_area > 0) row.contact_area_error = contact_area_difference / contact_area;
  return row;
}

std::string percent(double value) {
  if (std::isnan(value)) return "–";
  char text[32];
  std::snprintf(text, sizeof text, "%.2f", 100 * value);
  return text;
}

std::string ratio(std::size_t part, std::size_t whole) {
  if (whole == 0) return "–";
  char text[48];
  std::snprintf(text, sizeof text, "%.1f (%zu/%zu)", 100.0 * part / whole, part, whole);
  return text;
}

}  // namespace

int main(int argc, char** argv) {
  bitsim::tools::restart_with_huge_pages(argv);
  std::string csv_path;
  std::vector<double> sizes = {0.5, 0.25, 0.1};
  std::vector<std::string> names;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--csv") == 0 && i + 1 < argc) {
      csv_path = argv[++i];
    } else if (std::strcmp(argv[i], "--sizes") == 0 && i + 1 < argc) {
      sizes.clear();
      for (char* token = std::strtok(argv[++i], ","); token; token = std::strtok(nullptr, ",")) sizes.push_back(std::atof(token));
    } else {
      names.emplace_back(argv[i]);
    }
  }
  std::vector<Case> cases;
  for (const Case& c : all_cases())
    if (names.empty() ? !c.by_name_only : std::find(names.begin(), names.end(), c.name) != names.end())
      cases.push_back(c);
  if (cases.empty() || sizes.empty()) {
    std::fprintf(stderr, "usage: bitsim_engine_accuracy [--csv FILE] [--sizes 0.5,0.25,0.1] [CASE...]\n");
    return 2;
  }

  std::vector<Row> rows;
  std::printf("| case | voxel mm | volume err %% | cutter err mean / max %% | contact vol err %% | contact area err %% "
              "| recall %% | false flags %% | at window ends: recall %% | false flags %% | voxel s | exact s | exact/voxel |\n"
              "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  int failed = 0;
  for (const Case& c : cases) {
    Run exact;
    try {
      exact = simulate(c, "brep", {"brep.tolerance=" + std::to_string(c.exact_tolerance_mm)});
    } catch (const std::exception& e) {
      std::printf("| %s | – | exact engine failed: %s |\n", c.name.c_str(), e.what());
      ++failed;
      continue;
    }
    for (const double size : sizes) {
      const Run voxel = simulate(c, "voxel", {"voxel.size=" + std::to_string(size)});
      const Row row = compare(c.name, size, voxel, exact, brep::real_contact_penetration_mm(c.exact_tolerance_mm));
      std::printf("| %s | %.2f | %s | %s / %s | %s | %s | %s | %s | %s | %s | %.2f | %.1f | %.0f |\n", row.name.c_str(),
                  size, percent(row.volume_error).c_str(), percent(row.cutter_error_mean).c_str(),
                  percent(row.cutter_error_max).c_str(), percent(row.contact_volume_error).c_str(),
                  percent(row.contact_area_error).c_str(), ratio(row.recalled, row.exact_contacts).c_str(),
                  ratio(row.false_flags, row.flags).c_str(), ratio(row.end_recalled, row.end_contacts).c_str(),
                  ratio(row.end_false_flags, row.end_flags).c_str(), row.voxel_s, row.exact_s,
                  row.exact_s / row.voxel_s);
      std::fflush(stdout);
      // Which flags the exact engine does not confirm, on stderr beside the table.
      std::fprintf(stderr, "%s at %.2f mm, flags false / all:", row.name.c_str(), size);
      for (const auto& [kind, counts] : row.by_kind) std::fprintf(stderr, " %s %zu/%zu;", kind.c_str(), counts.second, counts.first);
      std::fprintf(stderr, "\n");
      rows.push_back(row);
    }
  }
  if (!csv_path.empty()) {
    std::ofstream out(csv_path);
    core::CsvWriter csv(out, {"case", "voxel_mm", "volume_error", "cutter_error_mean", "cutter_error_max",
                              "contact_volume_error", "contact_area_error", "exact_contacts", "recalled", "flags",
                              "false_flags", "end_contacts", "end_recalled", "end_flags", "end_false_flags",
                              "voxel_s", "exact_s"});
    for (const Row& r : rows) {
      csv.text(r.name).number(r.size_mm).number(r.volume_error).number(r.cutter_error_mean).number(r.cutter_error_max);
      csv.number(r.contact_volume_error).number(r.contact_area_error);
      csv.count(static_cast<long long>(r.exact_contacts)).count(static_cast<long long>(r.recalled));
      csv.count(static_cast<long long>(r.flags)).count(static_cast<long long>(r.false_flags));
      csv.count(static_cast<long long>(r.end_contacts)).count(static_cast<long long>(r.end_recalled));
      csv.count(static_cast<long long>(r.end_flags)).count(static_cast<long long>(r.end_false_flags));
      csv.number(r.voxel_s).number(r.exact_s);
      csv.end_row();
    }
  }
  return failed == 0 ? 0 : 1;
}
