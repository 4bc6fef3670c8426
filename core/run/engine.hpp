#pragma once
/// @file engine.hpp
/// @brief The interface both geometric engines (voxel, brep) implement. The stepping loop
/// (simulation.hpp) drives it; tests drive the loop with a fake engine.

#include <string>
#include <utility>
#include <vector>

#include "core/bit/bit.hpp"
#include "core/mesh/mesh.hpp"
#include "core/motion/motion.hpp"
#include "core/motion/schedule.hpp"
#include "core/physics/interaction.hpp"
#include "core/physics/rock.hpp"
#include "core/run/run_reach.hpp"

namespace bitsim::core {

/// One step handed to an engine: the bit's poses at every substep boundary. Parts are rigid in
/// B, so every part's pose is the bit's.
struct StepSpan {
  std::size_t index = 0;       ///< step number, 0-based
  double t0_s = 0, t1_s = 0;
  bool measured = false;       ///< false during warm-up
  std::vector<double> times_s; ///< substep boundaries; front() == t0_s, back() == t1_s
  std::vector<Pose> poses;     ///< bit pose (B -> W) at each boundary
};

/// Where an engine's time went since start() and how much geometric work it did: what the
/// benchmarks report. Times are wall seconds summed over the steps.
struct EngineWork {
  double sweep_s = 0;                    ///< removal by the cutting parts, with the chip measures
  double write_s = 0;                    ///< of sweep_s: writing the changes into the rock (each changed cell once)
  double measures_s = 0;                 ///< contact parts and flags
  std::size_t cells_changed = 0;         ///< voxels the removal wrote (voxel engine)
  std::size_t cells_tested = 0;          ///< voxels whose swept-volume distance was computed
  std::size_t distance_evaluations = 0;  ///< cutting-part distance evaluations, all levels
  std::size_t contact_samples = 0;       ///< contact-part surface samples measured (not ruled out by blocks)
  std::size_t contact_sub_blocks = 0;    ///< contact-part sub-blocks tested one by one (not ruled out by blocks)
  /// The sweep's own phases, named, s (the exact engine's solids, removal, chips, rounding);
  /// empty for an engine that does not split it.
  std::vector<std::pair<std::string, double>> sweep_phases_s;
};

class Engine {
public:
  virtual ~Engine() = default;

  /// "voxel" or "brep".
  virtual std::string name() const = 0;
  /// Largest sagitta (mm) the engine accepts between consecutive substep poses.
  virtual double sagitta_tolerance_mm() const = 0;
  /// Builds the initial rock and whatever the engine keeps per part. Called once, with where
  /// the bit's parts go over the whole run, so the engine can build its rock only there.
  /// @throw InputError for rock input it cannot use (e.g. a rock mesh that bounds no solid).
  virtual void start(const Bit& bit, const RockOptions& rock, const Motion& motion, const RunReach& reach) = 0;
  /// Moves the bit through `span`, removes the rock the cutting parts sweep and measures the
  /// contact parts against the rock at the end of the step. Returns one Interaction per part of
  /// the bit (indexed like Bit::parts); the stepping loop fills velocities, sections and forces.
  /// @throw RunError naming the step and part when a geometric operation fails.
  virtual StepInteractions advance(const StepSpan& span) = 0;
  /// How many consecutive steps of `schedule` the engine takes in one advance_window() call,
  /// once started: 1 for an engine that works step by step. An engine whose geometric
  /// operations are few and large (the exact one) sweeps a window of steps at once.
  virtual std::size_t window_steps(const Motion& motion, const Schedule& schedule) const {
    (void)motion;
    (void)schedule;
    return 1;
  }
  /// Moves the bit through consecutive steps, as advance() does each; returns one
  /// StepInteractions per span, in order. The default calls advance() span by span.
  virtual std::vector<StepInteractions> advance_window(const std::vector<StepSpan>& window) {
    std::vector<StepInteractions> out;
    out.reserve(window.size());
    for (const StepSpan& span : window) out.push_back(advance(span));
    return out;
  }
  /// The window after the one the next advance_window() call takes, given just before that
  /// call (not after the last window): an engine may start on what depends only on its poses
  /// while the current window runs (the exact engine builds its sweeps on the cores its
  /// removals leave idle). advance_window() must not depend on it. The default does nothing.
  virtual void look_ahead(const std::vector<StepSpan>& next_window) { (void)next_window; }
  /// What the engine's rock and per-part data would take for this run, bytes, estimated from
  /// the bit and where it goes before anything is built (core/run/run_guard.hpp refuses a run
  /// that would not fit); 0 for an engine that does not estimate it.
  /// @throw InputError for engine options the bit makes meaningless (a voxel larger than a
  ///        fraction of the cutter), naming the key.
  virtual double estimated_memory_bytes(const Bit& bit, const RunReach& reach) const {
    (void)bit;
    (void)reach;
    return 0;
  }
  /// The account of the work done so far; zeros for an engine that keeps none.
  virtual EngineWork work() const { return {}; }
  /// The rock's surface now (the hole), world frame, mm.
  virtual TriangleMesh rock_surface() const = 0;
  /// Extensions (lower case, with the dot) of the files the engine writes its own rock to,
  /// besides a mesh of its surface: ".vdb" (the level set) for the voxel engine; none by default.
  virtual std::vector<std::string> rock_file_extensions() const { return {}; }
  /// Writes the rock to `path`, whose extension is one of rock_file_extensions().
  /// @throw RunError when the file cannot be written (by default: the engine writes none).
  virtual void write_rock_file(const std::string& path) const;
};

}  // namespace bitsim::core
