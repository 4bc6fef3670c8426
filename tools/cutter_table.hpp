#pragma once
/// @file cutter_table.hpp
/// @brief The cutter table of a bit, as `bitsim bit` prints it and the Python module's
/// bitsim.bit gives it.

#include <string>
#include <vector>

#include "core/bit/bit.hpp"

namespace bitsim::tools {

/// One cutter of the table, angles in degrees (rounding residue such as -1e-17 given as 0).
struct CutterRow {
  int id = 0, blade = 0, row = 0;
  double radius_mm = 0, height_mm = 0;  ///< of the face centre
  double profile_angle_deg = 0, back_rake_deg = 0, side_rake_deg = 0;
  double diameter_mm = 0;
  double exposure_mm = 0;               ///< NaN for a CAD cutter without its blade in the bit file
  double reach_min_mm = 0, reach_max_mm = 0;
  /// How the voxel engine takes its diamond table: "cylinder" (the analytic chamfered
  /// cylinder), "mesh, N pieces" (the convex pieces of its mesh) or "unsweepable" (the engine
  /// refuses the bit, saying why).
  std::string table;
};

/// Every cutter of `bit`, in the order of Bit::cutters.
std::vector<CutterRow> cutter_table(const core::Bit& bit);

}  // namespace bitsim::tools
