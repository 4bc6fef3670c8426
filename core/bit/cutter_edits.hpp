#pragma once
/// @file cutter_edits.hpp
/// @brief The per-cutter edits of a parametric bit (`bit.cutters`, BitDesign::cutter_edits):
/// chosen cutters of the laid-out bit placed again with their own radial position, exposure,
/// profile angle, rakes, diameter or chamfer (docs/bits.md, "Editing one cutter").

#include <vector>

#include "core/bit/bit_design.hpp"
#include "core/bit/bit_layout.hpp"
#include "core/bit/cutter_placement.hpp"
#include "core/bit/profile.hpp"

namespace bitsim::core {

/// Applies `design.cutter_edits`, in order, to `placed` (lay_out_cutters' cutters, rows set).
/// An edited cutter is placed as the layout places one, at the arc position of its radius on its
/// own blade, from its own shape and rakes, standing on its own normal and moved out along it by
/// its exposure minus the design's; it keeps its place in `placed`, so its id, row and part
/// names stay those of the unedited bit. Editing a cutter to the values it has gives it back
/// unchanged.
/// @throw InputError naming the edit's key and the cutter ("bit.cutters.0 (cutter 1, blade 1
/// row 1): ...") for a cutter that does not exist, a radius off the profile, an exposure that
/// leaves the table out of its blade, a shape the generator refuses, or a cutter that clashes
/// with another (naming that one too).
void apply_cutter_edits(const BitDesign& design, const Profile& profile, const std::vector<BladeInfo>& blades,
                        std::vector<PlacedCutter>& placed);

}  // namespace bitsim::core
