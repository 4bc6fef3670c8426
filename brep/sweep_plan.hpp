#pragma once
/// @file sweep_plan.hpp
/// @brief Internal to bitsim::brep: the solids a cutter's convex piece sweeps over a window of
/// steps (tubes where no face turns over, hulls of runs of substeps where one does), the
/// growths that keep consecutive windows' sweeps from meeting edge to edge, and the union of a
/// piece's sweeps when their chips are not wanted.

#include <cstddef>
#include <optional>
#include <vector>

#include "brep/brep_engine.hpp"
#include "brep/exact_solid.hpp"
#include "brep/swept_tube.hpp"
#include "core/base/pose.hpp"
#include "core/run/engine.hpp"

namespace bitsim::brep {

/// The sweep up to a step's end cuts a window's chip along the walls the window's sweep left:
/// built from the same poses, the two would share those faces, and corefinement would have to
/// settle every coincident pair in exact arithmetic. Built from the piece grown by this fraction
/// about its centre, its walls pass just outside the chip's (about 1e-4 mm for a 16 mm table),
/// and its front moves ahead as much, which shifts that thin a slice of a step's chip into the
/// step before it: nothing in the steps of a steady cut, whose ends all move alike, but the
/// first step of a window gains it and the last loses it (the single cutter: 3e-5 of their
/// volume). Closer, the sweep's faces cross the chip's walls at grazing angles, whose points
/// corefinement decides in exact arithmetic, and the chips' cuts cost more (bench/README.md,
/// "Choices measured"). Used by step_sweep (chip_split.hpp).
constexpr double step_sweep_growth = 1e-5;
/// The growth a step's sweep is built with again when cutting a chip with it fails (chip_split.cpp).
constexpr double step_sweep_regrowth = 2 * step_sweep_growth;

/// The fraction the piece is grown by for window `window`'s sweep: 0 for the first, then in
/// [1e-8, 2e-8), no two consecutive windows alike.
double window_growth(std::size_t window);

/// The growth of a sweep of window `window` swept again after its removal failed.
double nudged_growth(std::size_t window);

/// One convex piece of a cutting part (the part itself, or one of its convex pieces), frame B.
struct CutterPiece {
  SweptPart part;   ///< convex, frame B
  SweptPart grown;  ///< grown by step_sweep_growth, for the sweeps up to the steps' ends
};

/// The piece of `mesh` with triangle regions `regions` (empty where it has none).
CutterPiece cutter_piece(const core::TriangleMesh& mesh, const std::vector<core::CutterRegion>& regions);

/// One solid a piece sweeps over poses [first, last] of a window, with the sides its faces kept.
struct Sweep {
  std::size_t first = 0, last = 0;
  std::vector<int> sides;  ///< empty for a hull
  ExactSolid solid;
};

/// A window's poses (every step's substep boundaries) and where each step ends among them.
struct WindowPoses {
  std::vector<core::Pose> poses;
  std::vector<std::size_t> step_end;

  explicit WindowPoses(const std::vector<core::StepSpan>& window);
};

/// The poses first..last of `poses`, or only the two ends when the part does not turn between
/// them: a translation's sweep is the loft between its ends, exactly, and substeps would only
/// split its walls.
std::vector<core::Pose> pose_range(const std::vector<core::Pose>& poses, std::size_t first, std::size_t last);

/// Appends to `out` the solids `piece` sweeps over poses [first, last] (`step_end`: where the
/// window's steps end among the poses), which follow one another and cover [first, last]: one
/// tube when no face turns over and the tube is a valid solid; else hulls of runs of substeps
/// within `tolerance_mm` of the sweep (hull_sagitta_mm), or the run split in two. Counts the
/// hulls in `work`.
void plan_sweeps(const SweptPart& piece, const std::vector<core::Pose>& poses, const std::vector<std::size_t>& step_end,
                 std::size_t first, std::size_t last, double tolerance_mm, std::vector<Sweep>& out, BrepWork& work);

/// The union of `sweeps` (a piece's, one after another over a window) as one sweep over their
/// span, for when their chips are not wanted; none when a union fails.
std::optional<Sweep> united_sweeps(const std::vector<Sweep>& sweeps);

/// Adds to `to` the sweeps counted in `from` and the seconds spent building them.
void add_sweep_counts(BrepWork& to, const BrepWork& from);

}  // namespace bitsim::brep
