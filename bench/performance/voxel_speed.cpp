// How fast is the voxel engine, where does its time go, and how does it grow?
// Runs each case (a list of config overrides on the embedded default case) several times, each
// run in a child process of its own so that its peak memory is its own, and prints one Markdown
// row per case: medians over the runs of the wall time and of each phase, the peak resident
// memory, and the work counts that say how close the sweep comes to touching each changed
// voxel once. Usage:
//   bitsim_voxel_speed [--runs N] [CASE...]
//   CASE: overrides separated by spaces, e.g. "voxel.size=0.1" or "bit.cutter.diameter=11";
//         "" (the default) is the embedded default case. The word "tables=mesh" among them
//         sweeps every diamond table as the convex mesh it is generated as (72 facets around)
//         instead of as the analytic cylinder: the cost of a bit of shaped or imported cutters;
//         "tables=mesh:N" as a mesh of N facets around (a finely tessellated CAD table).
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "core/bit/bit_source.hpp"
#include "core/config/config.hpp"
#include "core/bit/cutter_geometry.hpp"
#include "tools/huge_pages.hpp"
#include "core/results/results.hpp"
#include "core/run/simulation.hpp"
#include "core/base/units.hpp"
#include "core/base/wall_clock.hpp"
#include "voxel/voxel_engine.hpp"

namespace {

using namespace bitsim;
using Clock = core::WallClock;
using core::seconds_since;

// What one run reports to the parent, as plain numbers through a pipe.
struct Measured {
  double wall_s = 0, start_s = 0, kinematics_s = 0, sweep_s = 0, write_s = 0, measures_s = 0, forces_s = 0,
         output_s = 0;
  double steps = 0, cutters = 0, voxel_mm = 0, changed = 0, tested = 0, evaluations = 0, samples = 0, sub_blocks = 0;
  double volume_error_pct = 0;  // removed volume per revolution against pi R^2 p
  double peak_gb = 0;           // filled in by the parent
};

std::vector<std::string> split_words(const std::string& text) {
  std::istringstream in(text);
  std::vector<std::string> words;
  for (std::string w; in >> w;) words.push_back(w);
  return words;
}

// Every cutter's table swept as a mesh, a convex piece, rather than as the analytic cylinder:
// its own (facets 0) or one of `facets` facets around.
void tables_as_meshes(core::Bit& bit, int facets) {
  for (core::Part& part : bit.parts) {
    if (!core::removes_rock(part.role)) continue;
    core::Cutter& c = bit.cutters.at(part.cutter);
    if (facets > 0) {
      core::CutterDesign design;
      design.diameter_mm = c.design.diameter_mm;
      design.table_thickness_mm = c.design.table_thickness_mm;
      design.chamfer_size_mm = c.design.chamfer_size_mm;
      design.chamfer_angle_rad = c.design.chamfer_angle_rad;
      design.segments = facets;
      part.mesh = core::placed(core::local_cutter_meshes(design), core::revolution_frame(c.face_centre, c.axis)).table;
    }
    part.convex_pieces = {part.mesh};
    c.cylindrical = false;
  }
}

Measured run_case(std::vector<std::string> overrides) {
  const Clock::time_point begin = Clock::now();
  const auto mesh_word = std::find_if(overrides.begin(), overrides.end(),
                                      [](const std::string& w) { return w.rfind("tables=mesh", 0) == 0; });
  const bool mesh_tables = mesh_word != overrides.end();
  const int facets = mesh_tables && mesh_word->size() > 12 ? std::atoi(mesh_word->c_str() + 12) : 0;
  if (mesh_tables) overrides.erase(mesh_word);
  const core::Config config = core::resolve_config(nlohmann::json::object(), "bench", overrides);
  core::Bit bit = core::load_bit(config.bit);
  if (mesh_tables) tables_as_meshes(bit, facets);
  const core::Case run_case(config, bit, core::make_motion(config.motion, bit));
  voxel::VoxelEngine engine(config.voxel);
  const core::RunResult run = core::run_simulation(run_case, engine);

  const Clock::time_point output_start = Clock::now();
  const std::string folder = std::filesystem::temp_directory_path() / ("bitsim_speed_" + std::to_string(getpid()));
  core::write_results(folder, run_case, run, {seconds_since(begin), {}});
  Measured m;
  m.output_s = seconds_since(output_start);
  std::filesystem::remove_all(folder);
  m.wall_s = seconds_since(begin);

  m.start_s = run.times.start_s;
  m.kinematics_s = run.times.kinematics_s;
  m.sweep_s = run.work.sweep_s;
  m.write_s = run.work.write_s;
  m.measures_s = run.work.measures_s;
  m.forces_s = run.times.forces_s;
  m.steps = static_cast<double>(run.steps.size());
  m.cutters = static_cast<double>(bit.cutters.size());
  m.voxel_mm = config.voxel.size_mm;
  m.changed = static_cast<double>(run.work.cells_changed);
  m.tested = static_cast<double>(run.work.cells_tested);
  m.evaluations = static_cast<double>(run.work.distance_evaluations);
  m.samples = static_cast<double>(run.work.contact_samples);
  m.sub_blocks = static_cast<double>(run.work.contact_sub_blocks);

  double volume = 0, measured_s = 0;
  for (const auto& step : run.steps) {
    if (!step.measured) continue;
    measured_s += step.t1_s - step.t0_s;
    for (const auto& part : step.interactions.parts) volume += part.cut.removed_volume_mm3;
  }
  const double revolutions = measured_s * run_case.motion().spin_rate_rad_s() / (2 * core::pi);
  const double r = bit.reach_radius_mm();
  const double per_rev_expected = core::pi * r * r * run_case.motion().rop_mm_s() * 2 * core::pi / run_case.motion().spin_rate_rad_s();
  m.volume_error_pct = revolutions > 0 ? 100 * (volume / revolutions / per_rev_expected - 1) : NAN;
  return m;
}

// One run in a child process: its numbers come back through a pipe, its peak memory from wait4.
Measured run_in_child(const std::vector<std::string>& overrides) {
  int fds[2];
  if (pipe(fds) != 0) { std::perror("pipe"); std::exit(1); }
  const pid_t child = fork();
  if (child < 0) { std::perror("fork"); std::exit(1); }
  if (child == 0) {
    close(fds[0]);
    int status = 0;
    try {
      const Measured m = run_case(overrides);
      if (write(fds[1], &m, sizeof m) != static_cast<ssize_t>(sizeof m)) status = 1;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "bitsim_voxel_speed: %s\n", e.what());
      status = 1;
    }
    close(fds[1]);
    _exit(status);
  }
  close(fds[1]);
  Measured m;
  const bool complete = read(fds[0], &m, sizeof m) == static_cast<ssize_t>(sizeof m);
  close(fds[0]);
  int status = 0;
  rusage usage{};
  wait4(child, &status, 0, &usage);
  if (!complete || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::fprintf(stderr, "bitsim_voxel_speed: a run failed\n");
    std::exit(1);
  }
  m.peak_gb = usage.ru_maxrss / (1024.0 * 1024.0);  // ru_maxrss is in KiB on Linux
  return m;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// The median over the runs of one field.
template <class Field>
double median_of(const std::vector<Measured>& runs, Field field) {
  std::vector<double> v;
  for (const Measured& m : runs) v.push_back(m.*field);
  return median(v);
}

}  // namespace

int main(int argc, char** argv) {
  bitsim::tools::restart_with_huge_pages(argv);  // as the bitsim command does
  int runs = 3;
  std::vector<std::string> cases;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--runs") == 0 && i + 1 < argc) runs = std::max(1, std::atoi(argv[++i]));
    else cases.emplace_back(argv[i]);
  }
  if (cases.empty()) cases.emplace_back("");

  std::printf("| case | voxel mm | cutters | steps | wall s (median; min-max) | peak GB | start | kinematics | sweep "
              "(of it writing) | measures | forces | output | V/rev error | changed voxels/step | tested/changed | "
              "evaluations/changed | sweep ns/changed | writing ns/changed | contact samples/step | contact sub-blocks/step |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const std::string& text : cases) {
    std::vector<Measured> results;
    for (int r = 0; r < runs; ++r) {
      results.push_back(run_in_child(split_words(text)));
      std::fprintf(stderr, "%s: run %d of %d: %.2f s\n", text.empty() ? "default" : text.c_str(), r + 1, runs,
                   results.back().wall_s);
    }
    double lo = 1e300, hi = 0;
    for (const Measured& m : results) { lo = std::min(lo, m.wall_s); hi = std::max(hi, m.wall_s); }
    const Measured& any = results.front();  // counts are the same in every run
    const double sweep = median_of(results, &Measured::sweep_s), write = median_of(results, &Measured::write_s);
    std::printf("| %s | %.2f | %.0f | %.0f | %.2f; %.2f-%.2f | %.2f | %.2f | %.3f | %.2f (%.2f) | %.2f | %.3f | %.2f | "
                "%+.2f %% | %.0f | %.2f | %.2f | %.0f | %.0f | %.0f | %.0f |\n",
                text.empty() ? "default" : text.c_str(), any.voxel_mm, any.cutters, any.steps,
                median_of(results, &Measured::wall_s), lo, hi, median_of(results, &Measured::peak_gb),
                median_of(results, &Measured::start_s), median_of(results, &Measured::kinematics_s), sweep, write,
                median_of(results, &Measured::measures_s), median_of(results, &Measured::forces_s),
                median_of(results, &Measured::output_s), any.volume_error_pct, any.changed / any.steps,
                any.tested / std::max(1.0, any.changed), any.evaluations / std::max(1.0, any.changed),
                1e9 * sweep / std::max(1.0, any.changed), 1e9 * write / std::max(1.0, any.changed),
                any.samples / any.steps, any.sub_blocks / any.steps);
    std::fflush(stdout);
  }
  return 0;
}
