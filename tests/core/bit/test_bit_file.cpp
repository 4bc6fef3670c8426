// Tests for core/bit/bit_file.hpp: a generated bit written as a bit file and its meshes and read
// back is the same bit (parts, roles, blades, cutter placements, the tables taken as the
// cylinders they are), and a broken bit file is refused naming the file and the entry.
#include "core/bit/bit_file.hpp"

#include <cmath>
#include <fstream>

#include <gtest/gtest.h>

#include "core/base/error.hpp"
#include "core/base/units.hpp"
#include "core/bit/bit_generator.hpp"
#include "core/bit/bit_templates.hpp"
#include "core/bit/cutter_orientation.hpp"
#include "core/mesh/mesh_io.hpp"
#include "tests/core/test_support.hpp"

namespace bitsim::core {
namespace {

std::string exported(const Bit& bit, const test::TempDir& dir) {
  std::vector<NamedMesh> parts;
  for (const Part& p : bit.parts) parts.push_back({p.name, p.mesh});
  const std::string mesh = (dir.path() / "bit.obj").string(), file = (dir.path() / "bit.json").string();
  write_mesh_file(mesh, parts);
  write_bit_file(file, bit, mesh);
  return file;
}

TEST(BitFile, AGeneratedBitReadsBackAsItself) {
  const test::TempDir dir;
  const Bit bit = generate_bit(template_design("pdc-8.5in-6blade"));
  const Bit read = read_bit_file(exported(bit, dir));
  EXPECT_DOUBLE_EQ(read.diameter_mm, bit.diameter_mm);
  EXPECT_EQ(read.blade_count, bit.blade_count);
  ASSERT_EQ(read.parts.size(), bit.parts.size());
  for (std::size_t p = 0; p < bit.parts.size(); ++p) {
    EXPECT_EQ(read.parts[p].name, bit.parts[p].name);
    EXPECT_EQ(read.parts[p].role, bit.parts[p].role);
    EXPECT_EQ(read.parts[p].blade, bit.parts[p].blade);
    EXPECT_EQ(read.parts[p].cutter, bit.parts[p].cutter);
    EXPECT_EQ(read.parts[p].mesh.triangles.size(), bit.parts[p].mesh.triangles.size());
  }
  ASSERT_EQ(read.cutters.size(), bit.cutters.size());
  for (std::size_t c = 0; c < bit.cutters.size(); ++c) {
    const Cutter &a = read.cutters[c], &b = bit.cutters[c];
    EXPECT_NEAR((a.face_centre - b.face_centre).norm(), 0, 1e-9);
    EXPECT_NEAR((a.axis - b.axis).norm(), 0, 1e-9);
    EXPECT_NEAR(a.radius_mm, b.radius_mm, 1e-9);
    EXPECT_NEAR(a.design.back_rake_rad, b.design.back_rake_rad, 1e-9) << c;
    EXPECT_NEAR(a.profile_angle_rad, b.profile_angle_rad, 1e-9) << c;
    EXPECT_NEAR(a.reach_max_mm, b.reach_max_mm, 1e-6);
    // Taken as the chamfered cylinder it is, to its faceting.
    EXPECT_TRUE(a.cylindrical) << c << ": " << a.shape_note;
    EXPECT_NEAR(a.design.diameter_mm, b.design.diameter_mm, 5e-3);
    EXPECT_NEAR(a.design.chamfer_size_mm, b.design.chamfer_size_mm, 5e-3);
  }
  EXPECT_NEAR(read.reach_radius_mm(), bit.reach_radius_mm(), 1e-9);
}

TEST(BitFile, AnImportedCutterHasTheRakesAndExposureItWasBuiltWith) {
  const test::TempDir dir;
  BitDesign design = template_design("pdc-8.5in-6blade");
  CutterEdit e;
  e.key = "bit.cutters.0";
  e.id = 14;
  e.side_rake_rad = 8 * deg;
  e.back_rake_rad = 28 * deg;
  e.exposure_mm = 2.75;
  e.diameter_mm = 13;
  design.cutter_edits = {e};
  const Bit bit = generate_bit(design);
  const Bit read = read_bit_file(exported(bit, dir));
  for (std::size_t c = 0; c < bit.cutters.size(); ++c) {
    const Cutter &a = read.cutters[c], &b = bit.cutters[c];
    EXPECT_NEAR(a.design.back_rake_rad, b.design.back_rake_rad, 1e-9) << c;
    EXPECT_NEAR(a.design.side_rake_rad, b.design.side_rake_rad, 1e-9) << c;
    EXPECT_EQ(a.row, b.row) << c;
    // Read off the blade, to its sampling (NaN, failing, were none read).
    EXPECT_NEAR(a.design.exposure_mm, b.design.exposure_mm, 0.05) << c;
  }
  EXPECT_NEAR(read.cutters[13].design.side_rake_rad, 8 * deg, 1e-9);
  EXPECT_NEAR(read.cutters[13].design.exposure_mm, 2.75, 0.05);
}

// A cutter given 5 deg more back rake by turning its table and substrate about a point of its
// blade 15 mm behind its face centre, its face centre and axis turned with them: read back with
// the back rake it was given and no side rake.
TEST(BitFile, ACutterTurnedAboutAnyPointReadsBackItsNewBackRake) {
  const test::TempDir dir;
  Bit bit = generate_bit(template_design("pdc-8.5in-6blade"));
  Cutter& c = bit.cutters[13];
  const Vec3 cutting(std::sin(c.angular_position_rad), -std::cos(c.angular_position_rad), 0.0);
  const Vec3 normal = profile_normal_at(c.face_centre, c.profile_angle_rad);
  const Eigen::AngleAxisd turn(5 * deg, cutting.cross(normal).normalized());
  const Vec3 pivot = c.face_centre - 15 * cutting;
  for (Part& part : bit.parts)
    if (part.cutter == 13)
      for (Vec3& v : part.mesh.vertices) v = pivot + turn * (v - pivot);
  c.face_centre = pivot + turn * (c.face_centre - pivot);
  c.axis = turn * c.axis;
  const Bit read = read_bit_file(exported(bit, dir));
  const Cutter& a = read.cutters[13];
  EXPECT_TRUE(a.cylindrical) << a.shape_note;
  // The face centre also moves 15 (1 - cos 5 deg) mm round the bit axis, and its cutting
  // direction, which the rakes are measured from, turns with it.
  const double moved_rad = 15 * (1 - std::cos(5 * deg)) / c.radius_mm;
  EXPECT_NEAR(a.design.back_rake_rad, 25 * deg, moved_rad);
  EXPECT_NEAR(a.design.side_rake_rad, 0, 1.01 * moved_rad);
  EXPECT_NEAR(a.profile_angle_rad, c.profile_angle_rad, 1e-12);
}

// A table that is no cylinder (cutter 14's, stretched 30 % across its axis about its face
// centre) reads back about the face centre given; the same file with the face centre 40 mm off
// the table is refused, naming it, not read with the wrong radius.
TEST(BitFile, AFaceCentreOffItsTableIsRefused) {
  const test::TempDir dir;
  Bit bit = generate_bit(template_design("pdc-8.5in-6blade"));
  Cutter& c = bit.cutters[13];
  const Vec3 across = c.axis.unitOrthogonal();
  for (Part& part : bit.parts)
    if (part.cutter == 13 && removes_rock(part.role))
      for (Vec3& v : part.mesh.vertices) v += 0.3 * (v - c.face_centre).dot(across) * across;
  const Bit read = read_bit_file(exported(bit, dir));
  EXPECT_FALSE(read.cutters[13].cylindrical);
  EXPECT_NEAR(read.cutters[13].radius_mm, c.radius_mm, 1e-9);
  c.face_centre += 40 * across;
  try {
    read_bit_file(exported(bit, dir));
    ADD_FAILURE() << "a face centre 40 mm off its table was accepted";
  } catch (const InputError& e) {
    // 40 mm off the face centre is some 30 mm off the stretched table's nearest point.
    EXPECT_NE(std::string(e.what()).find(".face_centre: lies 29.6"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("from the table's mesh"), std::string::npos) << e.what();
  }
}

TEST(BitFile, ABrokenFileIsRefusedNamingTheFileAndTheEntry) {
  const test::TempDir dir;
  const std::string path = (dir.path() / "broken.json").string();
  const auto error_of = [&](const std::string& text) {
    std::ofstream(path) << text;
    try {
      read_bit_file(path);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(error_of(R"({"diameter": 100, "parts": [{"name": "p", "role": "wing", "mesh": "p.stl"}]})"),
            path + ": parts[0].role: unknown role 'wing' (known: cutter, substrate, blade, gauge, body)");
  EXPECT_EQ(error_of(R"({"diameter": -1, "parts": []})"), path + ": diameter: must be > 0");
  EXPECT_NE(error_of(R"({"diameter": 100, "parts": [{"name": "p", "role": "body", "mesh": "missing.stl"}]})")
                .find("missing.stl"),
            std::string::npos);
  EXPECT_EQ(error_of("{ not json").rfind(path + ":1:4: invalid JSON", 0), 0u) << error_of("{ not json");
}

}  // namespace
}  // namespace bitsim::core
