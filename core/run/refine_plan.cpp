#include "core/run/refine_plan.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "core/base/units.hpp"
#include "core/physics/forces.hpp"
#include "core/physics/rock.hpp"
#include "core/run/refined_run.hpp"

namespace bitsim::core {
namespace {

// The torque (N m) of `force` at `point` about the bit axis of `pose` (W).
double axial_torque_Nm(const Vec3& force, const Vec3& point, const Pose& pose) {
  const Vec3 axis = pose.rotation * Vec3::UnitZ();
  return std::abs((point - pose.translation).cross(force).dot(axis)) / 1000;
}

}  // namespace

std::vector<ExactRunPlan> region_runs(const std::vector<Flag>& flags, double margin_mm) {
  std::vector<std::size_t> order(flags.size());
  std::iota(order.begin(), order.end(), 0);
  // By part, then by start: a part's flags whose windows chain are then neighbours.
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return flags[a].part != flags[b].part ? flags[a].part < flags[b].part : flags[a].t0_s < flags[b].t0_s;
  });
  std::vector<ExactRunPlan> runs;
  for (const std::size_t f : order) {
    const Flag& flag = flags[f];
    ExactRunPlan* last = runs.empty() ? nullptr : &runs.back();
    if (last && last->parts.front() == flag.part && flag.t0_s <= last->t1_s) {
      last->t1_s = std::max(last->t1_s, flag.t1_s);
      last->box.extend(flag.box.grown(margin_mm));
      last->flags.push_back(f);
      continue;
    }
    runs.push_back({flag.box.grown(margin_mm), flag.t0_s, flag.t1_s, {flag.part}, {f}});
  }
  std::sort(runs.begin(), runs.end(), [](const ExactRunPlan& a, const ExactRunPlan& b) {
    return *std::min_element(a.flags.begin(), a.flags.end()) < *std::min_element(b.flags.begin(), b.flags.end());
  });
  for (ExactRunPlan& run : runs) std::sort(run.flags.begin(), run.flags.end());
  return runs;
}

ExactRunPlan whole_run(const std::vector<Flag>& flags) {
  ExactRunPlan run;
  if (flags.empty()) return run;
  run.t0_s = flags.front().t0_s;
  run.t1_s = flags.front().t1_s;
  for (std::size_t f = 0; f < flags.size(); ++f) {
    run.t0_s = std::min(run.t0_s, flags[f].t0_s);
    run.t1_s = std::max(run.t1_s, flags[f].t1_s);
    if (std::find(run.parts.begin(), run.parts.end(), flags[f].part) == run.parts.end()) run.parts.push_back(flags[f].part);
    run.flags.push_back(f);
  }
  std::sort(run.parts.begin(), run.parts.end());
  return run;
}

FlagEffect flag_effect(const Flag& flag, const Case& c, const RunResult& voxel, double voxel_mm) {
  FlagEffect out;
  const auto p = static_cast<std::size_t>(flag.part);
  if (flag.reason != "near_miss") {
    out.basis = "the part's largest force over the flag's steps (voxel)";
    for (const StepResult& step : voxel.steps) {
      if (!overlaps(step, flag.t0_s, flag.t1_s) || p >= step.forces.size()) continue;
      const PartForce& f = step.forces[p];
      const double force = f.force_N.norm();
      if (force <= out.force_N) continue;
      out.force_N = force;
      out.torque_Nm = axial_torque_Nm(f.force_N, f.point, step.pose);
    }
    return out;
  }
  out.basis = "Hertz force of a contact as deep as the voxels cannot tell from clearance, over the flag box's largest face";
  const Vec3 size = flag.box.empty() ? Vec3::Zero() : Vec3(flag.box.max - flag.box.min);
  ContactRecord contact;
  contact.area_mm2 = std::max({size.x() * size.y(), size.y() * size.z(), size.z() * size.x()});
  contact.mean_penetration_mm = contact_resolution_voxels * voxel_mm;
  contact.overlap_volume_mm3 = contact.mean_penetration_mm * contact.area_mm2;
  if (!(contact.area_mm2 > 0)) return out;
  const Vec3 centre = 0.5 * (flag.box.min + flag.box.max);
  const HertzOptions& model = layer_at(c.rock(), centre).contact;
  out.force_N = contact_force(contact, model).normal_N;
  // The friction acts across the bit axis at the box's centre: its torque, at most.
  for (const StepResult& step : voxel.steps) {
    if (!overlaps(step, flag.t0_s, flag.t1_s)) continue;
    const Vec3 axis = step.pose.rotation * Vec3::UnitZ();
    const Vec3 arm = centre - step.pose.translation;
    const double radius = (arm - arm.dot(axis) * axis).norm();
    out.torque_Nm = std::max(out.torque_Nm, model.friction * out.force_N * radius / 1000);
  }
  return out;
}

std::vector<std::size_t> top_flags(const std::vector<FlagEffect>& effects, std::size_t k) {
  std::vector<std::size_t> order(effects.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    if (effects[a].force_N != effects[b].force_N) return effects[a].force_N > effects[b].force_N;
    return effects[a].torque_Nm > effects[b].torque_Nm;
  });
  order.resize(std::min(k, order.size()));
  std::sort(order.begin(), order.end());
  return order;
}

}  // namespace bitsim::core
