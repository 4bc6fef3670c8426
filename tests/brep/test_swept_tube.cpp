// The swept tube (brep/swept_tube.hpp) against closed forms: a translation's tube is the hull
// of the part at its two ends; a box turning about an axis sweeps the area its polar extent
// gives, within the chords' sagitta; a part whose faces turn over is told.
#include "brep/swept_tube.hpp"

#include <cmath>
#include <map>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "brep/face_labels.hpp"
#include "brep/swept_hull.hpp"
#include "core/bit/bit_source.hpp"
#include "core/config/config.hpp"
#include "core/bit/cutter_geometry.hpp"
#include "core/base/units.hpp"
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
  const ExactSolid hull = hull_at_poses(table.mesh, {}, {start, end}, face_label::sweep_front, "hull");
  EXPECT_NEAR(tube.volume(), hull.volume(), 1e-10 * hull.volume());
  EXPECT_NEAR(tube.intersection(hull, "both").volume(), hull.volume(), 1e-10 * hull.volume());
}

// A hull's faces that are the part's at the last pose are its front, with the regions of the
// part's faces they lie in, those at the first its back, the rest its side: a table moved 1 mm
// along its axis has its face at the end as its front and its side band as its side.
TEST(SweptTube, AHullsFrontIsThePartsFacesAtTheLastPose) {
  const core::TriangleMesh table = core::cylinder_mesh(8.0, -2.5, 0.0, 72);
  std::vector<core::CutterRegion> regions;
  for (const auto& t : table.triangles) {
    const Vec3 n = (table.vertices[t[1]] - table.vertices[t[0]]).cross(table.vertices[t[2]] - table.vertices[t[0]]);
    regions.push_back(std::abs(n.normalized().z()) > 0.5 ? core::CutterRegion::face : core::CutterRegion::side);
  }
  core::Pose start, end;
  end.translation = Vec3(0, 0, 1);
  const LabelledMesh hull =
      hull_at_poses(table, regions, {start, end}, face_label::sweep_front, "hull").labelled_mesh();
  const double polygon = 0.5 * 72 * 64 * std::sin(2 * core::pi / 72), perimeter = 72 * 16 * std::sin(core::pi / 72);
  double front = 0, back = 0, side = 0;
  for (std::size_t t = 0; t < hull.mesh.triangles.size(); ++t) {
    const auto& c = hull.mesh.triangles[t];
    const Vec3 a = hull.mesh.vertices[c[0]], b = hull.mesh.vertices[c[1]], d = hull.mesh.vertices[c[2]];
    const double area = 0.5 * (b - a).cross(d - a).norm();
    if (hull.labels[t] == face_label::front(core::CutterRegion::face)) front += area;
    if (hull.labels[t] == face_label::sweep_back) back += area;
    if (hull.labels[t] == face_label::sweep_wall) side += area;
  }
  EXPECT_NEAR(front, polygon, 1e-9 * polygon);
  EXPECT_NEAR(back, polygon, 1e-9 * polygon);
  EXPECT_NEAR(side, perimeter * 3.5, 1e-9 * perimeter);
}

// The hull of a part turning about Z fills the inside of its points' arcs: by r (1 - cos(theta / 2))
// for the point farthest from the axis, r, over a turn theta; by nothing for a translation.
TEST(SweptHull, ItsSagittaIsTheFarthestPointsOverTheTurn) {
  const core::TriangleMesh box = test::box_mesh(Vec3(2, -1, 0), Vec3(5, 1, 1));
  const double r = std::hypot(5.0, 1.0), theta = 4 * core::deg;
  std::vector<core::Pose> turn;
  for (int i = 0; i <= 4; ++i) turn.push_back(turned(theta * i / 4));
  EXPECT_NEAR(hull_sagitta_mm(box, turn), r * (1 - std::cos(theta / 2)), 1e-12);
  EXPECT_EQ(hull_sagitta_mm(box, {turn.front(), turn.back()}), 0.0);  // no pose between
  EXPECT_NEAR(hull_sagitta_mm(box, {turned(0), turned(0, Vec3(1, 2, 3)), turned(0, Vec3(2, 4, 6))}), 0.0, 1e-15);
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

// How many of the edges at each vertex of `part` part a front face from a back one.
std::vector<int> silhouette_edges_at_vertices(const core::TriangleMesh& part, const std::vector<int>& sides) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::size_t> face_of;
  for (std::size_t t = 0; t < part.triangles.size(); ++t)
    for (int e = 0; e < 3; ++e) face_of[{part.triangles[t][e], part.triangles[t][(e + 1) % 3]}] = t;
  std::vector<int> count(part.vertices.size(), 0);
  for (const auto& [edge, t] : face_of)
    if (sides[t] > 0 && sides.at(face_of.at({edge.second, edge.first})) < 0) {
      ++count[edge.first];
      ++count[edge.second];
    }
  return count;
}

// Whether every two triangles of `part` that share an edge and lie in one plane are on one side.
bool flat_neighbours_alike(const core::TriangleMesh& part, const std::vector<int>& sides) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::size_t> face_of;
  for (std::size_t t = 0; t < part.triangles.size(); ++t)
    for (int e = 0; e < 3; ++e) face_of[{part.triangles[t][e], part.triangles[t][(e + 1) % 3]}] = t;
  for (const auto& [edge, t] : face_of) {
    const std::size_t u = face_of.at({edge.second, edge.first});
    const Vec3 a = core::triangle_normal(part, t).normalized(), b = core::triangle_normal(part, u).normalized();
    if (a.dot(b) > 1 - 1e-12 && sides[t] != sides[u]) return false;
  }
  return true;
}

// The default bit's tables turning with the bit, over a 36-degree window: their chamfers' and
// sides' flat quads are nearly tangent to their motion, and near the axis the motion's direction
// varies across a face. A flat quad takes one side as a whole (its two triangles, each taken by
// its own centre, fell on opposite sides, and the tube's front and back crossed along the
// diagonal: 12 of the 32 tubes intersected themselves), no vertex has more than two silhouette
// edges, and the tube is a solid for every table but the one nearest the axis (cutter_b1_01,
// 6.4 mm out, whose chamfer's neighbouring quads take opposite sides: it is swept by hulls).
TEST(SweptTube, TablesTurningWithTheBitSweepTubesThatAreSolids) {
  const core::Config config = core::resolve_config(nlohmann::json::object(), "test", {});
  const core::Bit bit = core::load_bit(config.bit);
  const auto motion = core::make_motion(config.motion, bit);
  std::vector<core::Pose> window;
  for (int i = 0; i <= 36; ++i) window.push_back(motion->pose(i * core::deg / motion->spin_rate_rad_s()));
  int tables = 0;
  std::vector<std::string> folding;
  for (const core::Part& part : bit.parts) {
    if (!core::removes_rock(part.role)) continue;
    ++tables;
    const std::vector<int> sides = face_sides(part.mesh, window);
    for (const int n : silhouette_edges_at_vertices(part.mesh, sides))
      EXPECT_TRUE(n == 0 || n == 2) << part.name << ": a vertex with " << n << " silhouette edges";
    EXPECT_TRUE(flat_neighbours_alike(part.mesh, sides)) << part.name;
    if (!swept_tube({part.mesh, part.triangle_regions}, sides, window, face_label::sweep_front))
      folding.push_back(part.name);
  }
  EXPECT_EQ(tables, static_cast<int>(bit.cutters.size()));
  EXPECT_EQ(folding, std::vector<std::string>{"cutter_b1_01"});
}

}  // namespace
}  // namespace bitsim::brep
