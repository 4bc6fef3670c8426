#include "voxel/rock_cells.hpp"

namespace bitsim::voxel {

RockCells rock_cells(const Grid& rock) {
  RockCells cells;
  for (auto leaf = rock.tree().cbeginLeaf(); leaf; ++leaf) cells.leaves.push_back(leaf_cell(leaf->origin()));
  auto tile = rock.tree().cbeginValueAll();
  tile.setMaxDepth(Grid::TreeType::ValueAllCIter::LEAF_DEPTH - 1);  // tiles only, not leaf voxels
  for (; tile; ++tile)
    if (*tile < 0) cells.rock_tiles.push_back(tile.getBoundingBox());
  for (const Coord& c : cells.leaves) cells.box.expand(c);
  for (const openvdb::CoordBBox& t : cells.rock_tiles) {
    cells.box.expand(leaf_cell(t.min()));
    cells.box.expand(leaf_cell(t.max()));
  }
  return cells;
}

}  // namespace bitsim::voxel
