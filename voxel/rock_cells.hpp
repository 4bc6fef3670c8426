#pragma once
/// @file rock_cells.hpp
/// @brief Internal to bitsim::voxel: the rock at the resolution of its leaves. A leaf-sized
/// cell holds rock or band when the tree has a leaf or a rock tile there; the indices that
/// AirClearance and LeafMap tabulate over.

#include <vector>

#include "voxel/level_set.hpp"

namespace bitsim::voxel {

/// The leaf-sized cell holding voxel `ijk` (floor division by the leaf size, by arithmetic
/// shifts, negative indices included).
inline Coord leaf_cell(const Coord& ijk) {
  return Coord(ijk.x() >> Leaf::LOG2DIM, ijk.y() >> Leaf::LOG2DIM, ijk.z() >> Leaf::LOG2DIM);
}

/// Where a rock has rock or band, at leaf resolution.
struct RockCells {
  std::vector<Coord> leaves;                  ///< the cell of each leaf
  std::vector<openvdb::CoordBBox> rock_tiles;  ///< each tile of rock (value < 0), voxel indices
  openvdb::CoordBBox box;                     ///< cells of both; empty: no rock at all
};
RockCells rock_cells(const Grid& rock);

}  // namespace bitsim::voxel
