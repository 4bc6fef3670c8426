// Refusing a run that could not finish before it allocates anything (run_guard.hpp).
#include "core/run/run_guard.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <string>

#include <sys/resource.h>

#include "core/base/error.hpp"
#include "core/base/text.hpp"
#include "core/run/simulation.hpp"

namespace bitsim::core {
namespace {

constexpr double bytes_per_gb = 1e9;
constexpr double process_bytes = 40e6;  // the program, its libraries and threads, before any rock

// The first number on the line of /proc/meminfo that starts with `key`, in bytes; infinity
// where there is none.
double meminfo_bytes(const std::string& key) {
  std::ifstream in("/proc/meminfo");
  std::string name;
  double kib = 0;
  std::string unit;
  while (in >> name >> kib >> unit)
    if (name == key) return kib * 1024;
  return std::numeric_limits<double>::infinity();
}

// The cgroup (v2) this process is in: its memory limit less what it uses; infinity without one.
double cgroup_room_bytes() {
  std::ifstream max("/sys/fs/cgroup/memory.max"), current("/sys/fs/cgroup/memory.current");
  std::string limit;
  double used = 0;
  if (!(max >> limit) || limit == "max" || !(current >> used)) return std::numeric_limits<double>::infinity();
  return std::max(0.0, std::stod(limit) - used);
}

double address_space_room_bytes() {
  rlimit limit{};
  if (::getrlimit(RLIMIT_AS, &limit) != 0 || limit.rlim_cur == RLIM_INFINITY)
    return std::numeric_limits<double>::infinity();
  return static_cast<double>(limit.rlim_cur);
}

std::string gigabytes(double bytes) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g GB", bytes / bytes_per_gb);
  return text;
}

// What the run's step count comes from, named by its keys.
std::string steps_come_from(const Case& c) {
  const MotionType type = c.motion().type();
  if (type == MotionType::linear) return "the pass's length at run.step_mm";
  if (type == MotionType::table)
    return c.motion().spin_rate_rad_s() > 0 ? "the table's duration at run.step_deg" : "the table's travel at run.step_mm";
  return "run.warmup_revolutions + run.revolutions at run.step_deg";
}

}  // namespace

double available_memory_bytes() {
  return std::min({meminfo_bytes("MemAvailable:"), cgroup_room_bytes(), address_space_room_bytes()});
}

double step_results_bytes(const Bit& bit, double steps) {
  const double per_part = sizeof(Interaction) + sizeof(PartForce);
  return steps * (sizeof(StepResult) + per_part * static_cast<double>(bit.parts.size()));
}

void check_run_fits(const Case& c, const Engine& engine, const StepPlan& plan, const RunReach& reach) {
  const double set_gb = c.run().max_memory_gb;
  const double limit = set_gb > 0 ? set_gb * bytes_per_gb : available_memory_bytes();
  const std::string against = set_gb > 0 ? "run.max_memory = " + gigabytes(limit)
                                         : gigabytes(limit) + " available (run.max_memory sets another limit)";
  const double results = step_results_bytes(c.bit(), plan.steps);
  if (!(results <= limit))
    throw InputError(format_number(plan.steps) + " steps (" + steps_come_from(c) + "): their results alone would take " +
                     gigabytes(results) + ", more than " + against);
  const double rock = engine.estimated_memory_bytes(c.bit(), reach) + process_bytes;
  if (!(rock + results <= limit))
    throw InputError(engine.name() + " engine: its rock and parts would take " +
                     (std::isfinite(rock) ? "about " + gigabytes(rock) + " (" + gigabytes(rock + results) + " with the results)"
                                          : "more memory than any machine has") +
                     ", more than " + against + "; " +
                     (engine.name() == "voxel" ? "a larger voxel.size" : "a larger brep.tolerance") +
                     " or a smaller run needs less");
}

}  // namespace bitsim::core
