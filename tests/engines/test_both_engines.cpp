// Both engines, behind the one engine interface, against the closed forms of
// docs/validation.md, and against each other: the voxel engine within 2 % of the exact
// one on the same case. Small cases (coarse voxels, coarse steps for the exact engine) so the
// suite stays fast; bench/ has the fine ones.
#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/bit/bit_source.hpp"
#include "core/physics/closed_forms.hpp"
#include "core/config/config.hpp"
#include "core/run/case.hpp"
#include "core/run/simulation.hpp"
#include "core/base/units.hpp"
#include "engines/engine_factory.hpp"

namespace bitsim {
namespace {

// One engine and the settings that keep its runs small, with what it is held to.
struct EngineCase {
  std::string name;
  std::vector<std::string> settings;  ///< config overrides for this engine's runs
  double section_tolerance;           ///< straight cut against the circle's section, relative
  double helix_tolerance;             ///< single cutter against the annulus, relative
  double penetration_tolerance_mm;    ///< gauge offset against its penetration
};

void PrintTo(const EngineCase& e, std::ostream* out) { *out << e.name; }

std::unique_ptr<core::Engine> make_engine(const std::string& name, const core::Config& config) {
  return engines::make_engine(*engines::engine_kind(name), config);
}

struct Simulated {
  core::Config config;
  core::Bit bit;
  core::RunResult result;
  double measured_volume = 0, measured_time = 0;
};

Simulated simulate(const std::string& engine_name, std::vector<std::string> overrides,
                   const std::vector<std::string>& settings) {
  overrides.insert(overrides.end(), settings.begin(), settings.end());
  Simulated r;
  r.config = core::resolve_config(nlohmann::json::object(), "test", overrides);
  r.bit = core::load_bit(r.config.bit);
  const std::unique_ptr<core::Engine> engine = make_engine(engine_name, r.config);
  r.result = core::run_simulation(core::Case(r.config, r.bit, core::make_motion(r.config.motion, r.bit)), *engine);
  for (const auto& s : r.result.steps) {
    if (!s.measured) continue;
    r.measured_time += s.t1_s - s.t0_s;
    for (const auto& i : s.interactions.parts) r.measured_volume += i.cut.removed_volume_mm3;
  }
  return r;
}

class BothEngines : public testing::TestWithParam<EngineCase> {};

// Straight cut of a flat-faced cylinder, 2 mm deep: the section of every fully engaged step
// against the circular segment's (the exact engine's table is a 72-gon: 0.40 % less).
TEST_P(BothEngines, StraightCutSection) {
  const EngineCase& e = GetParam();
  const Simulated r = simulate(e.name,
                         {"bit.template=single-cutter", "bit.cutter.chamfer=0", "bit.cutter.back_rake=0",
                          "motion.type=linear", "motion.depth=2", "motion.length=20", "rock.initial=flat",
                          "run.step_mm=0.5"},
                         e.settings);
  double most = 0;
  for (const auto& s : r.result.steps) most = std::max(most, s.interactions.parts[0].cut.removed_volume_mm3);
  double sum = 0;
  int engaged = 0;
  for (const auto& s : r.result.steps) {
    const core::CutRecord& cut = s.interactions.parts[0].cut;
    if (cut.removed_volume_mm3 < 0.97 * most) continue;
    sum += cut.section_mm2;
    ++engaged;
  }
  ASSERT_GT(engaged, 10);
  const double expected = core::straight_cut_section(8.0, 2.0, 0.0);
  std::printf("%s: section %.4f, circle %.4f (%.3f %%)\n", e.name.c_str(), sum / engaged, expected,
              100 * (sum / engaged / expected - 1));
  EXPECT_NEAR(sum / engaged, expected, e.section_tolerance * expected);
}

// Single-cutter helix: a measured revolution removes pi (r_max^2 - r_min^2) p, less the threads
// a lone cutter leaves on its groove's walls (about 0.5 % here; tests/brep counts them).
TEST_P(BothEngines, SingleCutterHelixConservesVolume) {
  const EngineCase& e = GetParam();
  const Simulated r = simulate(e.name, {"bit.template=single-cutter"}, e.settings);
  const core::Cutter& c = r.bit.cutters.at(0);
  const double p = std::get<core::HelixOptions>(r.config.motion).rop_mm_s * 2 * core::pi / std::get<core::HelixOptions>(r.config.motion).rotation_rate_rad_s;
  const double revolutions = r.measured_time * std::get<core::HelixOptions>(r.config.motion).rotation_rate_rad_s / (2 * core::pi);
  const double annulus = core::pi * (c.reach_max_mm * c.reach_max_mm - c.reach_min_mm * c.reach_min_mm);
  const double expected = annulus * p * revolutions;
  std::printf("%s: %.1f mm3, annulus %.1f (%.3f %%)\n", e.name.c_str(), r.measured_volume, expected,
              100 * (r.measured_volume / expected - 1));
  EXPECT_NEAR(r.measured_volume, expected, e.helix_tolerance * expected);
}

// A bit displaced by e in its own steady hole (radius R_h = the gauge radius R_g): the gauge
// pad facing the displacement, relieved to R_p = R_g - relief, penetrates the wall by
// R_p + e - R_h = e - relief. The voxel engine reads
// it to half a voxel; the exact engine's hole is a polygon whose sides lie inside the circle
// by up to brep.tolerance, which the pad presses into as well.
TEST_P(BothEngines, GaugeOffsetPenetration) {
  const EngineCase& e = GetParam();
  std::vector<std::string> overrides{"motion.rop=0"};
  overrides.insert(overrides.end(), e.settings.begin(), e.settings.end());
  const core::Config config = core::resolve_config(nlohmann::json::object(), "test", overrides);
  const core::Bit bit = core::load_bit(config.bit);
  const auto motion = core::make_motion(config.motion, bit);
  const std::unique_ptr<core::Engine> engine = make_engine(e.name, config);
  engine->start(bit, config.rock, *motion, core::run_reach(bit, *motion, 0.1));
  // Toward the middle of gauge pad 1, which trails blade 1 (azimuth 0) by its angular width.
  const double azimuth = 0.5 * 15 * core::deg;
  const double relief_mm = config.bit.design.gauge.relief_mm;
  for (double offset_mm : {0.6, 1.2}) {
    core::StepSpan span;
    span.t0_s = 0;
    span.t1_s = 1e-3;
    span.times_s = {0, 1e-3};
    span.measured = true;
    core::Pose offset;
    offset.translation = core::Vec3(offset_mm * std::cos(azimuth), offset_mm * std::sin(azimuth), 0);
    span.poses = {offset, offset};
    const core::StepInteractions out = engine->advance(span);
    double deepest = 0;
    std::string pad;
    for (std::size_t p = 0; p < bit.parts.size(); ++p)
      if (bit.parts[p].role == core::PartRole::gauge && out.parts[p].contact.max_penetration_mm > deepest) {
        deepest = out.parts[p].contact.max_penetration_mm;
        pad = bit.parts[p].name;
      }
    std::printf("%s, offset %.2f mm: %s penetrates %.4f mm\n", e.name.c_str(), offset_mm, pad.c_str(), deepest);
    EXPECT_EQ(pad, "gauge_1");
    EXPECT_NEAR(deepest, offset_mm - relief_mm, e.penetration_tolerance_mm);
    // Where on the pad: its facets in the rock, ascending, summing to the contact's area. The
    // pad's outer face (facing the displacement) lies wholly in the rock: each of its facets
    // with its whole area. The rest is the band of the faces that meet it, no wider than the
    // penetration: at most the outer face's perimeter times the deepest point.
    std::size_t p = 0;
    while (bit.parts[p].name != "gauge_1") ++p;
    const core::ContactRecord& contact = out.parts[p].contact;
    const core::TriangleMesh& mesh = bit.parts[p].mesh;
    const core::Vec3 toward(std::cos(azimuth), std::sin(azimuth), 0);
    const auto is_outer = [&](std::size_t t) { return core::triangle_normal(mesh, t).normalized().dot(toward) > 0.5; };
    const auto area_of = [&](std::size_t t) { return 0.5 * core::triangle_normal(mesh, t).norm(); };
    std::map<std::pair<std::uint32_t, std::uint32_t>, int> outer_edges;  // how many outer facets hold each
    double outer_area = 0;
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
      if (!is_outer(t)) continue;
      outer_area += area_of(t);
      for (int k = 0; k < 3; ++k) {
        const std::uint32_t a = mesh.triangles[t][k], b = mesh.triangles[t][(k + 1) % 3];
        ++outer_edges[{std::min(a, b), std::max(a, b)}];
      }
    }
    double perimeter = 0;
    for (const auto& [edge, count] : outer_edges)
      if (count == 1) perimeter += (mesh.vertices[edge.first] - mesh.vertices[edge.second]).norm();
    double sum = 0, outer = 0;
    for (std::size_t i = 0; i < contact.facets.size(); ++i) {
      const core::FacetContact& f = contact.facets[i];
      ASSERT_LT(f.facet, mesh.triangles.size());
      if (i > 0) {
        EXPECT_LT(contact.facets[i - 1].facet, f.facet);
      }
      EXPECT_LE(f.area_mm2, area_of(f.facet) * (1 + 1e-6));
      // The centre of its area in the rock lies on it (in its plane, within its corners' box).
      const core::Vec3 centre(f.centre_b[0], f.centre_b[1], f.centre_b[2]);
      const auto& tri = mesh.triangles[f.facet];
      const core::Vec3 n = core::triangle_normal(mesh, f.facet).normalized();
      EXPECT_NEAR(n.dot(centre - mesh.vertices[tri[0]]), 0, 1e-3);
      core::Box corners;
      for (const std::uint32_t v : tri) corners.extend(mesh.vertices[v]);
      for (int k = 0; k < 3; ++k) {
        EXPECT_GE(centre[k], corners.min[k] - 1e-3);
        EXPECT_LE(centre[k], corners.max[k] + 1e-3);
      }
      sum += f.area_mm2;
      if (is_outer(f.facet)) outer += f.area_mm2;
    }
    EXPECT_NEAR(sum, contact.area_mm2, 1e-5 * contact.area_mm2);
    EXPECT_NEAR(outer, outer_area, 1e-3 * outer_area);
    EXPECT_LE(sum - outer, perimeter * (deepest + e.penetration_tolerance_mm));
    std::printf("  outer face %.1f of %.1f mm2 in the rock, %.1f mm2 on the faces that meet it (perimeter %.1f mm)\n",
                outer, outer_area, sum - outer, perimeter);
  }
}

// A rotating bent motor starts from the hole its housing and rotor sweep: over its first step
// no gauge pad presses into the wall beyond what the engine resolves (from the hole about the
// bit's own axis they cut 10 mm into it every string revolution), and the cutters cut.
TEST_P(BothEngines, AMotorStartsInTheHoleItDrills) {
  const EngineCase& e = GetParam();
  const Simulated r = simulate(e.name, {"motion.type=motor", "run.warmup_revolutions=0", "run.revolutions=0.01"},
                               e.settings);
  const core::StepInteractions& first = r.result.steps.front().interactions;
  double deepest = 0;
  for (std::size_t p = 0; p < r.bit.parts.size(); ++p)
    if (r.bit.parts[p].role == core::PartRole::gauge)
      deepest = std::max(deepest, first.parts[p].contact.max_penetration_mm);
  std::printf("%s: %.1f mm3 cut in the first step, gauge pads %.4f mm into the wall at most\n", e.name.c_str(),
              r.measured_volume, deepest);
  EXPECT_LT(deepest, e.penetration_tolerance_mm);
  EXPECT_GT(r.measured_volume, 0);
}

INSTANTIATE_TEST_SUITE_P(Engines, BothEngines,
                         testing::Values(EngineCase{"voxel", {"voxel.size=0.25", "run.step_deg=3"}, 0.05, 0.02, 0.125},
                                         EngineCase{"brep", {"brep.tolerance=0.05", "run.step_deg=6"}, 0.005, 0.01,
                                                    0.05}),
                         [](const testing::TestParamInfo<EngineCase>& info) { return info.param.name; });

// A warm-up that only carves its rock (voxel.warmup=remove, the default) leaves the measured run
// as a measured warm-up does, to the bit; its own steps are not recorded. Case #2's substrate
// rubs all along, so the contact measures it skips are real ones.
TEST(VoxelEngine, AWarmUpThatOnlyCarvesLeavesTheMeasuredRunAsItWas) {
  const std::vector<std::string> coarse{"voxel.size=1", "run.step_deg=6", "run.warmup_revolutions=0.5",
                                        "run.revolutions=0.5"};
  const auto run = [&](const char* warmup) {
    std::vector<std::string> overrides = coarse;
    overrides.push_back(std::string("voxel.warmup=") + warmup);
    const core::Config config =
        core::load_config(std::string(BITSIM_SOURCE_DIR) + "/examples/case2-substrate-rubbing.json", overrides);
    const core::Case c(config);
    return core::run_simulation(c, *make_engine("voxel", config));
  };
  const core::RunResult carved = run("remove"), measured = run("measure");
  ASSERT_EQ(carved.steps.size(), measured.steps.size());
  std::size_t warmup = 0, touching = 0;
  for (std::size_t k = 0; k < carved.steps.size(); ++k) {
    const core::StepResult &a = carved.steps[k], &b = measured.steps[k];
    EXPECT_TRUE(b.interactions.recorded);
    if (!a.measured) {
      EXPECT_FALSE(a.interactions.recorded) << k;
      ++warmup;
      continue;
    }
    for (std::size_t p = 0; p < a.interactions.parts.size(); ++p) {
      const core::Interaction &x = a.interactions.parts[p], &y = b.interactions.parts[p];
      EXPECT_EQ(x.cut.removed_volume_mm3, y.cut.removed_volume_mm3) << k << " " << p;
      EXPECT_EQ(x.cut.depth_mm, y.cut.depth_mm) << k << " " << p;
      EXPECT_EQ(x.contact.area_mm2, y.contact.area_mm2) << k << " " << p;
      EXPECT_EQ(x.contact.overlap_volume_mm3, y.contact.overlap_volume_mm3) << k << " " << p;
      touching += y.contact.area_mm2 > 0;
    }
    EXPECT_EQ(a.loads.wob_N, b.loads.wob_N) << k;
  }
  EXPECT_GT(warmup, 0u);
  EXPECT_GT(touching, 0u);
}

// The same case on both: the voxel engine's removed volume within 2 % of the exact engine's
// (the accuracy the screening is held to), step by step summed over the measured revolution.
TEST(BothEngines, TheVoxelEngineIsWithinTwoPercentOfTheExactOne) {
  const std::vector<std::string> single{"bit.template=single-cutter", "run.step_deg=6"};
  const Simulated exact = simulate("brep", single, {"brep.tolerance=0.05"});
  const Simulated voxels = simulate("voxel", single, {"voxel.size=0.25"});
  std::printf("voxel %.1f mm3, brep %.1f (%.3f %%)\n", voxels.measured_volume, exact.measured_volume,
              100 * (voxels.measured_volume / exact.measured_volume - 1));
  EXPECT_NEAR(voxels.measured_volume, exact.measured_volume, 0.02 * exact.measured_volume);

  // And step by step, on what the forces are made of: the direction of the normal force (the
  // chip's rock normal square to the cutting velocity; the exact engine takes the normal from
  // the rock surface the chip was cut from, the voxel engine from the one it leaves, which
  // differ along the velocity by the table's rake). The exact engine's chips of the measured
  // revolution are cut from rock its earlier sweeps left, and their steps' ends from cuts
  // before them: both have to be told from the sweep's own faces. Its depth of cut is the
  // helix's pitch, the groove's bottom a revolution's advance below the last pass's, measured
  // along the normals of the groove's facets, which lean by up to half the table polygon's
  // angle (its sagitta is brep.tolerance); the voxel engine's, read ahead of the table in the
  // interpolated rock, to within a quarter of a voxel.
  const auto outward = [](const core::CutRecord& cut) {
    const core::Vec3 v = cut.velocity_mm_s.normalized();
    return (cut.rock_normal - cut.rock_normal.dot(v) * v).normalized();
  };
  const double pitch = std::get<core::HelixOptions>(exact.config.motion).rop_mm_s * 2 * core::pi / std::get<core::HelixOptions>(exact.config.motion).rotation_rate_rad_s;
  const double half_facet =
      std::acos(1 - exact.config.brep.tolerance_mm / (0.5 * exact.bit.cutters[0].design.diameter_mm));
  int compared = 0;
  double most_degrees = 0, most_depth = 0, most_voxel_depth = 0;
  for (std::size_t k = 0; k < exact.result.steps.size(); ++k) {
    if (!exact.result.steps[k].measured) continue;
    const core::CutRecord& b = exact.result.steps[k].interactions.parts[0].cut;
    const core::CutRecord& v = voxels.result.steps[k].interactions.parts[0].cut;
    ASSERT_GT(b.removed_volume_mm3, 0) << "step " << k;
    const double degrees = std::acos(std::min(1.0, outward(b).dot(outward(v)))) / core::deg;
    EXPECT_LT(degrees, 2.0) << "step " << k;
    EXPECT_NEAR(b.depth_mm, pitch, pitch * (1 / std::cos(half_facet) - 1)) << "step " << k;
    EXPECT_NEAR(v.depth_mm, pitch, 0.25 * voxels.config.voxel.size_mm) << "step " << k;
    most_degrees = std::max(most_degrees, degrees);
    most_depth = std::max(most_depth, std::abs(b.depth_mm / pitch - 1));
    most_voxel_depth = std::max(most_voxel_depth, std::abs(v.depth_mm / pitch - 1));
    ++compared;
  }
  std::printf("normal force directions within %.2f deg; depth within %.3f %% (exact), %.3f %% (voxel) of the pitch, %.4f mm\n",
              most_degrees, 100 * most_depth, 100 * most_voxel_depth, pitch);
  EXPECT_EQ(compared, 60);
}

// The shallow-cone bit on its bent motor, at the robustness bench's coarse steps: at step 109 a
// cone cutter's sweep up to the step's end met its chip's surface edge to edge, and the cut
// left a surface that was not a 2-manifold. Cut again with that sweep grown a little more, the
// run goes through, removing what the voxel engine removes.
TEST(ExactEngine, AChipCutThatLeavesNoManifoldIsCutAgain) {
  const std::vector<std::string> motor{"bit.template=pdc-8.75in-7blade-shallow-cone", "motion.type=motor",
                                       "motion.rop=25 m/h", "motion.string_rpm=40", "motion.motor_rpm=160",
                                       "motion.bend_angle=1 deg", "motion.bend_distance=300 mm", "run.step_deg=6",
                                       "run.warmup_revolutions=1", "run.revolutions=1"};
  const Simulated exact = simulate("brep", motor, {"brep.tolerance=0.05"});
  const Simulated voxels = simulate("voxel", motor, {"voxel.size=0.5"});
  ASSERT_GT(exact.result.steps.size(), 109u);
  std::printf("voxel %.1f mm3, brep %.1f (%.3f %%)\n", voxels.measured_volume, exact.measured_volume,
              100 * (voxels.measured_volume / exact.measured_volume - 1));
  EXPECT_NEAR(voxels.measured_volume, exact.measured_volume, 0.01 * exact.measured_volume);
}

}  // namespace
}  // namespace bitsim
