#pragma once
/// @file contact.hpp
/// @brief Internal to bitsim::voxel: interference of a contact part (blade, gauge pad, substrate,
/// body) with the rock, measured at the part's surface samples (part_surface.hpp), built once in
/// the bit frame and moved through the pose (docs/voxel-engine.md).

#include <vector>

#include "core/physics/interaction.hpp"
#include "voxel/air_clearance.hpp"
#include "voxel/leaf_map.hpp"
#include "voxel/level_set.hpp"
#include "voxel/part_surface.hpp"

namespace bitsim::voxel {

/// What a contact part measured at one pose, besides the record.
struct ContactMeasure {
  core::ContactRecord record;
  core::Box box;             ///< world box of the contact patch(es)
  double gap_mm = 1e300;     ///< smallest clearance to the rock seen in the band (when not in contact)
  core::Box near_box;        ///< world box of the part surface within the band of the rock
  bool deeper_than_band = false;  ///< some surface point lies deeper in the rock than the band reads
  /// Not in contact, yet the voxels cannot rule a contact out (a near miss): some sample reads
  /// the rock too near for what interpolation and the surface between samples may hide.
  bool contact_possible = false;
  std::size_t samples_evaluated = 0;  ///< surface samples the block culling did not settle
  std::size_t sub_blocks_tested = 0;  ///< sub-blocks whose block the block tests did not settle
};

/// What the measure of one part carries from step to step: for each of its blocks, a clearance
/// its bounding sphere had from the rock and where the sphere's centre was then. Rock is only
/// ever removed, so the sphere stays at least that clear less the distance it has moved since,
/// and a block far from the rock is retested only once it may have come within the band.
struct ClearanceMemory {
  std::vector<float> clearance_mm;  ///< per block, mm; NaN: nothing known yet
  std::vector<core::Vec3> centre;   ///< world, where the clearance was established
};

/// Number of connected components of a set of cells (26-neighbourhood; repeats allowed): the
/// contact patches, from the cells of the samples in contact.
int count_patches(const std::vector<Coord>& cells);

/// The rock as the contact measures read it. Default-constructed helpers are always right,
/// only slower.
struct ContactRock {
  const Grid& grid;
  const AirClearance& air;  ///< bounds the distance to `grid` from below (built from it or from a rock it was carved from)
  const LeafMap& leaves;    ///< where `grid`'s leaves are (one that covers nothing: the tree is probed)
};

/// Measures the part whose surface is `surface` at `pose` (B -> W) against `rock`; `memory`
/// belongs to this part and this rock (start it empty). Reads the rock only: parts can be
/// measured in parallel.
ContactMeasure measure_contact(const ContactRock& rock, const PartSurface& surface, const core::Pose& pose,
                               const VoxelFrame& frame, ClearanceMemory& memory);

}  // namespace bitsim::voxel
