// How fast is the exact engine, where does its time go, and how does its rock grow? Runs each
// case (config overrides on the embedded default case) several times and prints one Markdown
// row per case: medians over the runs of the wall time and of each phase (the swept solids, the
// booleans that take them out of the rock, the chips cut at the steps, the rounding after each
// removal, the contact parts), the removed volume per measured revolution, and the rock's faces
// and the time of the windows (first, last, largest) of the last run. Usage:
//   bitsim_brep_speed [--runs N] [--windows FILE] CASE...
//   CASE: overrides separated by spaces, e.g. "bit.template=single-cutter run.revolutions=10".
//   --windows FILE: the last case's last run, window by window (faces, seconds), as CSV.
//   --region X0,Y0,Z0,X1,Y1,Z1,T0,T1: run every case in that region of interest (a world box,
//   mm, over a time window, s), as `refine` does for a flag.
//   --part NAME: with --region, measure only that part, as `refine` does for a flag's part
//   (V/rev is then that part's, in the box).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "brep/brep_engine.hpp"
#include "core/bit/bit_source.hpp"
#include "core/config/config.hpp"
#include "core/run/simulation.hpp"
#include "core/base/units.hpp"
#include "core/base/wall_clock.hpp"

namespace {

using namespace bitsim;

std::vector<std::string> split_words(const std::string& text) {
  std::istringstream in(text);
  std::vector<std::string> words;
  for (std::string w; in >> w;) words.push_back(w);
  return words;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0 : (v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]));
}

struct Run {
  double wall_s = 0, solids_s = 0, removal_s = 0, chips_s = 0, rounding_s = 0, contacts_s = 0;
  double volume_per_rev = 0;
  brep::BrepWork work;
};

Run run_case(const std::vector<std::string>& overrides, const std::optional<brep::RegionOfInterest>& region) {
  const core::Config config = core::resolve_config(nlohmann::json::object(), "bench", overrides);
  const core::Bit bit = core::load_bit(config.bit);
  const auto motion = core::make_motion(config.motion, bit);
  brep::BrepEngine engine = region ? brep::BrepEngine(config.brep, *region) : brep::BrepEngine(config.brep);
  const core::WallClock::time_point start = core::WallClock::now();
  const core::RunResult result =
      core::run_simulation(core::Case(config, bit, core::make_motion(config.motion, bit)), engine);
  Run r;
  r.wall_s = core::seconds_since(start);
  r.work = engine.brep_work();
  r.solids_s = r.work.sweeps_s;
  r.removal_s = r.work.removal_s;
  r.chips_s = r.work.chips_s;
  r.rounding_s = r.work.settle_s;
  r.contacts_s = r.work.contacts_s;
  double volume = 0, time = 0;
  for (const core::StepResult& s : result.steps) {
    if (!s.measured) continue;
    time += s.t1_s - s.t0_s;
    for (const core::Interaction& i : s.interactions.parts) volume += i.cut.removed_volume_mm3;
  }
  const double revolutions = time * motion->spin_rate_rad_s() / (2 * core::pi);
  r.volume_per_rev = revolutions > 0 ? volume / revolutions : volume;
  return r;
}

}  // namespace

int main(int argc, char** argv) {
  int runs = 3;
  std::string windows_file;
  std::optional<brep::RegionOfInterest> region;
  std::string part;
  std::vector<std::string> cases;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--runs") && i + 1 < argc) {
      runs = std::max(1, std::atoi(argv[++i]));
    } else if (!std::strcmp(argv[i], "--windows") && i + 1 < argc) {
      windows_file = argv[++i];
    } else if (!std::strcmp(argv[i], "--region") && i + 1 < argc) {
      double v[8];
      if (std::sscanf(argv[++i], "%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf", &v[0], &v[1], &v[2], &v[3], &v[4], &v[5], &v[6],
                      &v[7]) != 8) {
        std::fprintf(stderr, "--region wants X0,Y0,Z0,X1,Y1,Z1,T0,T1\n");
        return 2;
      }
      region = brep::RegionOfInterest{};
      region->box.extend(core::Vec3(v[0], v[1], v[2]));
      region->box.extend(core::Vec3(v[3], v[4], v[5]));
      region->t0_s = v[6];
      region->t1_s = v[7];
    } else if (!std::strcmp(argv[i], "--part") && i + 1 < argc) {
      part = argv[++i];
    } else {
      cases.push_back(argv[i]);
    }
  }
  if (!part.empty()) {
    if (!region) {
      std::fprintf(stderr, "--part wants --region\n");
      return 2;
    }
    region->parts = {part};
  }
  if (cases.empty()) cases.push_back("bit.template=single-cutter");
  std::printf("| case | wall s | solids s | removal s | chips s | rounding s | contacts s | windows | sweeps (hulls) | "
              "removals | V/rev mm3 | rock faces (first / last / most) | window s (first / last / most) |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const std::string& c : cases) {
    std::vector<Run> done;
    try {
      for (int k = 0; k < runs; ++k) done.push_back(run_case(split_words(c), region));
    } catch (const std::exception& e) {
      std::printf("| %s | failed: %s |\n", c.c_str(), e.what());
      continue;
    }
    const auto med = [&](double Run::*field) {
      std::vector<double> v;
      for (const Run& r : done) v.push_back(r.*field);
      return median(v);
    };
    const brep::BrepWork& w = done.back().work;
    const auto most_faces = *std::max_element(w.rock_faces.begin(), w.rock_faces.end());
    const auto most_s = *std::max_element(w.window_s.begin(), w.window_s.end());
    std::printf("| %s | %.1f | %.1f | %.1f | %.1f | %.1f | %.1f | %zu | %zu (%zu) | %zu | %.1f | %zu / %zu / %zu | "
                "%.2f / %.2f / %.2f |\n",
                c.c_str(), med(&Run::wall_s), med(&Run::solids_s), med(&Run::removal_s), med(&Run::chips_s),
                med(&Run::rounding_s), med(&Run::contacts_s), w.windows, w.sweeps, w.hull_sweeps,
                w.removals, med(&Run::volume_per_rev),
                w.rock_faces.front(), w.rock_faces.back(), most_faces, w.window_s.front(), w.window_s.back(), most_s);
    std::fflush(stdout);
    if (!windows_file.empty()) {
      std::ofstream out(windows_file);
      out << "window,rock_faces,seconds\n";
      for (std::size_t i = 0; i < w.windows; ++i) out << i << ',' << w.rock_faces[i] << ',' << w.window_s[i] << '\n';
    }
  }
  return 0;
}
