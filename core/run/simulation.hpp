#pragma once
/// @file simulation.hpp
/// @brief The engine-independent stepping loop: schedule, substeps, engine calls, then the
/// forces layer and bit loads for every step. Results depend on the engine only through the
/// geometry it measures: velocities, cut sections and forces are all derived here.

#include <string>
#include <utility>
#include <vector>

#include "core/motion/schedule.hpp"
#include "core/physics/loads.hpp"
#include "core/run/case.hpp"
#include "core/run/engine.hpp"

namespace bitsim::core {

/// Progress and cancellation. The default does nothing and never cancels.
class ProgressHook {
public:
  virtual ~ProgressHook() = default;
  /// Called after each completed step.
  virtual void on_step(std::size_t done, std::size_t total) { (void)done; (void)total; }
  /// A fractional count of work done (a sweep: whole sets done plus the running sets' parts);
  /// by default the whole part goes to on_step.
  virtual void on_progress(double done, std::size_t total) { on_step(static_cast<std::size_t>(done), total); }
  /// Polled before each step; true stops the run with Cancelled ("cancelled at step N ...").
  virtual bool cancelled() const { return false; }
};

struct StepResult {
  std::size_t index = 0;
  double t0_s = 0, t1_s = 0;
  bool measured = false;
  int substeps = 1;
  double bit_angle_rad = 0;        ///< nominal bit rotation at t1 (spin rate x t1)
  Pose pose;                       ///< bit pose at t1
  StepInteractions interactions;   ///< one per part, velocities and sections filled in
  std::vector<PartForce> forces;   ///< one per part
  StepLoads loads;
};

/// Wall time of the stepping loop's phases, s.
struct RunTimes {
  double total_s = 0;       ///< the whole of run_simulation
  double start_s = 0;       ///< Engine::start: the rock and the engine's per-part data
  double kinematics_s = 0;  ///< schedule, reach, substeps, poses and twists
  double engine_s = 0;      ///< Engine::advance (EngineWork splits it)
  double forces_s = 0;      ///< velocities, sections, forces and loads
};

struct RunResult {
  std::string engine;       ///< Engine::name() of the engine that ran (refine's: "voxel+brep")
  Schedule schedule;
  std::vector<StepResult> steps;
  RunTimes times;
  EngineWork work;          ///< the engine's account at the end of the run
};

/// Told each time the engine's rock stands at the end of a step: after every step for an engine
/// that advances step by step, after each window's last step for one that advances by windows
/// (the exact engine). To export the run as it goes (`simulate --export-series`).
class RockObserver {
public:
  virtual ~RockObserver() = default;
  virtual void at_step_end(const StepResult& step, const Engine& engine) = 0;
};

/// Runs the whole schedule of `c` on `engine` (start() included).
/// @throw RunError if the engine fails, returns records for the wrong number of parts, or the
///        run is cancelled through `progress`.
RunResult run_simulation(const Case& c, Engine& engine, ProgressHook* progress = nullptr,
                         RockObserver* observer = nullptr);

/// Where the run's wall time went, named as results report it: start, kinematics, sweep and
/// the engine's parts of it, measures, forces, and other (what none of those covers).
std::vector<std::pair<std::string, double>> run_phases(const RunResult& run);

/// The forces layer on one step's interaction records, as run_simulation applies it after each
/// engine call: velocities, sections, part forces (step.forces) and bit loads (step.loads).
/// For records changed afterwards (refine puts the exact engine's in place of the voxel ones).
/// `step.interactions.parts` must hold one record per part of the case's bit.
void complete_step(StepResult& step, const Case& c);

/// Fills the velocity of `record` (from `twist` at bit origin `origin`) and the cut section
/// removed_volume / (|v| dt). Shared by every engine's records.
void complete_cut_record(CutRecord& record, const Twist& twist, const Vec3& origin, double dt_s);

}  // namespace bitsim::core
