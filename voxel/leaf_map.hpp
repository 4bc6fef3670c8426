#pragma once
/// @file leaf_map.hpp
/// @brief Internal to bitsim::voxel: which leaf-sized cells of the rock hold a leaf, a bit each.
///
/// The contact measures look for the band around a block beyond it (contact.cpp) by asking
/// about tens of cells per block, every step; a tree probe per cell reaches a leaf's header that
/// the cache has not seen, a bit is one load from a small array. The engine keeps the map in step
/// with the tree: the leaves its writing makes are added, and the map is rebuilt after each
/// pruning. Cells are indexed over the box of the initial rock's leaves and rock tiles, where
/// every later leaf lies: leaves are made only where the rock had values below the band's top.

#include <cstdint>
#include <vector>

#include "voxel/level_set.hpp"
#include "voxel/rock_cells.hpp"

namespace bitsim::voxel {

class LeafMap {
public:
  LeafMap() = default;  ///< covers nothing
  /// Covers nothing either when the box passes 256 M cells (32 MB of bits).
  explicit LeafMap(const Grid& rock);

  /// False: has_leaf() cannot answer, probe the tree.
  bool covers() const { return !bits_.empty(); }
  /// Whether the rock has a leaf at the leaf-aligned `origin` (covers() only).
  bool has_leaf(const Coord& origin) const {
    const Coord c = leaf_cell(origin);
    if (!box_.isInside(c)) return false;
    const std::size_t i = index(c);
    return (bits_[i >> 6] >> (i & 63)) & 1u;
  }

  /// Whether `voxels` (indices) reach the outermost cells of the box (covers() only): where the
  /// rock can be cut off, rock meeting air without a band between (rock_builder.cpp).
  bool reaches_edge(const openvdb::CoordBBox& voxels) const {
    const Coord lo = leaf_cell(voxels.min()), hi = leaf_cell(voxels.max());
    for (int axis = 0; axis < 3; ++axis)
      if (lo[axis] <= box_.min()[axis] || hi[axis] >= box_.max()[axis]) return true;
    return false;
  }

  /// A leaf made at `origin` (inside the box, as every leaf the engine makes is).
  void add(const Coord& origin);
  /// After the tree dropped leaves (pruning): the map of the rock's leaves now.
  void rebuild(const Grid& rock);

private:
  std::size_t index(const Coord& cell) const {
    return (static_cast<std::size_t>(cell.x() - box_.min().x()) * dims_.y() + (cell.y() - box_.min().y())) *
               dims_.z() +
           (cell.z() - box_.min().z());
  }

  openvdb::CoordBBox box_;  ///< cell indices (leaf origins / leaf size)
  Coord dims_;
  std::vector<std::uint64_t> bits_;
};

}  // namespace bitsim::voxel
