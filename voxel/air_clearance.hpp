#pragma once
/// @file air_clearance.hpp
/// @brief Internal to bitsim::voxel: a lower bound on how far a point is from the rock, good for
/// the whole run, so that the contact measure clears a part's blocks far out in air with one
/// table lookup instead of a sample and a search of the rock's leaves.
///
/// Built once from the initial rock, at the resolution of its leaves: a leaf-sized cell holds
/// rock or band if the rock has a leaf or a rock tile there, and the Euclidean distance transform
/// of those cells gives every other cell its distance to the nearest one. The engine only ever
/// removes rock (each voxel's value only rises, and so does its trilinear interpolation), so
/// the rock of any later step lies inside the initial rock and is no nearer to any point.

#include <vector>

#include "voxel/level_set.hpp"

namespace bitsim::voxel {

class AirClearance {
public:
  AirClearance() = default;  ///< bounds nothing (0 everywhere)
  /// Bounds nothing either when the rock's leaf-cell box exceeds 16 M cells (the table's memory).
  AirClearance(const Grid& rock, const VoxelFrame& frame);

  /// No point where the rock's interpolated distance is <= 0 lies closer than this to `world`
  /// (mm, >= 0), for this rock and any rock carved from it.
  double operator()(const core::Vec3& world) const;

  /// Within a few cells of the rock the bound falls short of the true distance by less than
  /// this (mm): a cell's reach, the offset from its centre, and the band's leaves standing out of
  /// the rock by up to a cell. A bound b at a point then caps it anywhere within d of there
  /// at b + d + slack.
  double slack_mm() const { return 3 * cell_mm_; }

private:
  double cell_mm_ = 0;            ///< a leaf's side
  double reach_mm_ = 0;           ///< half-diagonal of the region a cell's voxels can make rock
  double h_ = 0;
  bool no_rock_ = false;          ///< built from a grid without rock: everything is clear
  core::Vec3 rock_lo_ = core::Vec3::Zero(), rock_hi_ = core::Vec3::Zero();  ///< world box holding all rock
  Coord lo_, dims_;               ///< cell index box of the table
  core::Vec3 table_lo_ = core::Vec3::Zero(), table_hi_ = core::Vec3::Zero();  ///< its world box
  double inverse_h_ = 0;
  std::vector<float> distance_;   ///< cell units, to the nearest cell with rock or band
};

}  // namespace bitsim::voxel
