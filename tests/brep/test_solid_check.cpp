// brep::solid_defect: crossings and nesting found exactly, on meshes whose answer is known.
#include <gtest/gtest.h>

#include "brep/solid_check.hpp"
#include "core/bit/bit_generator.hpp"
#include "core/config/config.hpp"
#include "core/mesh/mesh.hpp"
#include "core/mesh/mesh_check.hpp"

namespace bitsim::brep {
namespace {

using core::box_mesh;
using core::TriangleMesh;
using core::Vec3;

TriangleMesh joined(const TriangleMesh& a, const TriangleMesh& b) {
  TriangleMesh m = a;
  const auto offset = static_cast<std::uint32_t>(a.vertices.size());
  m.vertices.insert(m.vertices.end(), b.vertices.begin(), b.vertices.end());
  for (auto t : b.triangles) m.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
  return m;
}

TEST(SolidCheck, ABoxIsASolid) { EXPECT_EQ(solid_defect(box_mesh({0, 0, 0}, {10, 10, 10}), Shells::apart), ""); }

TEST(SolidCheck, ShellsApartAreASolid) {
  EXPECT_EQ(solid_defect(joined(box_mesh({0, 0, 0}, {10, 10, 10}), box_mesh({20, 0, 0}, {30, 10, 10})), Shells::apart), "");
}

TEST(SolidCheck, OverlappingShellsAreAContactPartsDefectAndACuttersUnion) {
  const TriangleMesh two = joined(box_mesh({0, 0, 0}, {10, 10, 10}), box_mesh({5, 5, 5}, {15, 15, 15}));
  ASSERT_TRUE(core::check_mesh(two).ok());  // what edges show is fine: only the overlap is wrong
  const std::string defect = solid_defect(two, Shells::apart);
  EXPECT_EQ(defect.rfind("shells 1 and 2 of 2 overlap or touch near (", 0), 0u) << defect;
  EXPECT_EQ(solid_defect(two, Shells::overlap), "");
}

TEST(SolidCheck, ShellsTouchingInAFaceCross) {
  // Face to face, the shared plane counts the contact surface twice: refused as a crossing.
  const TriangleMesh two = joined(box_mesh({0, 0, 0}, {10, 10, 10}), box_mesh({10, 0, 0}, {20, 10, 10}));
  const std::string defect = solid_defect(two, Shells::apart);
  EXPECT_EQ(defect.rfind("shells 1 and 2 of 2 overlap or touch near (", 0), 0u) << defect;
}

TEST(SolidCheck, AShellInsideAnotherIsNamed) {
  EXPECT_EQ(solid_defect(joined(box_mesh({0, 0, 0}, {10, 10, 10}), box_mesh({3, 3, 3}, {6, 6, 6})), Shells::apart),
            "shell 2 of 2 lies inside shell 1 near (3, 3, 3)");
  EXPECT_EQ(solid_defect(joined(box_mesh({3, 3, 3}, {6, 6, 6}), box_mesh({0, 0, 0}, {10, 10, 10})), Shells::apart),
            "shell 1 of 2 lies inside shell 2 near (3, 3, 3)");
}

TEST(SolidCheck, AFoldedShellCrossesItself) {
  TriangleMesh folded = box_mesh({0, 0, 0}, {10, 10, 10});
  folded.vertices[7] = Vec3(6, 6, -4);  // the top corner pushed down through the bottom face
  ASSERT_TRUE(core::check_mesh(folded).ok());
  EXPECT_EQ(solid_defect(folded, Shells::apart).rfind("triangles cross near (", 0), 0u);
  // Beside an overlapping shell, on a cutter, the folded one is still named.
  const TriangleMesh table = joined(box_mesh({-20, 0, 0}, {-10, 10, 10}), folded);
  EXPECT_EQ(solid_defect(table, Shells::overlap).rfind("shell 2 of 2 crosses itself near (", 0), 0u)
      << solid_defect(table, Shells::overlap);
}

TEST(SolidCheck, ShellsMeetingInAVertexAreRefused) {
  TriangleMesh two = joined(box_mesh({0, 0, 0}, {10, 10, 10}), box_mesh({10, 10, 10}, {20, 20, 20}));
  // Weld the second box's low corner onto the first's high corner: one vertex, two shells.
  for (auto& t : two.triangles)
    for (auto& c : t)
      if (c == 8) c = 7;
  EXPECT_EQ(solid_defect(two, Shells::apart), "shells meet in a single vertex (each shell must be apart)");
  EXPECT_EQ(solid_defect(two, Shells::overlap), "shells meet in a single vertex (each shell must be apart)");
}

TEST(SolidCheck, EveryPartOfTheDefaultBitIsASolid) {
  const core::Config config = core::resolve_config(nlohmann::json::object(), "test", {});
  const core::Bit bit = core::generate_bit(config.bit.design);
  for (const core::Part& part : bit.parts)
    EXPECT_EQ(solid_defect(part.mesh, removes_rock(part.role) ? Shells::overlap : Shells::apart), "") << part.name;
}

}  // namespace
}  // namespace bitsim::brep
