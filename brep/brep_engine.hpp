#pragma once
/// @file brep_engine.hpp
/// @brief The exact geometric engine (docs/exact-engine.md): the rock is a closed triangle
/// surface with exact coordinates within each boolean (CGAL); cutting parts remove one swept
/// solid per window of steps, contact parts are intersected with the rock. No CGAL type appears
/// in this header.
///
/// A window is a run of steps (36 degrees of bit rotation; a whole linear pass). Each cutting
/// part's sweep over it is one solid (swept_tube.hpp), split where a face of the part turns
/// over; cutters go leaders first, so rock two cutters reach within a window goes to the one
/// that got there first. What a sweep removes (rock ∩ sweep, one boolean with the removal) is
/// then cut at the steps' poses into the steps' chips, each measured exactly. Contact parts are
/// measured at the end of every step against the rock as the window leaves it. A window wholly
/// in a warm-up only takes its rock out (brep.warmup).

#include <algorithm>
#include <memory>
#include <string>
#include <vector>

#include "core/run/engine.hpp"
#include "core/config/engine_options.hpp"
#include "core/mesh/mesh.hpp"

namespace bitsim::brep {

/// Where the exact engine's time went and how its rock grew: what the benchmarks report.
struct BrepWork {
  double sweeps_s = 0;     ///< building and checking the swept solids
  double removal_s = 0;    ///< the booleans that take the sweeps out of the rock
  double chips_s = 0;      ///< cutting the removed rock into the steps' chips, and measuring them
  double settle_s = 0;     ///< rounding the rock after each removal
  double contacts_s = 0;   ///< contact parts against the rock
  std::size_t windows = 0;
  std::size_t sweeps = 0;        ///< swept solids, of every piece over every window (split ones count each)
  std::size_t hull_sweeps = 0;   ///< of them, runs of substeps swept as the hull of the piece at their poses
  std::size_t removals = 0;      ///< booleans that took sweeps out of the rock (sweeps apart go together)
  std::vector<std::size_t> rock_faces;  ///< after each window
  std::vector<double> window_s;         ///< wall time of each window
  std::size_t exact_vertices = 0;       ///< rock vertices the last rounding left exact
  std::size_t skipped_sweeps = 0;       ///< sweeps (or pieces' whole windows) clear of the region of interest
  std::size_t nudged_sweeps = 0;        ///< sweeps whose removal failed and that were swept again, grown
};

/// The penetration (mm) from which the exact engine's contact is taken as real: 0.01 mm, or more
/// where `tolerance_mm` (brep.tolerance) facets the steady hole so coarsely that parts flush with
/// its wall press into the facets' middles deeper than that (by a third of the tolerance:
/// initial_rock.cpp), so that faceting never passes for contact.
inline double real_contact_penetration_mm(double tolerance_mm) { return std::max(0.01, 0.4 * tolerance_mm); }

/// Where and when a run is wanted: a world-frame box over a time window (a flag's, for
/// `refine`). The run then keeps only the rock in the box, sweeps only the parts whose sweeps
/// enter it, replays the steps before the window without measuring them (only the removals
/// that reach the box), and measures the steps that overlap the window; the others report
/// nothing (StepInteractions::recorded false). What it measures is what happens in the box: a
/// chip is the rock removed there. Without a box (empty), the whole rock. With `parts` named,
/// only those are measured (flags' parts: the other parts' sweeps still take their rock out, but
/// their chips are not cut into the steps' and their records stay empty).
struct RegionOfInterest {
  core::Box box;                   ///< empty: the whole rock
  double t0_s = 0, t1_s = 0;
  std::vector<std::string> parts;  ///< the parts measured; empty: every part
};

class BrepEngine final : public core::Engine {
public:
  explicit BrepEngine(const core::BrepOptions& options);
  /// The same, run only in `region`.
  BrepEngine(const core::BrepOptions& options, const RegionOfInterest& region);
  ~BrepEngine() override;
  BrepEngine(const BrepEngine&) = delete;
  BrepEngine& operator=(const BrepEngine&) = delete;

  std::string name() const override { return "brep"; }
  /// brep.tolerance: the largest sagitta of a rotating sweep's facets.
  double sagitta_tolerance_mm() const override;
  double estimated_memory_bytes(const core::Bit& bit, const core::RunReach& reach) const override;
  /// @throw InputError for a rock mesh that does not bound a solid, a part that does not, or a
  ///        cutting part that is neither convex nor a union of convex pieces.
  void start(const core::Bit& bit, const core::RockOptions& rock, const core::Motion& motion,
             const core::RunReach& reach) override;
  /// Steps of 36 degrees of bit rotation, or a whole pass of a motion that does not turn.
  std::size_t window_steps(const core::Motion& motion, const core::Schedule& schedule) const override;
  std::vector<core::StepInteractions> advance_window(const std::vector<core::StepSpan>& window) override;
  /// One step as a window of its own.
  core::StepInteractions advance(const core::StepSpan& span) override;
  /// Starts building the next window's sweeps (on the cores the current window's removals,
  /// one after another, leave idle); advance_window() takes them, or builds its own.
  void look_ahead(const std::vector<core::StepSpan>& next_window) override;
  core::EngineWork work() const override;
  const BrepWork& brep_work() const;

  /// The current rock surface (the hole), world frame, coordinates rounded to double.
  core::TriangleMesh rock_surface() const override;

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace bitsim::brep
