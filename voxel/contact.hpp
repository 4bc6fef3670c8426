#pragma once
/// @file contact.hpp
/// @brief Internal to bitsim::voxel: interference of a contact part (blade, gauge pad, substrate,
/// body) with the rock, measured at the part's surface samples (part_surface.hpp), built once in
/// the bit frame and moved through the pose (DESIGN.md, "Voxel engine").

#include "core/interaction.hpp"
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
  std::size_t samples_evaluated = 0;  ///< surface samples the block culling did not settle
};

/// Measures the part whose surface is `surface` at `pose` (B -> W) against `rock`. Read-only:
/// safe in parallel.
ContactMeasure measure_contact(const Grid& rock, const PartSurface& surface, const core::Pose& pose,
                               const VoxelFrame& frame);

}  // namespace bitsim::voxel
