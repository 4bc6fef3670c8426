// The voxel engine against the closed forms of docs/validation.md, on coarse voxels so
// the suite stays fast; bench/ shows the convergence to the targets at fine voxels.
#include "voxel/voxel_engine.hpp"

#include <cmath>
#include <functional>

#include <gtest/gtest.h>

#include "core/bit/bit_source.hpp"
#include "core/physics/closed_forms.hpp"
#include "core/config/config.hpp"
#include "core/base/error.hpp"
#include "core/run/simulation.hpp"
#include "core/mesh/mesh_check.hpp"
#include "core/base/units.hpp"
#include "tests/voxel/box_tables.hpp"

namespace bitsim::voxel {
namespace {

using core::pi;

struct SimulatedCase {
  core::Config config;
  core::Bit bit;
  std::unique_ptr<core::Motion> motion;
  core::RunResult result;
  double measured_volume = 0;
  double measured_time = 0;
};

// The case the overrides make, its bit first changed by `edit` when given.
SimulatedCase simulate(const std::vector<std::string>& overrides,
                       const std::function<void(core::Bit&)>& edit = nullptr) {
  SimulatedCase r;
  r.config = core::resolve_config(nlohmann::json::object(), "test", overrides);
  r.bit = core::load_bit(r.config.bit);
  if (edit) edit(r.bit);
  r.motion = core::make_motion(r.config.motion, r.bit);
  VoxelEngine engine(r.config.voxel);
  const core::Case in(r.config, r.bit, core::make_motion(r.config.motion, r.bit));
  r.result = core::run_simulation(in, engine);
  for (const auto& s : r.result.steps) {
    if (!s.measured) continue;
    r.measured_time += s.t1_s - s.t0_s;
    for (const auto& i : s.interactions.parts) r.measured_volume += i.cut.removed_volume_mm3;
  }
  return r;
}

// Mean section of the fully engaged steps of a linear pass.
double engaged_section(const SimulatedCase& r) {
  double sum = 0;
  int n = 0;
  const double v_max = [&] {
    double m = 0;
    for (const auto& s : r.result.steps) m = std::max(m, s.interactions.parts[0].cut.removed_volume_mm3);
    return m;
  }();
  for (const auto& s : r.result.steps) {
    const auto& cut = s.interactions.parts[0].cut;
    if (cut.removed_volume_mm3 < 0.97 * v_max) continue;
    sum += cut.section_mm2;
    ++n;
  }
  return n ? sum / n : 0;
}

TEST(VoxelEngine, StraightCutSection) {
  for (const auto& [rake, depth] : std::vector<std::pair<double, double>>{{0, 2}, {20, 2}, {20, 1}}) {
    const SimulatedCase r = simulate({"bit.template=single-cutter", "bit.cutter.chamfer=0",
                            "bit.cutter.back_rake=" + std::to_string(rake), "motion.type=linear",
                            "motion.depth=" + std::to_string(depth), "motion.length=20", "rock.initial=flat",
                            "voxel.size=0.2", "run.step_mm=0.5"});
    const double expected = core::straight_cut_section(8.0, depth, rake * core::deg);
    const double got = engaged_section(r);
    std::printf("rake %g depth %g: section %.4f expected %.4f (%.2f %%)\n", rake, depth, got, expected,
                100 * (got / expected - 1));
    EXPECT_NEAR(got, expected, 0.05 * expected);
  }
}

// Tables that are general meshes (tests/voxel/box_tables.hpp): a square slab, convex, at two
// back rakes, and a ridged one, two overlapping convex pieces whose common rock counts once.
TEST(VoxelEngine, StraightCutSectionOfASquareTable) {
  for (const auto& [rake, depth] : std::vector<std::pair<double, double>>{{0, 2}, {20, 1}}) {
    const SimulatedCase r = simulate(
        {"bit.template=single-cutter", "bit.cutter.back_rake=" + std::to_string(rake), "motion.type=linear",
         "motion.depth=" + std::to_string(depth), "motion.length=20", "rock.initial=flat", "voxel.size=0.2",
         "run.step_mm=0.5"},
        [](core::Bit& bit) { test::set_table(bit, test::square_table()); });
    const double expected = test::square_table_section(depth);
    const double got = engaged_section(r);
    std::printf("square table, rake %g depth %g: section %.4f expected %.4f (%.2f %%)\n", rake, depth, got,
                expected, 100 * (got / expected - 1));
    EXPECT_NEAR(got, expected, 0.02 * expected);
  }
}

TEST(VoxelEngine, StraightCutSectionOfATableMadeOfTwoConvexPieces) {
  const SimulatedCase r = simulate({"bit.template=single-cutter", "bit.cutter.back_rake=0", "motion.type=linear",
                                    "motion.depth=2", "motion.length=20", "rock.initial=flat", "voxel.size=0.2",
                                    "run.step_mm=0.5"},
                                   [](core::Bit& bit) { test::set_table(bit, test::ridged_table()); });
  const double expected = test::ridged_table_section(2);
  const double got = engaged_section(r);
  std::printf("ridged table: section %.4f expected %.4f (%.2f %%)\n", got, expected, 100 * (got / expected - 1));
  EXPECT_NEAR(got, expected, 0.02 * expected);
  // The chip's centroid is the section's, below the rock top: (16 x 1 at 0.5 + 4 x 1 at 1.5) / 20
  // = 0.7 mm deep, the 4 mm2 both pieces sweep counted once (counted twice: 0.667).
  double depth = 0;
  int n = 0;
  const double full_step = 0.97 * got * 0.5;  // a fully engaged step's volume (steps of 0.5 mm)
  for (const auto& s : r.result.steps) {
    const auto& cut = s.interactions.parts[0].cut;
    if (cut.removed_volume_mm3 < full_step) continue;
    depth -= cut.centroid.z();
    ++n;
  }
  ASSERT_GT(n, 0);
  std::printf("ridged table: chip centroid %.4f mm deep, expected 0.7\n", depth / n);
  EXPECT_NEAR(depth / n, 0.7, 0.01);
}

// The same ridge only standing on the square, face to face, or reaching 0.1 mm into it: the
// union taken as the least of the pieces' distances would leave the rock along their common
// part uncounted (face to face: -2 % of the section, measured): refused, saying why.
TEST(VoxelEngine, TablePiecesThatMeetTooShallowlyAreRefused) {
  const core::Config config = core::resolve_config(nlohmann::json::object(), "test",
                                                   {"bit.template=single-cutter", "motion.type=linear"});
  for (const auto& [ridge_bottom, message] : {std::pair<double, const char*>{8, "its convex shells 1 and 2 abut"},
                                              {7.9, "its convex shells 1 and 2 overlap only 0.1 mm deep"}}) {
    core::Bit bit = core::load_bit(config.bit);
    test::set_table(bit, {{{-8, -8, -2.5}, {8, 8, 0}}, {{-2, ridge_bottom, -2.5}, {2, 9, 0}}});
    const auto motion = core::make_motion(config.motion, bit);
    VoxelEngine engine(config.voxel);
    try {
      engine.start(bit, config.rock, *motion, core::run_reach(bit, *motion, 1.0));
      ADD_FAILURE() << "pieces meeting at " << ridge_bottom << " were swept";
    } catch (const core::InputError& e) {
      EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
    }
  }
}

// The generator's own table mesh (72 facets) swept as a convex mesh removes what the analytic
// cylinder removes, but for the faceting (the inscribed polygon has 0.13 % less area).
TEST(VoxelEngine, AFacetedTableSweptAsAMeshRemovesWhatTheCylinderDoes) {
  const std::vector<std::string> overrides = {"bit.template=single-cutter", "voxel.size=0.4", "run.step_deg=3"};
  const SimulatedCase cylinder = simulate(overrides);
  const SimulatedCase mesh = simulate(overrides, [](core::Bit& bit) {
    core::Part& part = bit.parts.at(bit.cutter_part(0));
    part.convex_pieces = {part.mesh};
    bit.cutters.at(0).cylindrical = false;
  });
  std::printf("single cutter: %.1f mm3 as a mesh, %.1f as a cylinder (%.3f %%)\n", mesh.measured_volume,
              cylinder.measured_volume, 100 * (mesh.measured_volume / cylinder.measured_volume - 1));
  EXPECT_NEAR(mesh.measured_volume, cylinder.measured_volume, 0.003 * cylinder.measured_volume);
}

TEST(VoxelEngine, SingleCutterHelixConservesVolume) {
  const SimulatedCase r = simulate({"bit.template=single-cutter", "voxel.size=0.4", "run.step_deg=3"});
  const auto& c = r.bit.cutters[0];
  const double p = std::get<core::HelixOptions>(r.config.motion).rop_mm_s * 2 * pi / std::get<core::HelixOptions>(r.config.motion).rotation_rate_rad_s;
  const double revs = r.measured_time * std::get<core::HelixOptions>(r.config.motion).rotation_rate_rad_s / (2 * pi);
  const double expected = pi * (c.reach_max_mm * c.reach_max_mm - c.reach_min_mm * c.reach_min_mm) * p * revs;
  std::printf("single cutter: %.1f mm3 expected %.1f (%.2f %%)\n", r.measured_volume, expected,
              100 * (r.measured_volume / expected - 1));
  EXPECT_NEAR(r.measured_volume, expected, 0.02 * expected);
}

// Steady helix of the default bit: rock removed per revolution = pi R^2 ROP / RPM, R the reach
// radius (conservation of volume). Coarse voxels and steps keep it quick; bench/ has 0.25 mm.
TEST(VoxelEngine, SteadyHelixConservesVolume) {
  const SimulatedCase r = simulate({"voxel.size=1.0", "run.step_deg=6"});
  const double R = r.bit.reach_radius_mm();
  const double p = std::get<core::HelixOptions>(r.config.motion).rop_mm_s * 2 * pi / std::get<core::HelixOptions>(r.config.motion).rotation_rate_rad_s;
  const double expected = pi * R * R * p;
  std::printf("steady helix: %.1f mm3 per rev, expected %.1f (%.2f %%)\n", r.measured_volume, expected,
              100 * (r.measured_volume / expected - 1));
  EXPECT_NEAR(r.measured_volume, expected, 0.02 * expected);
}

TEST(VoxelEngine, AWarmUpThatOnlyCarvesLeavesTheSameRockAsOneMeasured) {
  // voxel.warmup=remove carves the warm-up's rock without measuring its chips: the measured
  // revolution that follows is the same to the last bit as after a measured warm-up.
  const std::vector<std::string> base = {"voxel.size=1.0", "run.step_deg=6", "run.warmup_revolutions=0.5",
                                         "run.revolutions=0.5"};
  std::vector<std::string> measured = base, removed = base;
  measured.push_back("voxel.warmup=measure");
  removed.push_back("voxel.warmup=remove");
  const SimulatedCase a = simulate(measured), b = simulate(removed);
  ASSERT_EQ(a.result.steps.size(), b.result.steps.size());
  int compared = 0;
  for (std::size_t k = 0; k < a.result.steps.size(); ++k) {
    const core::StepResult& s = a.result.steps[k];
    EXPECT_EQ(s.interactions.recorded, true);
    if (!s.measured) {
      EXPECT_FALSE(b.result.steps[k].interactions.recorded);
      continue;
    }
    for (std::size_t p = 0; p < s.interactions.parts.size(); ++p) {
      const core::Interaction& x = s.interactions.parts[p];
      const core::Interaction& y = b.result.steps[k].interactions.parts[p];
      EXPECT_EQ(x.cut.removed_volume_mm3, y.cut.removed_volume_mm3) << "step " << k << " part " << p;
      EXPECT_EQ(x.cut.depth_mm, y.cut.depth_mm) << "step " << k << " part " << p;
      EXPECT_EQ(x.contact.overlap_volume_mm3, y.contact.overlap_volume_mm3) << "step " << k << " part " << p;
      compared += x.cut.removed_volume_mm3 > 0;
    }
  }
  EXPECT_GT(compared, 100);
  EXPECT_GT(a.measured_volume, 0);
}

// The sweep removes no rock where the cutter never goes: after a single-cutter helix on flat
// rock, the surface below z = 0 lies inside the annulus the cutter reaches.
TEST(VoxelEngine, RemovesNothingBeyondTheCuttersReach) {
  const core::Config config = core::resolve_config(
      nlohmann::json::object(), "test",
      {"bit.template=single-cutter", "rock.initial=flat", "voxel.size=0.4", "run.step_deg=4", "run.warmup_revolutions=0"});
  const core::Bit bit = core::load_bit(config.bit);
  const auto motion = core::make_motion(config.motion, bit);
  VoxelEngine engine(config.voxel);
  const core::Case in(config, bit, core::make_motion(config.motion, bit));
  core::run_simulation(in, engine);
  const core::TriangleMesh hole = engine.rock_surface();
  const core::MeshReport report = core::check_mesh(hole);
  EXPECT_TRUE(report.ok()) << report.describe();
  const double h = config.voxel.size_mm;
  const auto& c = bit.cutters[0];
  // One revolution cuts p = 2.78 mm deep; the rock block's own bottom lies deeper than 5 mm.
  int below = 0, outside = 0;
  for (const core::Vec3& v : hole.vertices) {
    const double r = std::hypot(v.x(), v.y());
    if (v.z() > -h || v.z() < -4 || r > c.reach_max_mm + 2.5) continue;  // the top, the block's bottom and sides
    ++below;
    if (r < c.reach_min_mm - 2 * h || r > c.reach_max_mm + 2 * h) ++outside;
  }
  EXPECT_GT(below, 1000);  // the groove is there
  EXPECT_EQ(outside, 0) << "surface vertices below the rock top outside the annulus the cutter reaches";
}

// Carvings of one step are computed against the same rock: a second cutter in the very place
// of the first removes nothing more, and gets no credit for what the first removed.
TEST(VoxelEngine, OverlappingSweepsCountRockOnce) {
  const std::vector<std::string> overrides = {"bit.template=single-cutter", "rock.initial=flat", "voxel.size=0.5",
                                              "run.step_deg=6", "run.warmup_revolutions=0"};
  const core::Config config = core::resolve_config(nlohmann::json::object(), "test", overrides);
  const core::Bit single = core::load_bit(config.bit);
  core::Bit twin = single;
  const int part = twin.cutter_part(0);
  core::Part copy = twin.parts.at(part);
  copy.name += "_twin";
  copy.cutter = static_cast<int>(twin.cutters.size());
  twin.cutters.push_back(twin.cutters.at(0));
  twin.cutters.back().id = static_cast<int>(twin.cutters.size());
  twin.parts.push_back(copy);

  const auto motion = core::make_motion(config.motion, single);
  const auto run = [&](const core::Bit& bit) {
    VoxelEngine engine(config.voxel);
    const core::Case in(config, bit, core::make_motion(config.motion, bit));
    return core::run_simulation(in, engine);
  };
  const core::RunResult one = run(single), two = run(twin);
  double volume_one = 0, volume_first = 0, volume_twin = 0;
  for (const auto& s : one.steps) volume_one += s.interactions.parts[part].cut.removed_volume_mm3;
  for (const auto& s : two.steps) {
    volume_first += s.interactions.parts[part].cut.removed_volume_mm3;
    volume_twin += s.interactions.parts.back().cut.removed_volume_mm3;
  }
  ASSERT_GT(volume_one, 1000);
  EXPECT_NEAR(volume_first, volume_one, 1e-9 * volume_one);
  EXPECT_NEAR(volume_twin, 0, 1e-9 * volume_one);
}

}  // namespace
}  // namespace bitsim::voxel
