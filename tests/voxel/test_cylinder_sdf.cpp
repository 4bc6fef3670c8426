// The diamond table's distance against closed forms, and the vectorised single-precision batch
// against the double-precision evaluation it stands in for in the sweep.
#include "voxel/cylinder_sdf.hpp"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "voxel_test_support.hpp"

namespace bitsim::voxel {
namespace {

CylinderSdf table() { return CylinderSdf(chamfered_cutter()); }

TEST(VoxelCylinderSdf, DistancesToEachSurfaceOfTheTable) {
  const CylinderSdf sdf = table();
  const auto check = [&](const core::Vec3& p, double phi, int segment, const core::Vec3& gradient) {
    const CutterDistance d = sdf.evaluate(p);
    EXPECT_NEAR(d.phi, phi, 1e-12) << p.transpose();
    EXPECT_EQ(d.segment, segment) << p.transpose();
    EXPECT_LT((d.gradient - gradient).norm(), 1e-12) << p.transpose();
  };
  check({0, 0, 1}, 1, 0, core::Vec3::UnitZ());                  // above the face
  check({0.3, 0.4, -1}, -1, 0, core::Vec3::UnitZ());            // inside, nearest the face
  check({0, 10, -1.5}, 2, 2, core::Vec3::UnitY());               // beside the side
  check({1, 0, -3}, 0.5, 3, -core::Vec3::UnitZ());               // below the back
  const double s = std::sqrt(0.5);                                // chamfer normal (1, 1) / sqrt 2
  check({7.75 + 0.3 * s, 0, -0.25 + 0.3 * s}, 0.3, 1, core::Vec3(s, 0, s));
  EXPECT_EQ(sdf.region(1), core::CutterRegion::chamfer);
  EXPECT_EQ(sdf.region(2), core::CutterRegion::side);
}

TEST(VoxelCylinderSdf, TheSinglePrecisionBatchAgreesWithTheDoubleEvaluation) {
  const CylinderSdf sdf = table();
  const core::Mat3 rotation = Eigen::AngleAxisd(0.7, core::Vec3(1, 2, 3).normalized()).toRotationMatrix();
  const core::Vec3 origin_local(1.5, -2.0, -0.7);  // the batch's centre, table frame
  std::mt19937 random(3);
  std::uniform_real_distribution<double> offset(-11, 11);
  const std::size_t n = 4099;  // not a multiple of any vector width
  std::vector<float> dx(n), dy(n), dz(n);
  for (std::size_t i = 0; i < n; ++i) {
    dx[i] = static_cast<float>(offset(random));
    dy[i] = static_cast<float>(offset(random));
    dz[i] = static_cast<float>(0.4 * offset(random));
  }
  TableBatch batch;
  sdf.evaluate_batch(rotation, origin_local, n, dx.data(), dy.data(), dz.data(), batch);
  ASSERT_EQ(batch.phi.size(), n);
  int other_segment = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const core::Vec3 local = rotation * core::Vec3(dx[i], dy[i], dz[i]) + origin_local;
    const CutterDistance d = sdf.evaluate(local);
    EXPECT_NEAR(batch.x[i], local.x(), 1e-5);
    EXPECT_NEAR(batch.phi[i], d.phi, 2e-5) << local.transpose();
    if (batch.segment[i] != d.segment) {
      ++other_segment;  // a point on the boundary between two segments' regions
      continue;
    }
    EXPECT_LT((core::Vec3(batch.gx[i], batch.gy[i], batch.gz[i]) - d.gradient).norm(), 1e-3) << local.transpose();
  }
  EXPECT_LE(other_segment, 2);
}

}  // namespace
}  // namespace bitsim::voxel
