// The map of the rock's leaves answers as the tree does, after leaves are made and after the
// tree drops some; a leaf's mask answers for its active voxels.
#include "voxel/leaf_map.hpp"

#include <random>

#include <gtest/gtest.h>
#include <openvdb/tools/LevelSetSphere.h>
#include <openvdb/tools/Prune.h>

#include "voxel/rock_cells.hpp"

namespace bitsim::voxel {
namespace {

constexpr int dim = static_cast<int>(Leaf::DIM);

// Every leaf-aligned cell of the grid's box, grown by two leaves: the map and the tree agree.
void expect_as_the_tree(const LeafMap& map, const Grid& rock) {
  openvdb::CoordBBox box = rock.evalActiveVoxelBoundingBox();
  box.expand(2 * dim);
  int leaves = 0;
  visit_leaf_cells(box, [&](const Coord& origin) {
    const bool in_tree = rock.tree().probeConstLeaf(origin) != nullptr;
    EXPECT_EQ(map.has_leaf(origin), in_tree) << origin;
    leaves += in_tree;
    return map.has_leaf(origin) != in_tree;  // the first disagreement is enough
  });
  EXPECT_GT(leaves, 0);
}

TEST(VoxelLeafMap, AnswersAsTheTreeAsLeavesComeAndGo) {
  // A sphere of rock: a shell of leaves around tiles of rock inside.
  Grid::Ptr rock = openvdb::tools::createLevelSetSphere<Grid>(6.0f, openvdb::Vec3f(0.3f, -0.2f, 0.1f), 0.25f, 3.0f);
  LeafMap map(*rock);
  ASSERT_TRUE(map.covers());
  expect_as_the_tree(map, *rock);

  // A leaf made in the middle, as writing into a tile of rock does.
  const Coord middle(0, 0, 0);
  ASSERT_EQ(rock->tree().probeConstLeaf(middle), nullptr);
  rock->tree().touchLeaf(middle);
  map.add(middle);
  expect_as_the_tree(map, *rock);

  // Pruning folds it back into the tile: rebuilt, the map forgets it.
  openvdb::tools::prune(rock->tree());
  ASSERT_EQ(rock->tree().probeConstLeaf(middle), nullptr);
  map.rebuild(*rock);
  expect_as_the_tree(map, *rock);
}

TEST(VoxelLeafMap, AnActiveVoxelWithinABoxIsFoundInItsLeafsMask) {
  // Random boxes about the sphere's shell, each leaf they meet asked: the mask's answer is the
  // voxels' own, one by one.
  Grid::Ptr rock = openvdb::tools::createLevelSetSphere<Grid>(6.0f, openvdb::Vec3f(0.3f, -0.2f, 0.1f), 0.25f, 3.0f);
  const Grid::ConstAccessor acc = rock->getConstAccessor();
  std::mt19937 random(3);
  std::uniform_int_distribution<int> place(-30, 30), size(0, 9);
  int found = 0, none = 0;
  for (int n = 0; n < 2000; ++n) {
    const Coord lo(place(random), place(random), place(random));
    const openvdb::CoordBBox box(lo, lo.offsetBy(size(random), size(random), size(random)));
    for (auto leaf = rock->tree().cbeginLeaf(); leaf; ++leaf) {
      if (!box.hasOverlap(leaf->getNodeBoundingBox())) continue;
      bool active = false;
      for (auto ijk = box.begin(); ijk; ++ijk) active |= leaf->getNodeBoundingBox().isInside(*ijk) && leaf->isValueOn(*ijk);
      ASSERT_EQ(any_active_within(*leaf, box), active) << box << " in " << leaf->origin();
      found += active;
      none += !active;
    }
  }
  EXPECT_GT(found, 100);
  EXPECT_GT(none, 100);
}

TEST(VoxelLeafMap, BoxesReachTheEdgeOnTheOutermostCells) {
  Grid::Ptr rock = openvdb::tools::createLevelSetSphere<Grid>(6.0f, openvdb::Vec3f(0.3f, -0.2f, 0.1f), 0.25f, 3.0f);
  const LeafMap map(*rock);
  const openvdb::CoordBBox cells = rock_cells(*rock).box;
  const Coord inner((cells.min().x() + 1) * dim, (cells.min().y() + 1) * dim, (cells.min().z() + 1) * dim);
  EXPECT_FALSE(map.reaches_edge(openvdb::CoordBBox(inner, inner.offsetBy(dim - 1))));
  EXPECT_TRUE(map.reaches_edge(openvdb::CoordBBox(inner.offsetBy(-1, 0, 0), inner.offsetBy(dim - 1))));
  const Coord outer(cells.max().x() * dim, 0, 0);
  EXPECT_TRUE(map.reaches_edge(openvdb::CoordBBox(outer, outer)));
  EXPECT_FALSE(map.reaches_edge(openvdb::CoordBBox(outer.offsetBy(-1, 0, 0), outer.offsetBy(-1, 0, 0))));
}

TEST(VoxelLeafMap, DefaultCoversNothing) {
  EXPECT_FALSE(LeafMap().covers());
  EXPECT_FALSE(LeafMap(Grid(3.0f)).covers());  // no rock at all
}

}  // namespace
}  // namespace bitsim::voxel
