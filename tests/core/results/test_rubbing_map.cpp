// The rubbing map on a hand-built run: time in contact and friction work facet by facet against
// their closed forms, and bit_rubbing.vtp / .ply read back.
#include "core/results/rubbing_map.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "core/base/error.hpp"
#include "core/base/units.hpp"
#include "tests/core/fake_rotary.hpp"
#include "tests/core/box_bits.hpp"
#include "tests/core/test_support.hpp"

namespace bitsim::core {
namespace {

// The pad turns about -z at 60 rpm (and descends, which its underside does not feel as sliding).
const test::FakeRotary turning;
const double spin = turning.spin;

// Part 0 a cutter (no map), part 1 a gauge pad [50, 55] x [-5, 5] x [10, 40].
Bit pad_bit() {
  return test::box_bit({{{44, 0, 0}, {0, 1, 0}, {40, -2, -4}, {48, 2, 4}}}, {{{50, -5, 10}, {55, 5, 40}}}, 110);
}

// The two triangles of the pad's underside (z = 10, facing -z).
std::vector<std::uint32_t> under_facets(const TriangleMesh& mesh) {
  std::vector<std::uint32_t> out;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
    if (triangle_normal(mesh, t).normalized().z() < -0.999) out.push_back(static_cast<std::uint32_t>(t));
  return out;
}

constexpr double dt = 0.125;
constexpr double friction_N = 6;
constexpr float area_a = 10, area_b = 20;  // mm^2 of the two facets in the rock
// Where on each facet its area in the rock lies (B): at two radii, neither the facet's centroid.
const std::array<float, 3> centre_a{51, 1, 10}, centre_b{54, -4, 10};

// 2 warm-up steps, then 4 measured: the pad's underside rubs on measured steps 3 and 5 with both
// facets, on step 4 with the first only, in the warm-up (step 0), and on step 2, which the engine
// did not record.
struct PadRun {
  Case run_case{Config{}, pad_bit(), std::make_unique<test::FakeRotary>()};
  std::vector<std::uint32_t> under = under_facets(run_case.bit().parts[1].mesh);
  RunResult run;

  PadRun() {
    for (std::size_t i = 0; i < 6; ++i) {
      StepResult s;
      s.index = i;
      s.t0_s = i * dt;
      s.t1_s = (i + 1) * dt;
      s.measured = i >= 2;
      s.interactions.recorded = i != 2;
      s.pose = run_case.motion().pose(s.t1_s);
      s.interactions.parts.resize(2);
      s.forces.resize(2);
      ContactRecord& pad = s.interactions.parts[1].contact;
      if (i == 0 || i == 2 || i == 3 || i == 5) pad.facets = {{under[0], area_a, centre_a}, {under[1], area_b, centre_b}};
      if (i == 4) pad.facets = {{under[0], area_a, centre_a}};
      for (const FacetContact& f : pad.facets) pad.area_mm2 += f.area_mm2;
      if (pad.area_mm2 > 0) s.forces[1].tangential_N = friction_N;
      run.steps.push_back(std::move(s));
    }
  }
};

TEST(RubbingMap, TimeInContactAndFrictionWorkFacetByFacet) {
  const PadRun r;
  ASSERT_EQ(r.under.size(), 2u);
  const RubbingMap map = rubbing_map(r.run_case, r.run);
  EXPECT_DOUBLE_EQ(map.measured_s, 3 * dt);  // steps 3, 4, 5: step 2 was not recorded
  EXPECT_TRUE(map.contact_s[0].empty());     // a cutting part has no map
  const TriangleMesh& mesh = r.run_case.bit().parts[1].mesh;
  ASSERT_EQ(map.contact_s[1].size(), mesh.triangles.size());
  EXPECT_DOUBLE_EQ(map.contact_s[1][r.under[0]], 3 * dt);
  EXPECT_DOUBLE_EQ(map.contact_s[1][r.under[1]], 2 * dt);
  EXPECT_DOUBLE_EQ(map.contact_share_pct(1, r.under[0]), 100);
  EXPECT_NEAR(map.contact_share_pct(1, r.under[1]), 200.0 / 3, 1e-12);
  // On the underside (normal -z) the bit's point at c slides at w |c_xy| once its descent along
  // the normal is taken out, whatever the step's angle; each facet takes its share of the
  // friction by area, at the speed of where its area in the rock lies.
  const auto work = [&](const std::array<float, 3>& c, double share, int steps) {
    return steps * friction_N * share * spin * std::hypot(double(c[0]), double(c[1])) * dt / 1000;
  };
  const double both = area_a + area_b;
  EXPECT_NEAR(map.work_J[1][r.under[0]], work(centre_a, area_a / both, 2) + work(centre_a, 1, 1), 1e-12);
  EXPECT_NEAR(map.work_J[1][r.under[1]], work(centre_b, area_b / both, 2), 1e-12);
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    if (t == r.under[0] || t == r.under[1]) continue;
    EXPECT_EQ(map.contact_s[1][t], 0) << t;
  }
}

TEST(RubbingMap, AFacetNotOfThePartIsARunError) {
  PadRun r;
  r.run.steps[3].interactions.parts[1].contact.facets = {{12, 1.0f, {}}};
  EXPECT_THROW(rubbing_map(r.run_case, r.run), RunError);
}

TEST(RubbingMap, ColourScaleRunsFromItsFirstStopToItsLast) {
  const std::vector<ColourStop>& scale = rubbing_colour_scale();
  EXPECT_EQ(rubbing_colour(0), never_in_contact_rgb);
  EXPECT_EQ(rubbing_colour(1e-9), scale.front().rgb);
  EXPECT_EQ(rubbing_colour(100), scale.back().rgb);
  EXPECT_EQ(rubbing_colour(scale[2].share_pct), scale[2].rgb);
  const Rgb between = rubbing_colour(0.5 * (scale[1].share_pct + scale[2].share_pct));
  for (int k = 0; k < 3; ++k)
    EXPECT_NEAR(between[k], 0.5 * (scale[1].rgb[k] + scale[2].rgb[k]), 0.5 + 1e-9) << k;
}

TEST(RubbingMap, FilesReadBackWithTheirArraysAndColours) {
  const PadRun r;
  const RubbingMap map = rubbing_map(r.run_case, r.run);
  test::TempDir dir;
  write_rubbing_files(dir.path().string(), r.run_case.bit(), map);
  const VtpContents vtp = read_vtp_file((dir.path() / rubbing_vtp_name).string());
  ASSERT_EQ(vtp.parts.size(), 2u);
  EXPECT_EQ(vtp.parts[1].name, "gauge_1");
  EXPECT_EQ(vtp.parts[1].mesh.vertices, r.run_case.bit().parts[1].mesh.vertices);
  EXPECT_EQ(vtp.parts[1].mesh.triangles, r.run_case.bit().parts[1].mesh.triangles);
  const std::vector<CellArray> expected = rubbing_cell_arrays(r.run_case.bit(), map);
  ASSERT_EQ(vtp.cell_arrays.size(), expected.size());
  for (std::size_t a = 0; a < expected.size(); ++a) {
    EXPECT_EQ(vtp.cell_arrays[a].name, expected[a].name);
    EXPECT_EQ(vtp.cell_arrays[a].values, expected[a].values) << expected[a].name;
  }
  const std::size_t table_triangles = r.run_case.bit().parts[0].mesh.triangles.size();
  EXPECT_EQ(vtp.cell_arrays[2].values[table_triangles + r.under[0]], 100);  // contact_share_pct

  std::ifstream ply(dir.path() / rubbing_ply_name, std::ios::binary);
  std::stringstream bytes;
  bytes << ply.rdbuf();
  EXPECT_NE(bytes.str().find("property uchar red\nproperty uchar green\nproperty uchar blue\nend_header\n"),
            std::string::npos);
  const std::vector<NamedMesh> read = read_mesh_file((dir.path() / rubbing_ply_name).string());
  ASSERT_EQ(read.size(), 2u);
  EXPECT_EQ(read[1].mesh.triangles.size(), r.run_case.bit().parts[1].mesh.triangles.size());
}

}  // namespace
}  // namespace bitsim::core
