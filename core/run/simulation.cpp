#include "core/run/simulation.hpp"

#include <algorithm>
#include <cassert>
#include <string>

#include "core/base/error.hpp"
#include "core/base/text.hpp"
#include "core/base/wall_clock.hpp"
#include "core/run/run_guard.hpp"

namespace bitsim::core {
namespace {

using Clock = WallClock;

// Radius of the sphere about the B origin that holds every part: substeps keep the sagitta of
// the farthest point of the bit within the engine's tolerance.
double bit_radius(const Bit& bit) {
  double r = 0;
  for (const Part& part : bit.parts)
    for (const Vec3& v : part.mesh.vertices) r = std::max(r, v.norm());
  return r;
}

StepSpan make_span(const Motion& motion, const Schedule& schedule, std::size_t k, int substeps) {
  StepSpan span;
  span.index = k;
  span.t0_s = schedule.times_s[k];
  span.t1_s = schedule.times_s[k + 1];
  span.measured = schedule.measured(k);
  for (int i = 0; i <= substeps; ++i) {
    const double t = i == substeps ? span.t1_s : span.t0_s + (span.t1_s - span.t0_s) * i / substeps;
    span.times_s.push_back(t);
    span.poses.push_back(motion.pose(t));
  }
  return span;
}

LoadContext load_context(const Case& c) {
  return {c.bit().diameter_mm, c.motion().rop_mm_s(), c.motion().spin_rate_rad_s(), c.walk_reference_rad()};
}

}  // namespace

void complete_cut_record(CutRecord& record, const Twist& twist, const Vec3& origin, double dt_s) {
  record.velocity_mm_s = twist.velocity_at(record.centroid, origin);
  const double speed = record.velocity_mm_s.norm();
  record.section_mm2 = (speed > 0 && dt_s > 0) ? record.removed_volume_mm3 / (speed * dt_s) : 0.0;
}

// Velocities are taken at mid-step, where the removed chip's centroid lies on average.
void complete_step(StepResult& step, const Case& c) {
  const Bit& bit = c.bit();
  const Motion& motion = c.motion();
  assert(step.interactions.parts.size() == bit.parts.size());
  const double t_mid = 0.5 * (step.t0_s + step.t1_s);
  const Twist twist = motion.twist(t_mid);
  const Pose pose_mid = motion.pose(t_mid);
  const Vec3 origin = pose_mid.translation;
  step.forces.assign(bit.parts.size(), PartForce{});
  for (std::size_t p = 0; p < bit.parts.size(); ++p) {
    Interaction& record = step.interactions.parts[p];
    record.part = static_cast<int>(p);
    const Part& part = bit.parts[p];
    if (removes_rock(part.role)) {
      if (record.cut.removed_volume_mm3 <= 0) continue;
      complete_cut_record(record.cut, twist, origin, step.t1_s - step.t0_s);
      const RockLayer& layer = layer_at(c.rock(), record.cut.centroid);
      step.forces[p] = cutting_force(record.cut, bit.cutters.at(part.cutter), layer.cutting);
    } else {
      if (record.contact.area_mm2 <= 0) continue;
      record.contact.velocity_mm_s = twist.velocity_at(record.contact.centroid, origin);
      const RockLayer& layer = layer_at(c.rock(), record.contact.centroid);
      step.forces[p] = contact_force(record.contact, layer.contact);
    }
  }
  std::vector<PartRole> roles;
  for (const Part& part : bit.parts) roles.push_back(part.role);
  step.loads = bit_loads(step.forces, roles, pose_mid, load_context(c));
}

RunResult run_simulation(const Case& c, Engine& engine, ProgressHook* progress, RockObserver* observer) {
  const Clock::time_point run_start = Clock::now();
  const Bit& bit = c.bit();
  const Motion& motion = c.motion();
  RunResult result;
  result.engine = engine.name();
  RunTimes& times = result.times;
  Clock::time_point phase = Clock::now();
  const StepPlan plan = plan_steps(motion, c.run());
  const RunReach reach = run_reach(bit, motion, plan.end_time_s);
  check_run_fits(c, engine, plan, reach);
  result.schedule = make_schedule(motion, c.run());
  times.kinematics_s += seconds_since(phase);
  phase = Clock::now();
  engine.start(bit, c.rock(), motion, reach);
  times.start_s = seconds_since(phase);

  const double radius = bit_radius(bit);
  const std::size_t total = result.schedule.step_count();
  const std::size_t window_steps = std::max<std::size_t>(1, engine.window_steps(motion, result.schedule));
  result.steps.reserve(total);
  const auto window_from = [&](std::size_t first) {
    std::vector<StepSpan> window;
    for (std::size_t k = first; k < std::min(total, first + window_steps); ++k) {
      const double t0 = result.schedule.times_s[k], t1 = result.schedule.times_s[k + 1];
      const int substeps = substep_count(motion, t0, t1, radius, engine.sagitta_tolerance_mm());
      window.push_back(make_span(motion, result.schedule, k, substeps));
    }
    return window;
  };
  phase = Clock::now();
  std::vector<StepSpan> window = window_from(0);
  times.kinematics_s += seconds_since(phase);
  for (std::size_t first = 0; first < total; first += window_steps) {
    if (progress && progress->cancelled())
      throw Cancelled("cancelled at step " + std::to_string(first) + " of " + std::to_string(total) + " (t = " +
                      format_number(result.schedule.times_s[first]) + " s); nothing written");
    const std::size_t end = std::min(total, first + window_steps);
    phase = Clock::now();
    std::vector<StepSpan> next = window_from(end);
    times.kinematics_s += seconds_since(phase);
    if (!next.empty()) engine.look_ahead(next);
    phase = Clock::now();
    std::vector<StepInteractions> interactions = engine.advance_window(window);
    times.engine_s += seconds_since(phase);
    if (interactions.size() != window.size()) {
      throw RunError(engine.name() + " engine: steps " + std::to_string(first) + " to " + std::to_string(end - 1) +
                     " returned records for " + std::to_string(interactions.size()) + " steps");
    }
    phase = Clock::now();
    for (std::size_t w = 0; w < window.size(); ++w) {
      const StepSpan& span = window[w];
      StepResult step;
      step.index = span.index;
      step.t0_s = span.t0_s;
      step.t1_s = span.t1_s;
      step.measured = span.measured;
      step.substeps = static_cast<int>(span.poses.size()) - 1;
      step.bit_angle_rad = motion.spin_rate_rad_s() * span.t1_s;
      step.pose = span.poses.back();
      step.interactions = std::move(interactions[w]);
      if (step.interactions.parts.size() != bit.parts.size()) {
        throw RunError(engine.name() + " engine: step " + std::to_string(step.index) + " returned " +
                       std::to_string(step.interactions.parts.size()) + " part records for " +
                       std::to_string(bit.parts.size()) + " parts");
      }
      complete_step(step, c);
      // Where on the parts the warm-up touched is no result's (the rubbing map covers the
      // measured steps): not kept through the run.
      if (!step.measured)
        for (Interaction& part : step.interactions.parts) part.contact.facets = {};
      result.steps.push_back(std::move(step));
    }
    times.forces_s += seconds_since(phase);
    if (observer) observer->at_step_end(result.steps.back(), engine);
    if (progress) progress->on_step(end, total);
    window = std::move(next);
  }
  result.work = engine.work();
  times.total_s = seconds_since(run_start);
  return result;
}

std::vector<std::pair<std::string, double>> run_phases(const RunResult& run) {
  const RunTimes& t = run.times;
  std::vector<std::pair<std::string, double>> phases{
      {"start", t.start_s}, {"kinematics", t.kinematics_s}, {"sweep", run.work.sweep_s}};
  for (const auto& [name, seconds] : run.work.sweep_phases_s) phases.emplace_back("sweep: " + name, seconds);
  phases.emplace_back("measures", run.work.measures_s);
  phases.emplace_back("forces", t.forces_s);
  // The progress display and whatever else the phases above do not cover.
  phases.emplace_back("other", std::max(0.0, t.total_s - t.start_s - t.kinematics_s - run.work.sweep_s -
                                                 run.work.measures_s - t.forces_s));
  return phases;
}

}  // namespace bitsim::core
