// Rock slivers: a slab thinner than two voxels is one; a thick slab, two plain faces, is not.
#include "voxel/sliver.hpp"

#include <gtest/gtest.h>
#include <openvdb/tools/MeshToVolume.h>

#include "voxel_test_support.hpp"

namespace bitsim::voxel {
namespace {

constexpr double h = 0.25;

VoxelFrame frame() { return test_frame(h); }

// The rock slab |x| <= half_thickness (wide in y and z), and a carving that changed every voxel
// of the block |x|, |y|, |z| <= 2 mm to the rock's value there, as if a cutter had just cut the
// slab's two faces.
SliverReport slab_slivers(double half_thickness) {
  const auto transform = openvdb::math::Transform::createLinearTransform(h);
  const Grid::Ptr rock = openvdb::tools::createLevelSetBox<Grid>(
      openvdb::BBoxd({-half_thickness, -10, -10}, {half_thickness, 10, 10}), *transform, 3.0);
  const auto acc = rock->getConstAccessor();
  // Leaf by leaf, with the leaf runs, as the carver lists them.
  Carving carving;
  const openvdb::CoordBBox block(Coord(-8), Coord(8));
  for (int x = -8; x <= 8; x += Leaf::DIM)
    for (int y = -8; y <= 8; y += Leaf::DIM)
      for (int z = -8; z <= 8; z += Leaf::DIM) {
        const LeafRun run{Coord(x, y, z), static_cast<std::uint32_t>(carving.changes.size()), 0};
        for (auto ijk = openvdb::CoordBBox(run.origin, run.origin.offsetBy(Leaf::DIM - 1)).begin(); ijk; ++ijk)
          if (block.isInside(*ijk)) carving.changes.push_back({*ijk, -3 * static_cast<float>(h), acc.getValue(*ijk), 0});
        carving.leaves.push_back({run.origin, run.begin, static_cast<std::uint32_t>(carving.changes.size())});
      }
  return find_slivers(*rock, carving, frame(), 2 * h);
}

TEST(VoxelSliver, ASlabThinnerThanTwoVoxelsIsASliver) {
  const double thickness = 0.3;  // 1.2 voxels
  const SliverReport r = slab_slivers(thickness / 2);
  ASSERT_TRUE(r.found);
  EXPECT_NEAR(r.thickness_mm, thickness, 0.5 * h);
  EXPECT_LE(r.box.max.x() - r.box.min.x(), thickness + 2 * h);  // at the slab, not beside it
}

TEST(VoxelSliver, AThickSlabIsNot) {
  EXPECT_FALSE(slab_slivers(2.0).found);  // 4 mm: two faces, each a plain surface
}

}  // namespace
}  // namespace bitsim::voxel
