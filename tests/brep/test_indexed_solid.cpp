// A solid indexed for many intersections (brep/indexed_solid.hpp) gives what the boolean gives,
// whether the part crosses its surface, lies inside, outside, or around it, and tells which;
// and parts moved in exact arithmetic (ExactSolid::transformed) keep their volume, and moved in
// doubles (transformed_to_doubles) are their meshes moved.
#include "brep/indexed_solid.hpp"

#include <cmath>
#include <optional>

#include <gtest/gtest.h>

#include "brep/exact_solid.hpp"
#include "brep/face_labels.hpp"
#include "core/mesh/mesh.hpp"
#include "core/base/units.hpp"
#include "tests/core/mesh_shapes.hpp"

namespace bitsim::brep {
namespace {

using core::Vec3;

// Turned about `axis` through the origin, then moved to `to`.
core::Pose turned(double degrees, const Vec3& to, const Vec3& axis = Vec3(0.3, 0.4, 1)) {
  core::Pose p;
  p.rotation = Eigen::Quaterniond(Eigen::AngleAxisd(degrees * core::pi / 180, axis.normalized()));
  p.translation = to;
  return p;
}

ExactSolid labelled_box(const Vec3& min, const Vec3& max, int label, const std::string& what) {
  return ExactSolid::from_mesh(test::box_mesh(min, max), what, std::vector<int>(12, label));
}

TEST(ExactSolid, AMovedSolidKeepsItsVolumeAndLandsWhereItsMeshDoes) {
  const ExactSolid cube = labelled_box({-0.5, -0.5, -0.5}, {0.5, 0.5, 0.5}, face_label::part_facet, "cube");
  const core::Pose pose = turned(30, {4, 5, 6});
  const ExactSolid moved = cube.transformed(pose);
  EXPECT_NEAR(moved.volume(), 1, 1e-14);
  const core::Box expected = core::bounding_box(core::transformed(test::box_mesh({-0.5, -0.5, -0.5}, {0.5, 0.5, 0.5}),
                                                                  pose));
  EXPECT_NEAR((moved.bounding_box().min - expected.min).norm(), 0, 1e-14);
  EXPECT_NEAR((moved.bounding_box().max - expected.max).norm(), 0, 1e-14);
}

TEST(ExactSolid, AMovedSolidRoundedToDoublesIsItsMeshMovedWithItsLabels) {
  const core::TriangleMesh mesh = test::box_mesh({-0.5, -0.5, -0.5}, {0.5, 0.5, 0.5});
  const ExactSolid cube = labelled_box({-0.5, -0.5, -0.5}, {0.5, 0.5, 0.5}, face_label::part_facet, "cube");
  const core::Pose pose = turned(30, {4, 5, 6});
  const std::optional<ExactSolid> moved = cube.transformed_to_doubles(pose);
  ASSERT_TRUE(moved);
  EXPECT_FALSE(moved->kept_exact());
  EXPECT_NEAR(moved->volume(), 1, 1e-14);
  const LabelledMesh surface = moved->labelled_mesh();
  const core::TriangleMesh expected = core::transformed(mesh, pose);
  ASSERT_EQ(surface.mesh.vertices.size(), expected.vertices.size());
  for (std::size_t v = 0; v < expected.vertices.size(); ++v) EXPECT_EQ(surface.mesh.vertices[v], expected.vertices[v]);
  EXPECT_EQ(surface.mesh.triangles, expected.triangles);
  EXPECT_EQ(surface.labels, std::vector<int>(12, face_label::part_facet));
}

// Each case against ExactSolid::intersection and against its closed form.
TEST(IndexedSolid, GivesWhatTheBooleanGivesInsideOutsideAcrossAndAround) {
  const ExactSolid block = labelled_box({0, 0, 0}, {10, 10, 10}, 0, "block");
  const IndexedSolid indexed(block);
  const ExactSolid cube = labelled_box({-0.5, -0.5, -0.5}, {0.5, 0.5, 0.5}, face_label::part_facet, "cube");
  using Relation = IndexedSolid::Relation;
  struct Case {
    const char* name;
    ExactSolid part;
    double volume;
    Relation relation;
  };
  const Case cases[] = {
      {"outside", cube.transformed(turned(30, {20, 5, 5})), 0, Relation::apart},
      // Turned square on, off the block's edge along z: the boxes overlap, the solids do not
      // (the square's near side is the line x + y = 21.2 - sqrt(1/2)).
      {"beside, boxes overlapping", cube.transformed(turned(45, {10.6, 10.6, 5}, Vec3::UnitZ())), 0, Relation::apart},
      {"inside", cube.transformed(turned(30, {4, 5, 6})), 1, Relation::inside},
      {"across a face", cube.transformed(turned(0, {10, 5, 5})), 0.5, Relation::crossing},
      {"around", labelled_box({-1, -1, -1}, {11, 11, 11}, face_label::part_facet, "around"), 1000, Relation::crossing},
  };
  for (const Case& c : cases) {
    EXPECT_EQ(indexed.relation(c.part), c.relation) << c.name;
    const ExactSolid fast = indexed.intersection(c.part, c.name);
    const ExactSolid boolean = block.intersection(c.part, c.name);
    EXPECT_NEAR(fast.volume(), c.volume, 1e-12) << c.name;
    EXPECT_NEAR(fast.volume(), boolean.volume(), 1e-12) << c.name;
    EXPECT_EQ(fast.empty(), boolean.empty()) << c.name;
    // The part's faces inside the block, with the part's label: its contact area.
    const auto part_area = [](const ExactSolid& s) {
      const LabelledMesh m = s.labelled_mesh();
      double area = 0;
      for (std::size_t t = 0; t < m.labels.size(); ++t)
        if (face_label::is_part(m.labels[t])) area += 0.5 * core::triangle_normal(m.mesh, t).norm();
      return area;
    };
    EXPECT_NEAR(part_area(fast), part_area(boolean), 1e-12) << c.name;
  }
}

}  // namespace
}  // namespace bitsim::brep
