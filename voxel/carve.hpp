#pragma once
/// @file carve.hpp
/// @brief Internal to bitsim::voxel: removal of the rock a convex piece of a cutter's diamond
/// table (table_sdf.hpp) sweeps over one step, and the measures of the removed chip
/// (docs/voxel-engine.md).
///
/// Between consecutive substep poses each point of the rock moves, in the cutter's frame, along
/// a straight chord (the substeps bound how far that is from the true arc). The distance to the
/// swept table is then the least distance of the table from that chord, found by cutting planes
/// (the distance to a convex solid is convex along a line, so its tangents bound it from below),
/// and the rock becomes max(rock, -sweep): rock the sweep covers is gone, rock near it gets its
/// new distance. Distances are found for many points at once, in vectorised batches.

#include <cstdint>
#include <vector>

#include "core/physics/interaction.hpp"
#include "voxel/level_set.hpp"
#include "voxel/table_sdf.hpp"

namespace bitsim::voxel {

/// One voxel the sweep changes.
struct VoxelChange {
  Coord ijk;
  float phi_old = 0;        ///< the rock's value at the start of the step
  float phi_new = 0;        ///< after this sweep alone
  std::uint8_t region = 0;  ///< core::CutterRegion of the table surface that removed it
};

/// Changes [begin, end) of a carving, all in the leaf at `origin`.
struct LeafRun {
  Coord origin;
  std::uint32_t begin = 0, end = 0;
};

/// What a cutter did over one step: the changes to apply and the measures of the chip.
struct Carving {
  std::vector<VoxelChange> changes;  ///< leaf by leaf
  std::vector<LeafRun> leaves;       ///< the leaves of `changes`, in order
  core::CutRecord cut;          ///< volume, region split, depth, normal, centroid (velocity and section: the stepping loop)
  double centroid_weight = 0;   ///< the volume the centroid averages over (before apply() gives any back)
  core::Vec3 giveback_moment = core::Vec3::Zero();  ///< sum of volume x position apply() gave back
  double normal_weight = 0;     ///< the length of the summed normal the rock normal is the direction of
  core::Box box;                ///< world box of the changed voxels
  std::size_t voxels_tested = 0;       ///< voxels whose sweep distance was computed
  std::size_t table_evaluations = 0;   ///< table distance evaluations, all levels
};

/// A convex piece of a cutter's table at the substep poses of one step.
struct TableSweep {
  const TableSdf* sdf = nullptr;
  std::vector<core::RigidMap> world_to_table;  ///< one per substep boundary
  std::vector<core::RigidMap> table_to_world;
  core::Box world_box;                   ///< of the table over the step
  /// False: only the rock is carved (a warm-up step's, which nothing measures): the changes are
  /// found and recorded as ever, but not their chip's measures (volumes, regions, centroid,
  /// normal, depth, box), which stay empty.
  bool measure_chip = true;
};

/// Computes (without changing `rock`) the carving of `sweep` in `rock` into `out`, whose
/// buffers it reuses (keep one Carving per cutter from step to step). Safe to call from several
/// threads on one grid while nothing writes to it.
void carve(const Grid& rock, const TableSweep& sweep, const VoxelFrame& frame, Carving& out);

/// Writes the changes of a step's carvings (computed against the same rock) into `rock`, as if
/// one after the other in order, keeping the band tidy: a voxel pushed beyond the band goes
/// inactive at the background value. Where an earlier carving already changed a voxel, the rock
/// takes the larger value and the later carving's volumes give back what the earlier one
/// removed first. Leaf by leaf in parallel (apply.cpp).
void apply(Grid& rock, std::vector<Carving>& carvings, const VoxelFrame& frame);

}  // namespace bitsim::voxel
