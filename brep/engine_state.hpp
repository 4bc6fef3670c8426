#pragma once
/// @file engine_state.hpp
/// @brief Internal to bitsim::brep: what the exact engine keeps over a run (BrepEngine::Impl),
/// shared by the files that plan a window's sweeps (window_planning.cpp), take them out of the
/// rock (rock_removal.cpp) and step the engine (brep_engine.cpp).

#include <algorithm>
#include <deque>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <tbb/task_group.h>

#include "brep/brep_engine.hpp"
#include "brep/contact_parts.hpp"
#include "brep/exact_solid.hpp"
#include "brep/sweep_groups.hpp"
#include "brep/sweep_plan.hpp"

namespace bitsim::brep {

/// A cutting part of the bit (its index in the bit's parts) and its convex pieces.
struct CutterState {
  int part = -1;
  std::vector<CutterPiece> pieces;
};

/// The box a region of interest cuts the rock out with, in squares this wide. Its walls are
/// flat, and every sweep that crosses them leaves its section there: cut only at its corners, a
/// wall would be triangulated as a fan of slivers from them to the section's points, each
/// sliver's box meeting most of the others', and the rounding after every removal would test
/// all those pairs (bench/README.md, "Choices measured"). The grid keeps
/// them small (settle() leaves their points be: flat_merging.hpp).
constexpr double clip_cell_mm = 1.0;

struct BrepEngine::Impl {
  core::BrepOptions options;
  const core::Bit* bit = nullptr;
  std::optional<ExactSolid> rock;
  std::vector<CutterState> cutters;  ///< leaders first
  ContactParts contacts;
  std::optional<RegionOfInterest> region;
  BrepWork work;

  std::vector<int> region_parts;  ///< indices in the bit of the region of interest's parts; none: every part

  // Whether `box` can matter: always without a region of interest or its box, else when it
  // meets the box.
  bool in_region(const core::Box& box) const { return !region || region->box.empty() || box.meets(region->box); }

  // Whether the steps of `window` are measured, or the window only takes its rock out: before a
  // region of interest's time window; wholly in a warm-up, unless brep.warmup measures it (the
  // warm-up builds the steady hole; no result sums over its steps, and measuring them, the
  // chips' cuts and the contact parts' booleans, costs twice as much again as taking out the
  // rock: bench/README.md, "Choices measured").
  bool measures(const std::vector<core::StepSpan>& window) const {
    if (region) return window.back().times_s.back() > region->t0_s;
    return options.measure_warmup ||
           std::any_of(window.begin(), window.end(), [](const core::StepSpan& span) { return span.measured; });
  }

  // Whether step `span` of a window that measures() is: with a region of interest, the steps
  // that overlap its time window.
  bool records(const core::StepSpan& span) const {
    return !region || (span.times_s.back() > region->t0_s && span.times_s.front() < region->t1_s);
  }

  // Whether bit part `part` is measured: every part, or the region of interest's.
  bool measures_part(int part) const {
    return region_parts.empty() || std::find(region_parts.begin(), region_parts.end(), part) != region_parts.end();
  }

  // Plans the sweeps of every cutter's pieces over window `window_index` (its poses `at`) into
  // `kept` (whose elements keep their addresses) and lists, cutter by cutter, those that can
  // matter (all but those clear of the region of interest), their chips wanted where
  // `measuring` and the cutter is measured; adds its counts and seconds to `counts`. The pieces
  // are swept on all cores (beside the window before, from look_ahead()). A piece whose chips
  // are not wanted has its sweeps of the window united into one. Reads only what stays as it
  // is over a run.
  std::vector<PlannedSweep> plan(const WindowPoses& at, std::size_t window_index, bool measuring,
                                 std::deque<std::vector<Sweep>>& kept, BrepWork& counts) const;

  // A later window's sweeps, planned while the windows before it run (look_ahead()).
  struct Ahead {
    std::size_t first_step;
    WindowPoses at;
    std::deque<std::vector<Sweep>> kept;
    std::vector<PlannedSweep> planned;
    BrepWork counts;
    tbb::task_group planning;  ///< runs the plan

    explicit Ahead(const std::vector<core::StepSpan>& window) : first_step(window.front().index), at(window) {}
    Ahead(const Ahead&) = delete;
    Ahead& operator=(const Ahead&) = delete;
    ~Ahead() {
      try {
        planning.wait();
      } catch (...) {  // the run has failed already, or ends here: this plan's failure goes unseen
      }
    }
  };

  // The sweeps of `window` (at `at`): those look_ahead() planned, else planned now. Their
  // solids go into `kept`.
  std::vector<PlannedSweep> planned(const std::vector<core::StepSpan>& window, const WindowPoses& at, bool measuring,
                                    std::deque<std::vector<Sweep>>& kept);

  // Declared last, so destroyed first: their plans read the members above.
  std::deque<std::unique_ptr<Ahead>> aheads;  ///< by window, the earliest first

  // After a removal that took out `taken`, whose faces the rock keeps are labelled as its
  // surface now (a later chip's faces from the rock must be told from its sweep's: rock normal,
  // depth; and a contact part's overlap's from the part's: penetration): the rock is rounded
  // about where the sweeps were. After every removal, not once a window, for removals chained
  // on the same rock in exact arithmetic pile constructions on constructions (the many cutters
  // a window sweeps through a small region of interest made numbers of thousands of digits).
  void settle_after(const std::vector<const Sweep*>& taken);

  // Takes `planned`'s sweep out of the rock and, if its chip is wanted, hands it to `removed`
  // with its chip. A sweep whose removal fails is swept again from the piece grown (what the
  // rock is left as is then those sweeps' doing). `part` and `steps` name the piece and the
  // window in errors.
  void take(const PlannedSweep& planned, const std::string& part, const std::vector<core::Pose>& poses,
            const std::vector<std::size_t>& step_end, const std::string& steps, std::deque<std::vector<Sweep>>& kept,
            const RemovedChip& removed);

  // Takes the sweeps of `group`, pairwise apart, out of the rock with one boolean, and hands
  // each whose chip is wanted to `removed` with its chip: the boolean's cost grows with the
  // rock's faces, nearly all of them far from any one sweep (bench/README.md, "Choices
  // measured"). Where that boolean fails, the sweeps are taken one by one (take()). `names`
  // name the cutters in errors.
  void take_together(const std::vector<PlannedSweep>& group, const std::vector<std::string>& names,
                     const std::vector<core::Pose>& poses, const std::vector<std::size_t>& step_end,
                     const std::string& steps, std::deque<std::vector<Sweep>>& kept, const RemovedChip& removed);
};

}  // namespace bitsim::brep
