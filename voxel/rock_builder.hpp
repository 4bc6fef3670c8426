#pragma once
/// @file rock_builder.hpp
/// @brief Internal to bitsim::voxel: the initial rock level set for each `rock.initial`, sized
/// to the region the bit reaches during the run.

#include "core/bit.hpp"
#include "core/motion.hpp"
#include "core/rock.hpp"
#include "voxel/level_set.hpp"

namespace bitsim::voxel {

/// Where the bit's parts go during a run, world frame, padded by a margin: the rock is built
/// only there.
struct RunReach {
  core::Box box;                 ///< of every part over the run
  double max_radius_mm = 0;      ///< largest distance of any part from the W Z axis
  double wall_top_z = 0;         ///< highest Z of any part that comes near max_radius_mm
};
RunReach run_reach(const core::Bit& bit, const core::Motion& motion, double end_time_s);

/// The initial rock. `steady` is the bit's steady hole (core::SteadyHole) at the pose of t = 0,
/// `flat` the half-space Z < 0 (for `linear`, the block 0 <= X <= motion.length), `mesh` the
/// closed rock mesh of rock.mesh_file. `steady` and `flat` are cut off at `reach`: beyond
/// it the rock stops without a band (the bit never gets there).
/// @throw InputError for a rock mesh that cannot be read or is not closed and outward.
struct InitialRock {
  Grid::Ptr grid;
  /// Voxel box where `steady` and `flat` rock stops; empty for a mesh rock (closed by itself).
  openvdb::CoordBBox extent;
};
InitialRock build_rock(const core::Bit& bit, const core::RockOptions& rock, const core::Motion& motion,
                       const RunReach& reach, const VoxelFrame& frame);

/// A copy of `rock` with a band over the faces where `extent` cuts it off, so that it meshes as
/// one closed solid. An empty extent gives a plain copy.
Grid::Ptr closed_copy(const Grid& rock, const openvdb::CoordBBox& extent, const VoxelFrame& frame);

}  // namespace bitsim::voxel
