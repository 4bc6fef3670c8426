#pragma once
/// @file run_reach.hpp
/// @brief Where the bit's parts go during a run: both engines build their rock only there.

#include "core/bit/bit.hpp"
#include "core/mesh/mesh.hpp"
#include "core/motion/motion.hpp"

namespace bitsim::core {

/// The region a run's bit reaches, world frame, padded by a margin (3 mm and the distance a part
/// moves between the samples it is found from).
struct RunReach {
  Box box;                   ///< of every part over the run
  double max_radius_mm = 0;  ///< largest distance of any part from the W Z axis
  double wall_top_z = 0;     ///< highest Z of any part that comes near max_radius_mm
};

/// The reach of `bit` moving by `motion` from t = 0 to `end_time_s`.
RunReach run_reach(const Bit& bit, const Motion& motion, double end_time_s);

/// An estimate from above of the area of rock surface within `reach` (mm²), which an engine's
/// rock grows with: the bottom of the hole twice over its plan area (for its profile and the
/// kerfs' walls), and a wall around the reach radius up to where the parts near it reach.
double rock_surface_estimate_mm2(const RunReach& reach);

/// The block of `flat` rock (docs/motions.md, "The initial rock") within the reach: its top where
/// the bit's lowest cutting point is at t = 0, so that the bit starts just touching it; for a
/// linear pass below Z = 0, from X = 0 to X = length, so that the cutter enters and leaves it at
/// its depth (the pass starts with the table's front 1 mm before X = 0 and ends with its back
/// 1 mm past the end).
Box flat_rock_block(const Bit& bit, const Motion& motion, const RunReach& reach);

}  // namespace bitsim::core
