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

/// Calls `visit` with the origin (voxel indices) of every leaf-sized cell that `voxels` meets, in
/// x-major order, until it returns true; whether one did.
template <class Visit>
bool visit_leaf_cells(const openvdb::CoordBBox& voxels, const Visit& visit) {
  constexpr int dim = static_cast<int>(Leaf::DIM);
  for (int x = voxels.min().x() & ~(dim - 1); x <= voxels.max().x(); x += dim)
    for (int y = voxels.min().y() & ~(dim - 1); y <= voxels.max().y(); y += dim)
      for (int z = voxels.min().z() & ~(dim - 1); z <= voxels.max().z(); z += dim)
        if (visit(Coord(x, y, z))) return true;
  return false;
}

/// Where a rock has rock or band, at leaf resolution.
struct RockCells {
  std::vector<Coord> leaves;                  ///< the cell of each leaf
  std::vector<openvdb::CoordBBox> rock_tiles;  ///< each tile of rock (value < 0), voxel indices
  openvdb::CoordBBox box;                     ///< cells of both; empty: no rock at all
};
RockCells rock_cells(const Grid& rock);

}  // namespace bitsim::voxel
