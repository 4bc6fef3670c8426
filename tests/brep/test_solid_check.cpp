// brep::solid_defect: crossings and nesting found exactly, on meshes whose answer is known.
#include <gtest/gtest.h>

#include "brep/solid_check.hpp"
#include "core/bit/bit_generator.hpp"
#include "core/config/config.hpp"
#include "core/mesh/mesh_check.hpp"

namespace bitsim::brep {
namespace {

using core::TriangleMesh;
using core::Vec3;

// An axis-aligned box, outward; corner i has x, y, z high where bits 2, 1, 0 of i are set.
TriangleMesh box(const Vec3& lo, const Vec3& hi) {
  TriangleMesh m;
  for (int i = 0; i < 8; ++i)
    m.vertices.emplace_back(i & 4 ? hi.x() : lo.x(), i & 2 ? hi.y() : lo.y(), i & 1 ? hi.z() : lo.z());
  m.triangles = {{0, 3, 2}, {0, 1, 3}, {4, 7, 5}, {4, 6, 7}, {0, 5, 1}, {0, 4, 5},
                 {2, 7, 6}, {2, 3, 7}, {0, 6, 4}, {0, 2, 6}, {1, 7, 3}, {1, 5, 7}};
  return m;
}

TriangleMesh joined(const TriangleMesh& a, const TriangleMesh& b) {
  TriangleMesh m = a;
  const auto offset = static_cast<std::uint32_t>(a.vertices.size());
  m.vertices.insert(m.vertices.end(), b.vertices.begin(), b.vertices.end());
  for (auto t : b.triangles) m.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
  return m;
}

TEST(SolidCheck, ABoxIsASolid) { EXPECT_EQ(solid_defect(box({0, 0, 0}, {10, 10, 10}), Shells::apart), ""); }

TEST(SolidCheck, ShellsApartAreASolid) {
  EXPECT_EQ(solid_defect(joined(box({0, 0, 0}, {10, 10, 10}), box({20, 0, 0}, {30, 10, 10})), Shells::apart), "");
}

TEST(SolidCheck, OverlappingShellsAreAContactPartsDefectAndACuttersUnion) {
  const TriangleMesh two = joined(box({0, 0, 0}, {10, 10, 10}), box({5, 5, 5}, {15, 15, 15}));
  ASSERT_TRUE(core::check_mesh(two).ok());  // what edges show is fine: only the overlap is wrong
  const std::string defect = solid_defect(two, Shells::apart);
  EXPECT_EQ(defect.rfind("shells 1 and 2 of 2 overlap or touch near (", 0), 0u) << defect;
  EXPECT_EQ(solid_defect(two, Shells::overlap), "");
}

TEST(SolidCheck, ShellsTouchingInAFaceCross) {
  // Face to face, the shared plane counts the contact surface twice: refused as a crossing.
  const TriangleMesh two = joined(box({0, 0, 0}, {10, 10, 10}), box({10, 0, 0}, {20, 10, 10}));
  const std::string defect = solid_defect(two, Shells::apart);
  EXPECT_EQ(defect.rfind("shells 1 and 2 of 2 overlap or touch near (", 0), 0u) << defect;
}

TEST(SolidCheck, AShellInsideAnotherIsNamed) {
  EXPECT_EQ(solid_defect(joined(box({0, 0, 0}, {10, 10, 10}), box({3, 3, 3}, {6, 6, 6})), Shells::apart),
            "shell 2 of 2 lies inside shell 1 near (3, 3, 3)");
  EXPECT_EQ(solid_defect(joined(box({3, 3, 3}, {6, 6, 6}), box({0, 0, 0}, {10, 10, 10})), Shells::apart),
            "shell 1 of 2 lies inside shell 2 near (3, 3, 3)");
}

TEST(SolidCheck, AFoldedShellCrossesItself) {
  TriangleMesh folded = box({0, 0, 0}, {10, 10, 10});
  folded.vertices[7] = Vec3(6, 6, -4);  // the top corner pushed down through the bottom face
  ASSERT_TRUE(core::check_mesh(folded).ok());
  EXPECT_EQ(solid_defect(folded, Shells::apart).rfind("triangles cross near (", 0), 0u);
  // Beside an overlapping shell, on a cutter, the folded one is still named.
  const TriangleMesh table = joined(box({-20, 0, 0}, {-10, 10, 10}), folded);
  EXPECT_EQ(solid_defect(table, Shells::overlap).rfind("shell 2 of 2 crosses itself near (", 0), 0u)
      << solid_defect(table, Shells::overlap);
}

TEST(SolidCheck, ShellsMeetingInAVertexAreRefused) {
  TriangleMesh two = joined(box({0, 0, 0}, {10, 10, 10}), box({10, 10, 10}, {20, 20, 20}));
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
