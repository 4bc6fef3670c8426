#include "core/mesh/mesh_io.hpp"

#include <gtest/gtest.h>


#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <unistd.h>

#include "core/base/error.hpp"
#include "core/mesh/mesh_check.hpp"
#include "tests/core/mesh_shapes.hpp"

namespace bitsim::core {
namespace {

// The check of all the parts read, joined into one mesh and welded: a solid split into parts
// reads back closed only if every part's triangles came back.
MeshReport check_parts_together(const std::vector<NamedMesh>& parts) {
  TriangleMesh whole;
  for (const NamedMesh& part : parts) append(whole, part.mesh);
  return check_mesh(welded(whole));
}

namespace fs = std::filesystem;

// A fresh folder per test (tests may run in parallel processes), removed afterwards.
class MeshIo : public ::testing::Test {
protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("bitsim_mesh_io_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string file(const std::string& name) const { return (dir_ / name).string(); }

  std::string write_bytes(const std::string& name, const std::string& bytes) const {
    const std::string path = file(name);
    std::ofstream(path, std::ios::binary) << bytes;
    return path;
  }

  static std::string read_bytes(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  }

  fs::path dir_;
};

// The message of the InputError `read` throws, or a failure when it does not throw one.
template <class Read>
std::string input_error_of(Read read) {
  try {
    read();
  } catch (const InputError& e) {
    return e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "not an InputError: " << e.what();
    return {};
  }
  ADD_FAILURE() << "no error";
  return {};
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// Two parts with coordinates that are not short decimals, so precision loss would show.
std::vector<NamedMesh> sample_parts() {
  TriangleMesh ico = transformed(test::icosahedron(), Pose{axis_angle(Vec3(1, 2, 3).normalized(), 0.7), Vec3(10.1, -3.3, 7)});
  return {{"body", test::box_mesh({-1.25, 5, 2}, {0.75, 8, 6.5})}, {"gauge pad 1", ico}};
}

void expect_same_parts(const std::vector<NamedMesh>& expected, const std::vector<NamedMesh>& actual,
                       double volume_tolerance) {
  ASSERT_EQ(actual.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(actual[i].name, expected[i].name);
    EXPECT_EQ(actual[i].mesh.triangles.size(), expected[i].mesh.triangles.size());
    EXPECT_EQ(actual[i].mesh.vertices.size(), expected[i].mesh.vertices.size());
    const double v = signed_volume(expected[i].mesh);
    EXPECT_NEAR(signed_volume(actual[i].mesh), v, volume_tolerance * std::abs(v)) << expected[i].name;
    EXPECT_TRUE(check_mesh(actual[i].mesh).ok()) << check_mesh(actual[i].mesh).describe();
  }
}

TEST_F(MeshIo, AsciiStlRoundTripKeepsPartsNamesAndVolumes) {
  const auto parts = sample_parts();
  write_mesh_file(file("bit.stl"), parts);
  expect_same_parts(parts, read_mesh_file(file("bit.stl")), 1e-6);
  EXPECT_FALSE(fs::exists(file("bit.stl.partial")));
}

TEST_F(MeshIo, BinaryStlRoundTripMergesPartsIntoOneNamedAfterTheFile) {
  const auto parts = sample_parts();
  MeshWriteOptions options;
  options.binary_stl = true;
  write_mesh_file(file("Bit.Body.STL"), parts, options);
  EXPECT_EQ(fs::file_size(file("Bit.Body.STL")), 84u + 50u * 32u);
  const auto read = read_mesh_file(file("Bit.Body.STL"));
  ASSERT_EQ(read.size(), 1u);
  EXPECT_EQ(read[0].name, "Bit.Body");
  EXPECT_EQ(read[0].mesh.triangles.size(), 32u);
  EXPECT_EQ(read[0].mesh.vertices.size(), 20u);  // welded back from 96 soup corners
  const double volume = signed_volume(parts[0].mesh) + signed_volume(parts[1].mesh);
  EXPECT_NEAR(signed_volume(read[0].mesh), volume, 1e-5 * volume);
}

TEST_F(MeshIo, ObjRoundTripKeepsPartsNamesAndVolumes) {
  const auto parts = sample_parts();
  write_mesh_file(file("bit.obj"), parts);
  expect_same_parts(parts, read_mesh_file(file("bit.obj")), 1e-6);
}

TEST_F(MeshIo, PlyRoundTripKeepsPartsNamesAndVolumesInBothEncodings) {
  const auto parts = sample_parts();
  for (bool ascii : {false, true}) {
    MeshWriteOptions options;
    options.ascii_ply = ascii;
    const std::string path = file(ascii ? "ascii.ply" : "binary.ply");
    write_mesh_file(path, parts, options);
    EXPECT_EQ(read_bytes(path).rfind(ascii ? "ply\nformat ascii 1.0\n" : "ply\nformat binary_little_endian 1.0\n", 0), 0u);
    SCOPED_TRACE(path);
    expect_same_parts(parts, read_mesh_file(path), 1e-6);
  }
}

TEST_F(MeshIo, VtkRoundTripKeepsPartsNamesAndExactCoordinates) {
  auto parts = sample_parts();
  parts.push_back({"50% worn\tcutter", test::corner_tetrahedron()});  // blanks and '%' are encoded
  write_mesh_file(file("bit.vtk"), parts);
  const std::string bytes = read_bytes(file("bit.vtk"));
  EXPECT_EQ(bytes.rfind("# vtk DataFile Version 3.0\n", 0), 0u);
  EXPECT_TRUE(contains(bytes, "\nDATASET POLYDATA\n"));
  EXPECT_TRUE(contains(bytes, "\ngauge%20pad%201\n50%25%20worn%09cutter\n")) << bytes.substr(0, 200);
  EXPECT_TRUE(contains(bytes, "\nCELL_DATA 36\nSCALARS part int 1\nLOOKUP_TABLE default\n"));
  const auto read = read_mesh_file(file("bit.vtk"));
  expect_same_parts(parts, read, 0);
  for (std::size_t i = 0; i < parts.size(); ++i) {
    EXPECT_EQ(read[i].mesh.vertices, parts[i].mesh.vertices) << parts[i].name;
    EXPECT_EQ(read[i].mesh.triangles, parts[i].mesh.triangles) << parts[i].name;
  }
}

// The unit cube as VTK would hold it: two quads (bottom, top) and one triangle strip round the
// sides, after a vertex and a line cell that shift the cell numbering of the "part" array.
// `version5` writes the cells as OFFSETS / CONNECTIVITY (ParaView's default), else counted.
std::string vtk_cube(bool version5) {
  const std::vector<std::vector<int>> vertices = {{0}}, lines = {{0, 1}},
                                      polygons = {{0, 2, 3, 1}, {4, 5, 7, 6}},
                                      strips = {{4, 0, 5, 1, 7, 3, 6, 2, 4, 0}};
  auto section = [&](const char* keyword, const std::vector<std::vector<int>>& cells) {
    std::size_t size = 0;
    for (const auto& c : cells) size += c.size();
    std::string text = keyword;
    if (version5) {
      text += " " + std::to_string(cells.size() + 1) + " " + std::to_string(size) + "\nOFFSETS vtktypeint64\n0";
      std::size_t offset = 0;
      for (const auto& c : cells) text += " " + std::to_string(offset += c.size());
      text += "\nCONNECTIVITY vtktypeint64\n";
      for (const auto& c : cells)
        for (int i : c) text += std::to_string(i) + " ";
    } else {
      text += " " + std::to_string(cells.size()) + " " + std::to_string(size + cells.size()) + "\n";
      for (const auto& c : cells) {
        text += std::to_string(c.size());
        for (int i : c) text += " " + std::to_string(i);
        text += "\n";
      }
    }
    return text + "\n";
  };
  return std::string("# vtk DataFile Version ") + (version5 ? "5.1" : "3.0") + "\nvtk output\nascii\n"
         "DATASET POLYDATA\nFIELD FieldData 2\npart_names 1 1 string\nend%20caps\nTimeValue 1 1 double\n0\n"
         "POINTS 8 float\n0 0 0 1 0 0 0 1 0\n1 1 0 0 0 1 1 0 1\n0 1 1 1 1 1\n"
         "METADATA\nINFORMATION 0\n\n" +
         section("VERTICES", vertices) + section("LINES", lines) + section("POLYGONS", polygons) +
         section("TRIANGLE_STRIPS", strips) +
         "CELL_DATA 5\nSCALARS quality float\nLOOKUP_TABLE default\n1 1 1 1 1\n"
         "FIELD FieldData 2\nlabel 1 5 string\na\nb\nc\nd\ne\npart 1 5 int\n7 7 0 0 1\n"
         "point_data 8\nNORMALS Normals float\n0 0 1 0 0 1 0 0 1\n0 0 1 0 0 1 0 0 1\n0 0 1 0 0 1\n";
}

TEST_F(MeshIo, ReadsVtkPolygonsAndStripsSplitByThePartCellArrayInBothCellLayouts) {
  for (bool version5 : {true, false}) {
    SCOPED_TRACE(version5 ? "version 5" : "version 3");
    const auto read = read_mesh_file(write_bytes("cube.vtk", vtk_cube(version5)));
    ASSERT_EQ(read.size(), 2u);
    EXPECT_EQ(read[0].name, "end caps");  // part 0, named by part_names
    EXPECT_EQ(read[1].name, "part_1");    // part 1 has no name; part 7 has no triangles
    EXPECT_EQ(read[0].mesh.triangles.size(), 4u);
    EXPECT_EQ(read[1].mesh.triangles.size(), 8u);
    // Closed and outward only if the strip's alternate triangles were turned the VTK way.
    const MeshReport report = check_parts_together(read);
    EXPECT_TRUE(report.ok()) << report.describe();
    EXPECT_DOUBLE_EQ(report.volume_mm3, 1.0);
  }
}

TEST_F(MeshIo, VtkWithoutAPartArrayIsOneMeshNamedAfterTheFile) {
  const auto read = read_mesh_file(write_bytes(
      "tetra.vtk", "# vtk DataFile Version 2.0\ntetra\nASCII\nDATASET POLYDATA\nPOINTS 4 double\n"
                   "0 0 0\n1 0 0\n0 1 0\n0 0 1\nPOLYGONS 4 16\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n"));
  ASSERT_EQ(read.size(), 1u);
  EXPECT_EQ(read[0].name, "tetra");
  EXPECT_DOUBLE_EQ(signed_volume(read[0].mesh), 1.0 / 6.0);
}

TEST_F(MeshIo, WritingReplacesAnExistingFileAndNamesEmptyOrMultiLineNames) {
  write_bytes("parts.obj", "old content that is not OBJ\n");
  write_mesh_file(file("parts.obj"), {{"", test::unit_cube()}, {"line\none ", test::corner_tetrahedron()}});
  const auto read = read_mesh_file(file("parts.obj"));
  ASSERT_EQ(read.size(), 2u);
  EXPECT_EQ(read[0].name, "part_0");
  EXPECT_EQ(read[1].name, "line one");
}

TEST_F(MeshIo, ReadsAsciiStlWithTwoSolidsAndWeldsEach) {
  // Tetrahedron (0,0,0) (1,0,0) (0,1,0) (0,0,1), then the same scaled by 2; mixed line ends,
  // upper-case keywords and zero normals, as exporters write them.
  const std::string text =
      "solid cutter 1\r\n"
      " facet normal 0 0 -1\r\n  outer loop\r\n   vertex 0 0 0\r\n   vertex 0 1 0\r\n   vertex 1 0 0\r\n"
      "  endloop\r\n endfacet\r\n"
      " facet normal 0 -1 0\n  outer loop\n   vertex 0 0 0\n   vertex 1 0 0\n   vertex 0 0 1\n  endloop\n endfacet\n"
      " facet normal -1 0 0\n  outer loop\n   vertex 0 0 0\n   vertex 0 0 1\n   vertex 0 1 0\n  endloop\n endfacet\n"
      " facet normal 0 0 0\n  outer loop\n   vertex 1 0 0\n   vertex 0 1 0\n   vertex 0 0 1\n  endloop\n endfacet\n"
      "endsolid cutter 1\n"
      "SOLID gauge\n"
      "FACET NORMAL 0 0 -1\nOUTER LOOP\nVERTEX 0 0 0\nVERTEX 0 2 0\nVERTEX 2 0 0\nENDLOOP\nENDFACET\n"
      "facet normal 0 -1 0\nouter loop\nvertex 0 0 0\nvertex 2 0 0\nvertex 0 0 2\nendloop\nendfacet\n"
      "facet normal -1 0 0\nouter loop\nvertex 0 0 0\nvertex 0 0 2\nvertex 0 2 0\nendloop\nendfacet\n"
      "facet normal 0.57735 0.57735 0.57735\nouter loop\nvertex +2 0 0\nvertex 0 2.0 0\nvertex 0 0 2e0\nendloop\nendfacet\n"
      "ENDSOLID gauge";
  const auto read = read_mesh_file(write_bytes("two.stl", text));
  ASSERT_EQ(read.size(), 2u);
  EXPECT_EQ(read[0].name, "cutter 1");
  EXPECT_EQ(read[1].name, "gauge");
  for (const NamedMesh& part : read) {
    EXPECT_EQ(part.mesh.triangles.size(), 4u);
    EXPECT_EQ(part.mesh.vertices.size(), 4u);
    EXPECT_TRUE(check_mesh(part.mesh).ok()) << check_mesh(part.mesh).describe();
  }
  EXPECT_DOUBLE_EQ(signed_volume(read[0].mesh), 1.0 / 6.0);
  EXPECT_DOUBLE_EQ(signed_volume(read[1].mesh), 8.0 / 6.0);
}

// A binary STL built byte by byte here, whose 80-byte comment starts with "solid" as many CAD
// exporters write it: the size, not the first word, must decide.
std::string binary_stl_of(const TriangleMesh& mesh, const std::string& comment) {
  std::string bytes = comment;
  bytes.resize(80, '\0');
  auto put_u32 = [&](std::uint32_t v) {
    for (int i = 0; i < 4; ++i) bytes += static_cast<char>((v >> (8 * i)) & 0xff);
  };
  auto put_float = [&](float f) {
    std::uint32_t bits;
    std::memcpy(&bits, &f, 4);
    put_u32(bits);
  };
  put_u32(static_cast<std::uint32_t>(mesh.triangles.size()));
  for (const auto& t : mesh.triangles) {
    for (int k = 0; k < 3; ++k) put_float(0.0f);
    for (std::uint32_t c : t)
      for (int k = 0; k < 3; ++k) put_float(static_cast<float>(mesh.vertices[c][k]));
    bytes += std::string(2, '\0');
  }
  return bytes;
}

TEST_F(MeshIo, ReadsBinaryStlWhoseCommentStartsWithSolid) {
  const std::string path = write_bytes("tetra.stl", binary_stl_of(test::corner_tetrahedron(), "solid exported by CAD"));
  const auto read = read_mesh_file(path);
  ASSERT_EQ(read.size(), 1u);
  EXPECT_EQ(read[0].name, "tetra");
  EXPECT_EQ(read[0].mesh.triangles.size(), 4u);
  EXPECT_EQ(read[0].mesh.vertices.size(), 4u);
  EXPECT_DOUBLE_EQ(signed_volume(read[0].mesh), 1.0 / 6.0);
}

TEST_F(MeshIo, ReadsObjQuadsNegativeIndicesSlashFormsAndGroups) {
  // The unit cube as 6 quads; the top quad is in its own group, written with relative indices.
  const std::string text =
      "# unit cube\n"
      "mtllib cube.mtl\n"
      "o cube\n"
      "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\n"
      "v 0 0 1\nv 1 0 1\nv 0 1 1\nv 1 1 1 1.0\n"
      "vn 0 0 -1\nvt 0 0\n"
      "usemtl steel\ns off\n"
      "f 1/1/1 3/1/1 4/1/1 2/1/1\n"   // z = 0
      "f 1//1 2//1 6//1 5//1\n"       // y = 0
      "f 3 7 8 4\n"                   // y = 1
      "f 1/1 5/1 7/1 3/1\n"           // x = 0
      "f 2 4 8 6\n"                   // x = 1
      "g lid\n"
      "f -4 -3 -1 -2\n";              // z = 1
  const auto read = read_mesh_file(write_bytes("cube.obj", text));
  ASSERT_EQ(read.size(), 2u);
  EXPECT_EQ(read[0].name, "cube");
  EXPECT_EQ(read[1].name, "lid");
  EXPECT_EQ(read[0].mesh.triangles.size(), 10u);
  EXPECT_EQ(read[1].mesh.triangles.size(), 2u);
  EXPECT_EQ(read[1].mesh.vertices.size(), 4u);  // only the vertices the lid uses
  const MeshReport report = check_parts_together(read);
  EXPECT_TRUE(report.ok()) << report.describe();
  EXPECT_DOUBLE_EQ(report.volume_mm3, 1.0);
}

TEST_F(MeshIo, ReadsHandWrittenAsciiPlyWithPartsExtraPropertiesAndPolygons) {
  // A square pyramid: base 2 x 2 (one quad), apex 3 above; volume 4 * 3 / 3 = 4.
  const std::string header_start =
      "ply\nformat ascii 1.0\ncomment made by hand\n"
      "element vertex 5\nproperty float x\nproperty float y\nproperty double z\nproperty uchar red\n"
      "element face 5\nproperty list uchar int vertex_indices\nproperty int part\n"
      "element edge 1\nproperty int vertex1\nproperty int vertex2\n";
  const std::string body =
      "end_header\n"
      "-1 -1 0 255\n1 -1 0 255\n1 1 0 255\n-1 1 0 255\n0 0 3 0\n"
      "4 0 3 2 1 0\n3 0 1 4 1\n3 1 2 4 1\n3 2 3 4 1\n"
      "3 3 0 4\n1\n"  // one element may span lines
      "0 4\n";
  const auto split = read_mesh_file(
      write_bytes("pyramid.ply", header_start + "comment part 0 base plate\ncomment part 1 sides\n" + body));
  ASSERT_EQ(split.size(), 2u);
  EXPECT_EQ(split[0].name, "base plate");
  EXPECT_EQ(split[1].name, "sides");
  EXPECT_EQ(split[0].mesh.triangles.size(), 2u);
  EXPECT_EQ(split[1].mesh.triangles.size(), 4u);

  const auto whole = read_mesh_file(write_bytes("pyramid_whole.PLY", header_start + body));
  ASSERT_EQ(whole.size(), 1u);
  EXPECT_EQ(whole[0].name, "pyramid_whole");
  const MeshReport report = check_mesh(whole[0].mesh);
  EXPECT_TRUE(report.ok()) << report.describe();
  EXPECT_DOUBLE_EQ(report.volume_mm3, 4.0);
}

TEST_F(MeshIo, PlyElementsOfNoPropertyAreReadPastHoweverManyTheHeaderSays) {
  // Records of no property hold no value: 10^17 of them must not be visited one by one (the
  // fuzzer's time-out, in either encoding).
  const std::string vertices = "element vertex 4\nproperty float x\nproperty float y\nproperty float z\n";
  const std::string faces = "element face 4\nproperty list uchar int vertex_indices\n";
  const std::string empty = "element nothing 100000000000000000\n";
  const std::string ascii = "ply\nformat ascii 1.0\n" + vertices + empty + faces +
                            "end_header\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";
  const auto read = read_mesh_file(write_bytes("empty_element.ply", ascii));
  ASSERT_EQ(read.size(), 1u);
  EXPECT_EQ(read[0].mesh.triangles.size(), 4u);
  EXPECT_DOUBLE_EQ(check_mesh(read[0].mesh).volume_mm3, 1.0 / 6.0);
}

TEST_F(MeshIo, ReadsBigEndianBinaryPly) {
  std::string bytes =
      "ply\nformat binary_big_endian 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
      "property float z\nelement face 4\nproperty list uchar uint vertex_indices\nend_header\n";
  auto put_be = [&](std::uint32_t v) {
    for (int i = 3; i >= 0; --i) bytes += static_cast<char>((v >> (8 * i)) & 0xff);
  };
  const TriangleMesh tetra = test::corner_tetrahedron();
  for (const Vec3& v : tetra.vertices)
    for (int k = 0; k < 3; ++k) {
      const float f = static_cast<float>(v[k]);
      std::uint32_t bits;
      std::memcpy(&bits, &f, 4);
      put_be(bits);
    }
  for (const auto& t : tetra.triangles) {
    bytes += '\3';
    for (std::uint32_t c : t) put_be(c);
  }
  const auto read = read_mesh_file(write_bytes("be.ply", bytes));
  ASSERT_EQ(read.size(), 1u);
  EXPECT_EQ(read[0].mesh.triangles, tetra.triangles);
  EXPECT_DOUBLE_EQ(signed_volume(read[0].mesh), 1.0 / 6.0);
}

// ---- errors -------------------------------------------------------------------------------

TEST_F(MeshIo, MissingFileAndUnknownExtensionNameTheFile) {
  const std::string missing = file("nowhere.stl");
  const std::string message = input_error_of([&] { read_mesh_file(missing); });
  EXPECT_TRUE(contains(message, missing + ": cannot open mesh file")) << message;

  const std::string odd = write_bytes("part.step", "ISO-10303-21;\n");
  const std::string odd_message = input_error_of([&] { read_mesh_file(odd); });
  EXPECT_TRUE(contains(odd_message, odd + ": unknown mesh format '.step'")) << odd_message;

  const std::string folder = input_error_of([&] { read_mesh_file(dir_.string() + "/"); });
  EXPECT_TRUE(contains(folder, dir_.string())) << folder;
}

TEST_F(MeshIo, EmptyFilesAreReportedInEveryFormat) {
  for (const char* name : {"empty.stl", "empty.obj", "empty.ply", "empty.vtk"}) {
    const std::string path = write_bytes(name, "");
    const std::string message = input_error_of([&] { read_mesh_file(path); });
    EXPECT_EQ(message, path + ": empty file");
  }
  const std::string comments = write_bytes("comments.obj", "# nothing here\n\n");
  EXPECT_EQ(input_error_of([&] { read_mesh_file(comments); }), comments + ": no triangles in the file");
}

TEST_F(MeshIo, TruncatedBinaryStlStatesBothSizes) {
  std::string bytes = binary_stl_of(test::unit_cube(), "cube");
  bytes.resize(bytes.size() - 10);
  const std::string path = write_bytes("cube.stl", bytes);
  EXPECT_EQ(input_error_of([&] { read_mesh_file(path); }),
            path + ": truncated binary STL: its header declares 12 triangles (684 bytes) but the file has 674 bytes");
}

TEST_F(MeshIo, ObjErrorsGiveFileLineAndCause) {
  const std::string base = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
  struct Case {
    std::string text, expected;
  };
  const std::vector<Case> cases = {
      {base + "f 1 2 9\n", ":4: face index 9 out of range (3 vertices)"},
      {base + "f 1 2 -4\n", ":4: face index -4 out of range (3 vertices defined so far)"},
      {base + "f 1 0 2\n", ":4: face index 0 (OBJ indices start at 1)"},
      {base + "f 1 2\n", ":4: face with 2 vertices, needs at least 3"},
      {base + "f 1 2 x/1\n", ":4: bad face index 'x/1'"},
      {"v 0 nan 0\n", ":1: non-finite vertex coordinate"},
      {"v 0 1e999 0\n", ":1: bad number '1e999' in vertex"},
      {"v 0 1\n", ":1: vertex needs 3 coordinates"},
      {base + "\nhello world\n", ":5: unknown statement 'hello'"},
  };
  for (const Case& c : cases) {
    const std::string path = write_bytes("bad.obj", c.text);
    EXPECT_EQ(input_error_of([&] { read_mesh_file(path); }), path + c.expected);
  }
}

TEST_F(MeshIo, AsciiStlErrorsGiveFileLineAndCause) {
  const std::string facet = "facet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\n";
  struct Case {
    std::string text, expected;
  };
  const std::vector<Case> cases = {
      {"solid a\n" + facet, ":8: file ends inside solid 'a' begun at line 1 (no 'endsolid')"},
      {"solid a\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nendloop\n", ":6: facet with 2 vertices, expected 3"},
      {"solid a\nfacet normal 0 0 1\nouter loop\nvertex 0 0 q\n", ":4: bad number 'q'"},
      {"solid a\nfacet normal 0 0 1\nouter loop\nvertex 0 0 nan\n", ":4: non-finite vertex coordinate"},
      {"solid a\n" + facet + "endsolid a\ngarbage\n", ":10: expected 'solid', found 'garbage'"},
      {"solid a\nfacet normal 0 0 1\ninner loop\n", ":3: expected 'outer loop', found 'inner'"},
  };
  for (const Case& c : cases) {
    const std::string path = write_bytes("bad.stl", c.text);
    EXPECT_EQ(input_error_of([&] { read_mesh_file(path); }), path + c.expected);
  }
}

TEST_F(MeshIo, PlyErrorsGiveFileLineAndCause) {
  const std::string header =
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
      "element face 1\nproperty list uchar int vertex_indices\nend_header\n";
  struct Case {
    std::string text, expected;
  };
  const std::vector<Case> cases = {
      {header + "0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n", ":13: face 0: vertex index 7 out of range (3 vertices)"},
      {header + "0 0 0\n1 0 0\n0 1 0\n3 0 1\n", ":13: face 0: file ends before all 1 face entries are read"},
      {header + "0 0 0\n1 nan 0\n", ":11: vertex 1: non-finite coordinate"},
      {header + "0 0 0\n1 zero 0\n", ":11: vertex 1: bad number 'zero'"},
      {"ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nend_header\n", ": no 'element face' in the header (a point cloud has no triangles)"},
      {"ply\nformat ascii 1.0\nelement vertex 0\nproperty float x\nelement face 0\nproperty list uchar int vertex_indices\nend_header\n",
       ": vertex element needs the properties x, y and z"},
      {"ply\nformat xml 1.0\n", ":2: unknown PLY format 'xml' (expected ascii, binary_little_endian or binary_big_endian)"},
      {"ply\nformat ascii 1.0\nelement vertex 3\n", ": header has no 'end_header' line"},
      {"PK\3\4 zipped\n", ":1: not a PLY file: the first line is not 'ply'"},
  };
  for (const Case& c : cases) {
    const std::string path = write_bytes("bad.ply", c.text);
    EXPECT_EQ(input_error_of([&] { read_mesh_file(path); }), path + c.expected);
  }
}

TEST_F(MeshIo, VtkErrorsGiveFileLineAndCause) {
  const std::string head = "# vtk DataFile Version 3.0\ntitle\nASCII\nDATASET POLYDATA\n";
  const std::string points = "POINTS 3 double\n0 0 0\n1 0 0\n0 1 0\n";
  struct Case {
    std::string text, expected;
  };
  const std::vector<Case> cases = {
      {head + points + "POLYGONS 1 4\n3 0 1 9\n", ":10: point index 9 out of range (3 points)"},
      {head + "POLYGONS 1 4\n3 0 1 5\n" + points, ":6: point index 5 out of range (3 points)"},
      {head + "POLYGONS 1 4\n3 0 1 2\n", ": the file has polygons but no POINTS"},
      {head + points + "POLYGONS 1 3\n2 0 1\n", ":10: POLYGONS cell 0 has 2 points, needs at least 3"},
      {head + points + "POLYGONS 1 5\n3 0 1 2\n", ":9: POLYGONS declares 5 values, its cells hold 4"},
      {head + points + "POLYGONS 2 8\n3 0 1 2\n3 0\n", ":11: file ends where POLYGONS point index is expected"},
      {head + points + "POLYGONS 2 4\nOFFSETS vtktypeint64\n0 3\nCONNECTIVITY vtktypeint64\n0 1 2 0\n",
       ":11: the last offset is 3, expected 4"},
      {head + "POINTS 3 double\n0 0 0\n1 x 0\n", ":7: bad number 'x' in point 1"},
      {head + "POINTS 3 double\n0 0 0\n1 inf 0\n0 1 0\n", ":7: point 1 has a non-finite coordinate"},
      {head + points + "POLYGONS 1 4\n3 0 1 2\nCELL_DATA 2\nSCALARS part int 1\n0 1\n",
       ":11: CELL_DATA 2 for 1 cells"},
      {head + points + "POLYGONS 1 4\n3 0 1 2\nCELL_DATA 1\nSCALARS part float\n0.5\n",
       ":13: 'part' of cell 0 is not a whole number in range"},
      {head + points + "SCALARS part int 1\n0\n", ":9: 'SCALARS' before POINT_DATA or CELL_DATA"},
      {head + points + "POLYHEDRA 1 4\n", ":9: unknown keyword 'POLYHEDRA'"},
      {"# vtk DataFile Version 3.0\ntitle\nBINARY\nDATASET POLYDATA\n", ":3: binary VTK files are not supported (only ASCII)"},
      {"# vtk DataFile Version 3.0\ntitle\nASCII\nDATASET UNSTRUCTURED_GRID\n",
       ":4: dataset type 'UNSTRUCTURED_GRID' is not supported (only POLYDATA)"},
      {"solid not a vtk file\n", ":1: not a legacy VTK file: the first line is not '# vtk DataFile Version ...'"},
      {head + points, ": no triangles in the file"},
  };
  for (const Case& c : cases) {
    const std::string path = write_bytes("bad.vtk", c.text);
    EXPECT_EQ(input_error_of([&] { read_mesh_file(path); }), path + c.expected) << c.text;
  }
}

// bitsim's own .vtp: parts, names and exact coordinates, and its cell arrays in the parts' order.
TEST_F(MeshIo, VtpRoundTripKeepsPartsNamesCoordinatesAndCellArrays) {
  auto parts = sample_parts();
  parts.push_back({"50% worn\tcutter", test::corner_tetrahedron()});
  std::size_t triangles = 0;
  for (const NamedMesh& p : parts) triangles += p.mesh.triangles.size();
  CellArray share{"share", {}};
  for (std::size_t t = 0; t < triangles; ++t) share.values.push_back(0.1 * static_cast<double>(t) + 1e-17);
  write_vtp_file(file("bit.vtp"), parts, {share});
  const VtpContents read = read_vtp_file(file("bit.vtp"));
  ASSERT_EQ(read.parts.size(), parts.size());
  for (std::size_t i = 0; i < parts.size(); ++i) {
    EXPECT_EQ(read.parts[i].name, parts[i].name) << i;
    EXPECT_EQ(read.parts[i].mesh.vertices, parts[i].mesh.vertices) << parts[i].name;
    EXPECT_EQ(read.parts[i].mesh.triangles, parts[i].mesh.triangles) << parts[i].name;
  }
  ASSERT_EQ(read.cell_arrays.size(), 1u);
  EXPECT_EQ(read.cell_arrays[0].name, "share");
  EXPECT_EQ(read.cell_arrays[0].values, share.values);
  EXPECT_THROW(write_vtp_file(file("short.vtp"), parts, {{"short", {1.0}}}), RunError);
}

TEST_F(MeshIo, VtpErrorsNameTheFileAndLine) {
  const std::string head = "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\">\n<PolyData>\n";
  const std::string points = "<Points>\n<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n"
                             "0 0 0\n1 0 0\n0 1 0\n</DataArray>\n</Points>\n";
  const auto polys = [](const std::string& connectivity, const std::string& offsets) {
    return "<Polys>\n<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n" + connectivity +
           "\n</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n" + offsets +
           "\n</DataArray>\n</Polys>\n";
  };
  const std::string piece = "<Piece NumberOfPoints=\"3\" NumberOfPolys=\"1\">\n";
  const std::string tail = "</Piece>\n</PolyData>\n</VTKFile>\n";
  struct Case {
    std::string text, expected;
  };
  const std::vector<Case> cases = {
      {"<VTKFile type=\"UnstructuredGrid\">\n</VTKFile>\n", ": not VTK XML PolyData (no <VTKFile type=\"PolyData\">)"},
      {head + "<Piece NumberOfPoints=\"x\" NumberOfPolys=\"1\">\n" + points + polys("0 1 2", "3") + tail,
       ":4: NumberOfPoints 'x' is not a count"},
      {head + piece + points + polys("0 1 2", "4") + tail, ":12: polygon 0 is not a triangle; bitsim's .vtp hold triangles"},
      {head + piece + points + polys("0 1 3", "3") + tail, ":12: point index 3 is not an index below 3"},
      {head + piece + points + polys("0 1", "3") + tail, ":12: connectivity holds 2 indices for 1 triangles"},
      {head + piece + "<Points>\n<DataArray format=\"binary\">\nAAAA\n</DataArray>\n</Points>\n" + polys("0 1 2", "3") +
           tail, ":6: Points: format 'binary'; bitsim reads ASCII .vtp only"},
      {head + piece + "<Points>\n<DataArray format=\"ascii\">\n0 0 0 1 0 nan 0 1 0\n</DataArray>\n</Points>\n" +
           polys("0 1 2", "3") + tail, ":6: Points: 'nan' is not a finite number"},
      {head + piece + points + polys("0 1 2", "3") +
           "<CellData>\n<DataArray Name=\"share\" format=\"ascii\">\n1 2\n</DataArray>\n</CellData>\n" + tail,
       ":21: cell array share holds 2 values for 1 triangles"},
      {head + piece + points + tail, ": no <Polys> where a .vtp has one"},
      {head + piece + "<Points>\n<DataArray>\n0 0 0\n</Points>\n" + tail, ":6: <DataArray> has no </DataArray>"},
  };
  for (const Case& c : cases) {
    const std::string path = write_bytes("bad.vtp", c.text);
    EXPECT_EQ(input_error_of([&] { read_vtp_file(path); }), path + c.expected) << c.text;
  }
}

// Every strict prefix of a binary file is an error, never a crash or a silently short mesh.
TEST_F(MeshIo, EveryTruncationOfABinaryFileIsAnInputError) {
  const std::vector<NamedMesh> parts = {{"tetra", test::corner_tetrahedron()}};
  MeshWriteOptions binary_stl;
  binary_stl.binary_stl = true;
  write_mesh_file(file("whole.stl"), parts, binary_stl);
  write_mesh_file(file("whole.ply"), parts);
  for (const char* name : {"whole.stl", "whole.ply"}) {
    const std::string bytes = read_bytes(file(name));
    const std::string extension = fs::path(name).extension().string();
    for (std::size_t size = 0; size < bytes.size(); ++size) {
      const std::string path = write_bytes("cut" + extension, bytes.substr(0, size));
      const std::string message = input_error_of([&] { read_mesh_file(path); });
      ASSERT_EQ(message.rfind(path + ":", 0), 0u) << size << " bytes: " << message;
    }
  }
}

TEST_F(MeshIo, GarbageBytesAreInputErrorsInEveryFormat) {
  std::uint32_t state = 12345;  // a fixed linear congruential sequence: the same bytes every run
  for (int trial = 0; trial < 20; ++trial) {
    std::string bytes(static_cast<std::size_t>(trial) * 37 + 1, '\0');
    for (char& c : bytes) {
      state = state * 1664525u + 1013904223u;
      c = static_cast<char>(state >> 24);
    }
    for (const char* name : {"junk.stl", "junk.obj", "junk.ply", "junk.vtk"}) {
      const std::string path = write_bytes(name, bytes);
      const std::string message = input_error_of([&] { read_mesh_file(path); });
      EXPECT_EQ(message.rfind(path + ":", 0), 0u) << message;
    }
  }
  const std::string text = write_bytes("text.stl", "this is not a mesh at all\n");
  EXPECT_TRUE(contains(input_error_of([&] { read_mesh_file(text); }), text + ": not an STL file"));
}

TEST_F(MeshIo, UnwritableOrUnknownOutputIsReportedAndLeavesNothing) {
  const std::string in_missing_folder = file("no/such/folder/bit.stl");
  try {
    write_mesh_file(in_missing_folder, sample_parts());
    FAIL() << "wrote into a missing folder";
  } catch (const RunError& e) {
    EXPECT_TRUE(contains(e.what(), in_missing_folder + ": cannot create")) << e.what();
  }
  const std::string odd = file("bit.step");
  const std::string message = input_error_of([&] { write_mesh_file(odd, sample_parts()); });
  EXPECT_TRUE(contains(message, odd + ": unknown mesh format")) << message;
  EXPECT_TRUE(fs::is_empty(dir_));
}

}  // namespace
}  // namespace bitsim::core
