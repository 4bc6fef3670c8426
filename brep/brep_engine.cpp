#include "brep/brep_engine.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <mutex>
#include <string>

#include <tbb/task_arena.h>
#include <tbb/task_group.h>

#include "brep/chip_split.hpp"
#include "brep/engine_state.hpp"
#include "brep/face_labels.hpp"
#include "brep/initial_rock.hpp"
#include "brep/measures.hpp"
#include "brep/step_name.hpp"
#include "core/base/error.hpp"
#include "core/base/units.hpp"
#include "core/base/wall_clock.hpp"
#include "core/run/run_reach.hpp"

namespace bitsim::brep {
namespace {

using core::WallClock;
using core::seconds_since;

constexpr double window_rad = 36 * core::deg;

}  // namespace

BrepEngine::BrepEngine(const core::BrepOptions& options) : impl_(std::make_unique<Impl>()) {
  impl_->options = options;
}

BrepEngine::BrepEngine(const core::BrepOptions& options, const RegionOfInterest& region) : BrepEngine(options) {
  if (!(region.t0_s < region.t1_s))
    throw core::InputError("brep engine: a region of interest needs a time window t0 < t1");
  impl_->region = region;
}

BrepEngine::~BrepEngine() = default;

double BrepEngine::sagitta_tolerance_mm() const { return impl_->options.tolerance_mm; }

// Rough, from above: the rock surface in facets whose sagitta on the reach radius is the
// tolerance (an edge of sqrt(8 R tolerance)), each with its exact-number vertices and halfedges.
double BrepEngine::estimated_memory_bytes(const core::Bit& bit, const core::RunReach& reach) const {
  (void)bit;
  constexpr double bytes_per_facet = 2048;
  const double edge = std::sqrt(8 * reach.max_radius_mm * impl_->options.tolerance_mm);
  return core::rock_surface_estimate_mm2(reach) / (0.5 * edge * edge) * bytes_per_facet;
}

void BrepEngine::start(const core::Bit& bit, const core::RockOptions& rock, const core::Motion& motion,
                       const core::RunReach& reach) {
  Impl& m = *impl_;
  m.aheads.clear();
  m.bit = &bit;
  m.cutters.clear();
  m.work = {};
  m.region_parts.clear();
  if (m.region)
    for (const std::string& name : m.region->parts) {
      std::size_t p = 0;
      while (p < bit.parts.size() && bit.parts[p].name != name) ++p;
      if (p == bit.parts.size())
        throw core::InputError("brep engine: the region of interest's part '" + name + "' is not a part of the bit");
      m.region_parts.push_back(static_cast<int>(p));
    }
  for (std::size_t p = 0; p < bit.parts.size(); ++p) {
    const core::Part& part = bit.parts[p];
    if (core::removes_rock(part.role)) {
      const core::Cutter& c = bit.cutters.at(part.cutter);
      CutterState s{static_cast<int>(p), {}};
      if (c.cylindrical || part.convex_pieces.empty()) {
        if (!c.cylindrical)
          throw core::InputError("brep engine: cutting part '" + part.name + "' is not a chamfered cylinder (" +
                                 c.shape_note + "); the exact engine sweeps only convex pieces");
        s.pieces.push_back(cutter_piece(part.mesh, part.triangle_regions));
      } else {
        for (const core::TriangleMesh& piece : part.convex_pieces) s.pieces.push_back(cutter_piece(piece, {}));
      }
      m.cutters.push_back(std::move(s));
    }
  }
  m.contacts = ContactParts(bit);
  // Leaders first: by azimuth against the turn, starting after the widest gap between cutters,
  // so that within a window a cutter meets only rock the ones before it left.
  const double turn = motion.spin_rate_rad_s() >= 0 ? 1.0 : -1.0;
  std::vector<double> azimuth;
  for (const CutterState& s : m.cutters) {
    const double a = turn * bit.cutters.at(bit.parts[s.part].cutter).angular_position_rad;
    azimuth.push_back(a - 2 * core::pi * std::floor(a / (2 * core::pi)));
  }
  std::vector<double> sorted = azimuth;
  std::sort(sorted.begin(), sorted.end());
  double gap_end = sorted.empty() ? 0 : sorted.front(), widest = -1;
  for (std::size_t i = 0; i < sorted.size(); ++i) {
    const double next = i + 1 < sorted.size() ? sorted[i + 1] : sorted.front() + 2 * core::pi;
    if (next - sorted[i] > widest) {
      widest = next - sorted[i];
      gap_end = next;
    }
  }
  std::vector<std::size_t> order(m.cutters.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  const auto lead = [&](std::size_t i) {
    const double a = azimuth[i] - gap_end;
    return a - 2 * core::pi * std::floor(a / (2 * core::pi));
  };
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return lead(a) > lead(b); });
  std::vector<CutterState> ordered;
  for (const std::size_t i : order) ordered.push_back(std::move(m.cutters[i]));
  m.cutters = std::move(ordered);

  const core::TriangleMesh surface = initial_rock_surface(bit, rock, motion, reach, m.options.tolerance_mm);
  m.rock = ExactSolid::from_mesh(
      surface, rock.initial == core::InitialRock::mesh ? rock.mesh_file + ": rock mesh" : "brep engine: initial rock");
  if (m.region && !m.region->box.empty()) {
    const core::TriangleMesh grid = core::gridded_box_mesh(m.region->box.min, m.region->box.max, clip_cell_mm);
    const ExactSolid box = ExactSolid::from_mesh(grid, "region of interest",
                                                 std::vector<int>(grid.triangles.size(), face_label::clip));
    m.rock = m.rock->intersection(box, "region of interest: the rock in its box");
  }
}

std::size_t BrepEngine::window_steps(const core::Motion& motion, const core::Schedule& schedule) const {
  if (schedule.step_count() == 0) return 1;
  const double step_rad = std::abs(motion.spin_rate_rad_s()) * (schedule.times_s[1] - schedule.times_s[0]);
  if (step_rad <= 0) return schedule.step_count();
  return std::max<std::size_t>(1, static_cast<std::size_t>(std::floor(window_rad / step_rad + 1e-9)));
}

core::StepInteractions BrepEngine::advance(const core::StepSpan& span) { return advance_window({span}).front(); }

std::vector<core::StepInteractions> BrepEngine::advance_window(const std::vector<core::StepSpan>& window) {
  Impl& m = *impl_;
  BrepWork& work = m.work;
  const WallClock::time_point window_start = WallClock::now();
  const std::size_t part_count = m.bit->parts.size();
  std::vector<core::StepInteractions> out(window.size());
  for (core::StepInteractions& step : out) step.parts.resize(part_count);
  // With a region of interest: nothing after its time window, and before it only what the
  // removals leave in its box.
  const double t0 = window.front().times_s.front();
  if (m.region && t0 >= m.region->t1_s) {
    for (core::StepInteractions& step : out) step.recorded = false;
    return out;
  }
  const bool measuring = m.measures(window);

  const WindowPoses at(window);
  const std::vector<core::Pose>& poses = at.poses;
  const std::vector<std::size_t>& step_end = at.step_end;
  const std::string steps = window.size() == 1 ? step_name(window, 0)
                                               : "steps " + std::to_string(window.front().index) + " to " +
                                                     std::to_string(window.back().index);

  // The removals, one after another on the rock, on this thread; each chip they remove is cut
  // into the steps' chips as soon as it is removed, on the other core, and after the last
  // removal, the contact parts' overlaps with the rock the window leaves are measured beside
  // what chips are left, on both. (The phases' seconds are then each task's own, summed.) The
  // removals run isolated: waiting inside their own parallel loops, this thread does not take
  // up a chip, which would hold up the rock's chain.
  struct ChipJob {
    std::size_t cutter;
    const CutterPiece* piece;
    const Sweep* sweep;
    ExactSolid chip;
  };
  std::deque<std::vector<Sweep>> kept;  // the sweeps the jobs cut by: their addresses stay
  std::deque<ChipJob> jobs;             // the same
  std::vector<std::string> names;
  for (const CutterState& cutter : m.cutters) names.push_back("part '" + m.bit->parts[cutter.part].name + "'");
  std::vector<std::vector<StepChip>> chips(m.cutters.size(), std::vector<StepChip>(window.size()));
  std::mutex adding, timing;
  const auto timed = [&timing](double& phase_s, WallClock::time_point since) {
    const std::lock_guard<std::mutex> lock(timing);
    phase_s += seconds_since(since);
  };
  tbb::task_group tasks;
  const auto cut_chip = [&](ChipJob& job) {
    tasks.run([&, job = &job] {
      const WallClock::time_point start = WallClock::now();
      split_chip(job->chip, *job->piece, *job->sweep, poses, step_end, window, chips[job->cutter], names[job->cutter],
                 adding);
      timed(work.chips_s, start);
    });
  };
  const std::vector<PlannedSweep> planned = m.planned(window, at, measuring, kept);
  try {
    tbb::this_task_arena::isolate([&] {
      const RemovedChip removed = [&](const PlannedSweep& sweep, ExactSolid chip) {
        cut_chip(jobs.emplace_back(ChipJob{sweep.cutter, sweep.piece, sweep.sweep, std::move(chip)}));
      };
      for (const std::vector<PlannedSweep>& group : groups_apart(planned))
        m.take_together(group, names, poses, step_end, steps, kept, removed);
    });
  } catch (...) {
    // The chips already given out read this window's sweeps and poses: they must end first.
    // The removal's failure is the one told (a chip's would be of the same window).
    tasks.cancel();
    try {
      tasks.wait();
    } catch (...) {
    }
    throw;
  }
  if (measuring)
    m.contacts.measure(
        *m.rock, window, steps,
        [&m](int part, const core::Box& box) { return m.measures_part(part) && m.in_region(box); }, out, tasks,
        [&](double seconds) {
          const std::lock_guard<std::mutex> lock(timing);
          work.contacts_s += seconds;
        });
  tasks.wait();
  for (std::size_t c = 0; c < m.cutters.size(); ++c)
    for (std::size_t k = 0; k < window.size(); ++k)
      out[k].parts[m.cutters[c].part].cut = cut_record(chips[c][k].sums, chips[c][k].front, chips[c][k].depth_mm);
  for (std::size_t k = 0; k < window.size(); ++k) {
    if (measuring && m.records(window[k])) continue;
    out[k].parts.assign(part_count, core::Interaction{});
    out[k].recorded = false;
  }

  ++work.windows;
  work.rock_faces.push_back(m.rock->face_count());
  work.window_s.push_back(seconds_since(window_start));
  return out;
}

core::EngineWork BrepEngine::work() const {
  const BrepWork& w = impl_->work;
  core::EngineWork out;
  out.sweep_s = w.sweeps_s + w.removal_s + w.chips_s + w.settle_s;
  out.write_s = w.removal_s + w.settle_s;
  out.measures_s = w.contacts_s;
  out.sweep_phases_s = {{"solids", w.sweeps_s}, {"removal", w.removal_s}, {"chips", w.chips_s}, {"rounding", w.settle_s}};
  return out;
}

const BrepWork& BrepEngine::brep_work() const { return impl_->work; }

core::TriangleMesh BrepEngine::rock_surface() const { return impl_->rock->mesh(); }

}  // namespace bitsim::brep
