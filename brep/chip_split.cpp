// A sweep's chip cut into the steps' chips (chip_split.hpp).
#include "brep/chip_split.hpp"

#include <algorithm>
#include <memory>
#include <optional>

#include <tbb/task_group.h>

#include "brep/face_labels.hpp"
#include "brep/scaled_mesh.hpp"
#include "brep/step_name.hpp"
#include "brep/swept_hull.hpp"
#include "brep/swept_tube.hpp"
#include "core/base/error.hpp"

namespace bitsim::brep {
namespace {

// A sweep's chip, and the pieces halving cuts it into, are rounded to double (settle()) before
// they are cut again when the sweep spans at least this many steps: cut on the points the last
// boolean constructed, each level makes constructions of constructions, and corefinement's
// degenerate tests on them are decided in exact arithmetic. With few steps a window the pieces
// are thick, the faces a cut crosses few beside their vertices, and the rounding costs more
// than it saves (bench/README.md, "Choices measured").
constexpr std::size_t rounded_chip_steps = 8;


// What the halving of one sweep's chip reads, and the steps' chips it adds to (under
// `adding`: the halves are cut on both cores, and the pieces of one chip add to the same steps).
struct ChipCut {
  const UncutSurface& uncut;
  const CutterPiece& piece;
  const Sweep& sweep;
  const std::vector<core::Pose>& poses;
  const std::vector<core::StepSpan>& window;
  const std::vector<StepCut>& cuts;
  std::vector<StepChip>& steps;
  const std::string& part;
  bool rounding;
  std::mutex& adding;
};

// Adds to `cut.steps` the chips of cut.cuts[first..last] in `chip`, the rock of the sweep
// first reached from cuts[first]'s start on: one boolean cuts it at the middle step's end into
// what the piece's sweep from cuts[first]'s start to there covers (first reached up to that
// end, since none of it was before) and the rest (first reached after), and each half is cut
// again, the two at once. Exact for any motion, and the booleans halve in size as they go
// down, where cutting the whole chip once per step would carry all of it every time. With
// `cut.rounding`, a piece to be cut again is first rounded as the rock is after every removal
// (rounded_chip_steps).
void bisect(const ExactSolid& chip, const ChipCut& cut, std::size_t first, std::size_t last) {
  if (chip.empty()) return;
  const std::vector<StepCut>& cuts = cut.cuts;
  if (first == last) {
    const LabelledMesh surface = chip.labelled_mesh();
    const ChipSums sums = chip_sums(surface);
    const ChipFront front = chip_front(surface, cut.poses[cuts[first].from], cut.poses[cuts[first].to]);
    const double depth = cut.uncut.depth(surface);
    const std::lock_guard<std::mutex> lock(cut.adding);
    cut.steps[cuts[first].k].add(sums, front, depth);
    return;
  }
  const std::size_t middle = (first + last) / 2;
  const std::string what = step_name(cut.window, cuts[middle].k) + ", " + cut.part + ": the chip cut at the step's end";
  const ExactSolid cutter =
      step_sweep(cut.piece, cut.sweep, pose_range(cut.poses, cuts[first].from, cuts[middle].to), what);
  // Where the step's sweep meets the chip's surface edge to edge, what the cut leaves is not a
  // 2-manifold; that step's sweep grown a little more passes the edge by.
  std::optional<ExactSolid> regrown;
  const auto cut_before = [&](ExactSolid& lump) {
    try {
      return lump.remove(cutter, what);
    } catch (const core::RunError& first_try) {
      if (!regrown) {
        const CutterPiece again{cut.piece.part, {scaled(cut.piece.part.mesh, step_sweep_regrowth), cut.piece.part.regions}};
        regrown = step_sweep(again, cut.sweep, pose_range(cut.poses, cuts[first].from, cuts[middle].to), what);
      }
      try {
        return lump.remove(*regrown, what);
      } catch (const core::RunError& second_try) {
        throw core::RunError(std::string(first_try.what()) + "; with its sweep grown again: " + second_try.what());
      }
    }
  };
  tbb::task_group halves;
  for (ExactSolid lump : chip.pieces()) {
    auto before = std::make_shared<ExactSolid>(cut_before(lump));
    auto after = std::make_shared<ExactSolid>(std::move(lump));
    // The cut is the earlier half's front and the later half's start; the later half's front,
    // step_front from a cut before this one, stays.
    for (int region = 0; region < core::cutter_region_count; ++region)
      before->relabel(face_label::fresh_cut + region, 1, face_label::step_front + region);
    after->relabel(face_label::fresh_cut, core::cutter_region_count, face_label::step_back);
    halves.run([before, &cut, first, middle] {
      if (cut.rounding && middle > first) before->settle(before->bounding_box());
      bisect(*before, cut, first, middle);
    });
    halves.run([after, &cut, middle, last] {
      if (cut.rounding && last > middle + 1) after->settle(after->bounding_box());
      bisect(*after, cut, middle + 1, last);
    });
  }
  halves.wait();
}

}  // namespace

std::vector<StepCut> steps_of(const Sweep& sweep, const std::vector<std::size_t>& step_end) {
  std::vector<StepCut> out;
  std::size_t from = sweep.first;
  for (std::size_t k = 0; k < step_end.size() && from < sweep.last; ++k) {
    if (step_end[k] <= sweep.first) continue;
    const std::size_t to = std::min(step_end[k], sweep.last);
    out.push_back({k, from, to});
    from = to;
  }
  return out;
}

ExactSolid step_sweep(const CutterPiece& piece, const Sweep& sweep, const std::vector<core::Pose>& run,
                      const std::string& what) {
  std::optional<ExactSolid> tube;
  if (!sweep.sides.empty()) tube = swept_tube(piece.grown, sweep.sides, run, face_label::fresh_cut);
  if (!tube && (sweep.sides.empty() || run.size() == 2))
    tube = hull_at_poses(piece.grown.mesh, piece.grown.regions, run, face_label::fresh_cut, what);
  if (!tube) throw core::RunError(what + ": the piece's sweep over the step is not a valid solid");
  return std::move(*tube);
}

void split_chip(const ExactSolid& chip, const CutterPiece& piece, const Sweep& sweep,
                const std::vector<core::Pose>& poses, const std::vector<std::size_t>& step_end,
                const std::vector<core::StepSpan>& window, std::vector<StepChip>& steps, const std::string& part,
                std::mutex& adding) {
  const std::vector<StepCut> cuts = steps_of(sweep, step_end);
  if (cuts.empty()) return;
  const UncutSurface uncut(chip.labelled_mesh());
  const ChipCut cut{uncut, piece, sweep, poses, window, cuts, steps, part, cuts.size() >= rounded_chip_steps, adding};
  ExactSolid rounded = chip;
  if (cut.rounding) rounded.settle(rounded.bounding_box());
  bisect(rounded, cut, 0, cuts.size() - 1);
}

}  // namespace bitsim::brep
