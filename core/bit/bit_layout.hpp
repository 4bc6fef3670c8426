#pragma once
/// @file bit_layout.hpp
/// @brief Which blades a parametric bit has and where its cutters go (LayoutDesign in
/// bit_design.hpp).
///
/// Rotation order: the bit turns about -z, so after blade k passes a point of the rock the next
/// blade to pass it is the one at the next larger azimuth. The layout hands positions out in
/// that order (a spiral).

#include <vector>

#include "core/bit/bit_design.hpp"
#include "core/bit/cutter_placement.hpp"
#include "core/bit/profile.hpp"

namespace bitsim::core {

/// One blade of the design.
struct BladeInfo {
  int number = 1;                ///< 1-based, as in the design
  double azimuth_rad = 0;        ///< azimuth of the blade's front plane, in [0, 2 pi)
  bool primary = true;           ///< reaches the centre; secondary blades start at secondary_start
};

/// The blades in rotation order, starting with blade 1. Primary blades are spread evenly over
/// the rotation order (every n/p-th blade, rounded, starting with blade 1).
/// @throw InputError naming bit.blades.* for a bad count, primary count or angular positions.
std::vector<BladeInfo> blade_arrangement(const BladeDesign& blades);

/// Smallest angle (rad) between neighbouring blades in rotation order; 2 pi for one blade.
double smallest_blade_gap(const std::vector<BladeInfo>& blades);

/// Smallest clearance (mm) between two cutters on a bit (cutters_clash).
constexpr double cutter_clearance_mm = 0.5;

/// Lays out every cutter of `design` on `blades` (from blade_arrangement), sorted by profile
/// position (centre outward), ties by blade number, with ids 1, 2, ... in that order and rows
/// (1-based ranks on their blades from the centre).
///
/// Automatic layout (no radial_positions): evenly spaced profile positions, at most
/// spacing_fraction x diameter apart, from the one at innermost_radius to the outermost one,
/// whose table reaches the gauge radius exactly (the bit drills full gauge). Each position goes
/// to the next blade in rotation order that reaches its radius and where the cutter clashes with
/// no cutter already placed; when no blade is free the position moves outward until one is.
/// Then gauge_cutters_per_blade cutters on the gauge line of every blade, as low as they fit.
///
/// Explicit layout: radial_positions[k] are the radii of the profile points of blade k's cutters.
/// @throw InputError naming bit.layout.* for positions off the profile, a wrong number of blades,
/// clashing explicit cutters, or gauge cutters that do not fit on the gauge line.
std::vector<PlacedCutter> lay_out_cutters(const BitDesign& design, const Profile& profile,
                                          const std::vector<BladeInfo>& blades);

/// Arc position (mm) of the outermost automatic cutter: the first position, going outward from
/// `from_arc_mm`, where the table of a cutter of `design` reaches the gauge radius (the end of
/// the profile if none does, which only a short gauge line and a strong side rake can cause).
double outermost_cutter_arc(const Profile& profile, const CutterDesign& design, double from_arc_mm);

}  // namespace bitsim::core
