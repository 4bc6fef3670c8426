// The run-long clearance bound against the exact distance to a box of rock: never above it,
// and close enough to it to clear what is far away.
#include "voxel/air_clearance.hpp"

#include <algorithm>
#include <cmath>
#include <random>

#include <gtest/gtest.h>
#include <openvdb/tools/MeshToVolume.h>

#include "voxel_test_support.hpp"

namespace bitsim::voxel {
namespace {

constexpr double h = 0.25;
const core::Vec3 box_lo(-30, -30, -20), box_hi(30, 30, 0);

double distance_to_box(const core::Vec3& p) {
  const core::Vec3 outside = (box_lo - p).cwiseMax(p - box_hi).cwiseMax(core::Vec3::Zero());
  return outside.norm();
}

Grid::Ptr box_rock() {
  const auto transform = openvdb::math::Transform::createLinearTransform(h);
  return openvdb::tools::createLevelSetBox<Grid>(openvdb::BBoxd({-30, -30, -20}, {30, 30, 0}), *transform, 3.0);
}

TEST(VoxelAirClearance, NeverAboveTheDistanceAndWithinThreeCellsOfIt) {
  const VoxelFrame frame = test_frame(h);
  const AirClearance air(*box_rock(), frame);
  const double cell = Leaf::DIM * h;
  std::mt19937 random(7);
  std::uniform_real_distribution<double> x(-60, 60), z(-50, 40);
  int near = 0, far = 0;
  for (int n = 0; n < 20000; ++n) {
    const core::Vec3 p(x(random), x(random), z(random));
    const double exact = distance_to_box(p);
    const double bound = air(p);
    ASSERT_LE(bound, exact + 1e-9) << p.transpose();
    ASSERT_GE(bound, 0.0);
    // Near the rock the bound loses the reach of a cell's rock (sqrt(3) 4.5 voxels), the
    // offset from the cell's centre (up to sqrt(3) 3.5) and the band's leaves standing out of
    // the rock by up to a cell: below 3 cells (24 voxels) in all. Further out (beyond the
    // table's margin, off the box's edges and corners) it loses more, but still clears a block.
    if (exact > 3 * cell && exact < 6 * cell) {
      ++near;
      EXPECT_GT(bound, exact - 3 * cell) << p.transpose();
    } else if (exact >= 6 * cell) {
      ++far;
      EXPECT_GT(bound, 3 * cell) << p.transpose();
    }
  }
  EXPECT_GT(near, 500);
  EXPECT_GT(far, 10000);
}

TEST(VoxelAirClearance, ARockWithoutRockClearsEverythingAndTheDefaultNothing) {
  const VoxelFrame frame = test_frame(h);
  const Grid empty(frame.background);
  EXPECT_GT(AirClearance(empty, frame)(core::Vec3::Zero()), 1e100);
  EXPECT_EQ(AirClearance()(core::Vec3(100, 0, 0)), 0.0);
}

}  // namespace
}  // namespace bitsim::voxel
