// The swept tube (brep/swept_tube.hpp) against closed forms: a translation's tube is the hull
// of the part at its two ends; a box turning about an axis sweeps the area its polar extent
// gives, within the chords' sagitta; a part whose faces turn over is told.
#include "brep/swept_tube.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "brep/face_labels.hpp"
#include "brep/swept_hull.hpp"
#include "core/cutter_geometry.hpp"
#include "core/units.hpp"
#include "tests/core/mesh_shapes.hpp"

namespace bitsim::brep {
namespace {

using core::Vec3;

core::Pose turned(double angle, const Vec3& shift = Vec3::Zero()) {
  core::Pose p;
  p.rotation = core::axis_angle(Vec3::UnitZ(), angle);
  p.translation = shift;
  return p;
}

ExactSolid tube_of(const SweptPart& part, const std::vector<core::Pose>& poses) {
  const std::vector<int> sides = face_sides(part.mesh, poses);
  std::string why;
  std::optional<ExactSolid> tube = swept_tube(part, sides, poses, face_label::sweep_front, &why);
  EXPECT_TRUE(tube) << why;
  return tube ? std::move(*tube) : ExactSolid::from_mesh(test::unit_cube(), "cube");
}

TEST(SweptTube, ATranslationSweepsTheHullOfItsEnds) {
  SweptPart table{core::cylinder_mesh(8.0, -2.5, 0.0, 72), {}};
  core::Pose start, end;
  end.translation = Vec3(3.0, 1.0, -0.5);
  const ExactSolid tube = tube_of(table, {start, end});
  const ExactSolid hull = hull_at_poses(table.mesh, {start, end}, "hull");
  EXPECT_NEAR(tube.volume(), hull.volume(), 1e-10 * hull.volume());
  EXPECT_NEAR(tube.intersection(hull, "both").volume(), hull.volume(), 1e-10 * hull.volume());
}

// The box x in [r1, r2], y in [-a, 0], z in [0, h] turning by theta about Z (its face y = 0
// leading): at radius rho the box spans an arc of length L(rho) (in angle), which the turn
// stretches by theta, so the swept volume is h * integral of (L(rho) + theta) rho drho.
double turning_box_volume(double r1, double r2, double a, double h, double theta) {
  const double rho_max = std::hypot(r2, a);
  const int n = 200000;
  double sum = 0;
  for (int i = 0; i < n; ++i) {
    const double rho = r1 + (rho_max - r1) * (i + 0.5) / n;
    const double lo = -std::min(std::asin(std::min(1.0, a / rho)), std::acos(std::min(1.0, r1 / rho)));
    const double hi = -std::acos(std::min(1.0, r2 / rho));
    if (hi > lo) sum += (hi - lo + theta) * rho;
  }
  return h * sum * (rho_max - r1) / n;
}

TEST(SweptTube, ATurningBoxSweepsItsPolarExtent) {
  const double r1 = 40, r2 = 50, a = 3, h = 2, theta = 36 * core::deg;
  SweptPart box{test::box_mesh({r1, -a, 0}, {r2, 0, h}), {}};
  const double expected = turning_box_volume(r1, r2, a, h, theta);
  double previous_error = 1;
  for (int substeps : {18, 36, 72}) {
    std::vector<core::Pose> poses;
    for (int i = 0; i <= substeps; ++i) poses.push_back(turned(theta * i / substeps));
    const double volume = tube_of(box, poses).volume();
    const double error = std::abs(volume / expected - 1);
    std::printf("turning box, %d substeps: %.6f mm3, expected %.6f (%.2e)\n", substeps, volume, expected, error);
    // The chords cut the arcs: the error falls with the square of the substep.
    EXPECT_LT(volume, expected);
    EXPECT_LT(error, 0.6 * std::pow(theta / substeps, 2));
    EXPECT_LT(error, 0.3 * previous_error);
    previous_error = error;
  }
}

TEST(SweptTube, FacesThatTurnOverAreTold) {
  const core::TriangleMesh box = test::box_mesh({40, -3, 0}, {50, 0, 2});
  // Forward, then back: the leading face moves both ways.
  const std::vector<int> sides = face_sides(box, {turned(0), turned(0.1), turned(0.05)});
  EXPECT_NE(std::find(sides.begin(), sides.end(), 0), sides.end());
  const std::vector<int> one_way = face_sides(box, {turned(0), turned(0.1)});
  EXPECT_EQ(std::find(one_way.begin(), one_way.end(), 0), one_way.end());
}

}  // namespace
}  // namespace bitsim::brep
