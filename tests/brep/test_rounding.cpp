// The rounding between booleans (ExactSolid::settle): a point rounded to double where that keeps
// the surface free of self-intersections, kept exact where it would not, and left exact by the
// roundings after until a boolean puts a new point beside it.
#include <cmath>

#include <gtest/gtest.h>

#include "brep/exact_mesh.hpp"
#include "brep/exact_solid.hpp"
#include "core/mesh.hpp"
#include "tests/core/mesh_shapes.hpp"

namespace bitsim::brep {
namespace {

// A unit cube and, above it, a tetrahedron standing on its tip at (0.5, 0.5, tip_z), its base at
// z = 2: two pieces, one solid.
ExactSolid cube_and_tetrahedron(const Kernel::FT& tip_z) {
  ExactMesh mesh;
  const core::TriangleMesh cube = test::box_mesh({0, 0, 0}, {1, 1, 1});
  std::vector<ExactMesh::Vertex_index> v;
  for (const core::Vec3& p : cube.vertices) v.push_back(mesh.add_vertex(ExactPoint(p.x(), p.y(), p.z())));
  for (const auto& t : cube.triangles) mesh.add_face(v[t[0]], v[t[1]], v[t[2]]);
  const auto tip = mesh.add_vertex(ExactPoint(0.5, 0.5, tip_z));
  const auto b0 = mesh.add_vertex(ExactPoint(0, 0, 2)), b1 = mesh.add_vertex(ExactPoint(1, 0, 2)),
             b2 = mesh.add_vertex(ExactPoint(0.5, 1, 2));
  mesh.add_face(b0, b1, b2);
  mesh.add_face(tip, b1, b0);
  mesh.add_face(tip, b2, b1);
  mesh.add_face(tip, b0, b2);
  return solid_of(std::move(mesh), "cube and tetrahedron");
}

core::Box everything() {
  core::Box box;
  box.extend(core::Vec3(-1, -1, -1));
  box.extend(core::Vec3(2, 2, 3));
  return box;
}

// 1 + 2^-54 is not a double; the nearest double is 1, where the tip would touch the cube's top.
TEST(Rounding, APointRoundedOntoAnotherFaceKeepsItsExactCoordinates) {
  const Kernel::FT tip_z = Kernel::FT(1) + Kernel::FT(std::ldexp(1.0, -54));
  ExactSolid solid = cube_and_tetrahedron(tip_z);
  const Kernel::FT volume = 1 + Kernel::FT(1) * Kernel::FT(0.5) * (Kernel::FT(2) - tip_z) / 3;
  EXPECT_EQ(solid.settle(everything()), 1u);
  EXPECT_TRUE(solid.kept_exact());
  // Nothing new beside the tip: the next rounding leaves it be, and still counts it.
  EXPECT_EQ(solid.settle(everything()), 1u);
  EXPECT_NEAR(solid.volume(), CGAL::to_double(volume), 1e-15);
  // Cutting the tip off (up to z = 1.5: a tetrahedron of half the height, an eighth of the
  // volume 1/6) leaves new points on the tetrahedron's edges, rounded without harm.
  const ExactSolid tip_box = ExactSolid::from_mesh(test::box_mesh({-1, -1, 1}, {2, 2, 1.5}), "tip");
  EXPECT_NEAR(solid.subtract(tip_box, "cut"), 1.0 / 48, 1e-12);
  EXPECT_FALSE(solid.kept_exact());
  EXPECT_EQ(solid.settle(everything()), 0u);
}

// 1.5 + 2^-54 rounds to 1.5, in the clear: rounded.
TEST(Rounding, APointRoundedInTheClearBecomesADouble) {
  ExactSolid solid = cube_and_tetrahedron(Kernel::FT(1.5) + Kernel::FT(std::ldexp(1.0, -54)));
  EXPECT_EQ(solid.settle(everything()), 0u);
  EXPECT_FALSE(solid.kept_exact());
}

}  // namespace
}  // namespace bitsim::brep
