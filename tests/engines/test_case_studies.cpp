// The paper's three case studies (docs/validation.md, "Case studies"), each on its examples/
// files at coarse voxels and steps, checked against what the paper reports:
// 1. a bent motor's eccentric bit loads its cone cutters cyclically, much less on a shallow cone;
// 2. one cutter's substrate rubs the rock, and a per-cutter edit of that cutter ends the rubbing
//    while it still cuts;
// 3. blade tops start to rub at a depth of cut per revolution near the exposure, more with ROP.
#include <algorithm>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/bit/bit_source.hpp"
#include "core/config/config.hpp"
#include "core/mesh/radial_bottom.hpp"
#include "core/results/results.hpp"
#include "core/run/case.hpp"
#include "core/run/simulation.hpp"
#include "engines/engine_factory.hpp"

namespace bitsim {
namespace {

using Json = nlohmann::ordered_json;

std::string example(const std::string& name) { return std::string(BITSIM_SOURCE_DIR) + "/examples/" + name; }

// summary.json of `config_file` (empty: the default case) run on the voxel engine.
Json summary_of(const std::string& config_file, std::vector<std::string> overrides) {
  core::Case c(core::load_config(config_file, overrides));
  const auto engine = engines::make_engine(engines::EngineKind::voxel, c.config());
  const core::RunResult run = core::run_simulation(c, *engine);
  return core::summary_json(c, run, core::RunTiming{});
}

// The cutters on the profile's cone line: its steepest profile angle.
std::vector<Json> cone_cutters(const Json& summary) {
  double cone = 0;
  for (const Json& c : summary["cutters"]) cone = std::min(cone, c["profile_angle_deg"].get<double>());
  std::vector<Json> out;
  for (const Json& c : summary["cutters"])
    if (c["profile_angle_deg"].get<double>() < cone + 1e-9) out.push_back(c);
  return out;
}

double mean_of(const std::vector<Json>& cutters, const std::function<double(const Json&)>& of) {
  double sum = 0;
  for (const Json& c : cutters) sum += of(c);
  return sum / static_cast<double>(cutters.size());
}

const Json* contact(const Json& summary, const std::string& part) {
  for (const Json& c : summary["contacts"])
    if (c["part"] == part) return &c;
  return nullptr;
}

// Case #1: on the deep cone the eccentric bit bites into the core and pulls away from it, the
// cone cutters' section swinging to nothing and back; on the shallow cone they stay in the
// rock and their section swings about half as much. One string revolution of warm-up (as the
// examples), one measured.
TEST(CaseStudies, AShallowConeSwingsTheConeCuttersLoadsLessOnABentMotor) {
  const std::vector<std::string> coarse = {"voxel.size=1", "run.step_deg=3", "run.revolutions=5"};
  const Json deep = summary_of(example("case1-motor-deep-cone.json"), coarse);
  const Json shallow = summary_of(example("case1-motor-shallow-cone.json"), coarse);
  const std::vector<Json> deep_cone = cone_cutters(deep), shallow_cone = cone_cutters(shallow);
  ASSERT_EQ(deep_cone.size(), 4u);
  ASSERT_EQ(shallow_cone.size(), 6u);
  const auto section_cv = [](const Json& c) {
    EXPECT_TRUE(c["section_mm2"]["cv"].is_number()) << "cutter " << c["id"] << " cuts nothing";
    return c["section_mm2"]["cv"].is_number() ? c["section_mm2"]["cv"].get<double>() : 0.0;
  };
  const auto out_of_rock = [](const Json& c) { return c["out_of_rock_pct"].get<double>(); };
  const double deep_cv = mean_of(deep_cone, section_cv), shallow_cv = mean_of(shallow_cone, section_cv);
  EXPECT_GT(deep_cv, 1.0);
  EXPECT_LT(shallow_cv, 0.8 * deep_cv) << "deep " << deep_cv << ", shallow " << shallow_cv;
  EXPECT_GT(mean_of(deep_cone, out_of_rock), 20.0);
  EXPECT_LT(mean_of(shallow_cone, out_of_rock), 5.0);
  // The cutting law is linear in the section: the forces swing as the section does.
  for (const Json& c : deep_cone) {
    ASSERT_TRUE(c["ft_N"]["cv"].is_number());
    EXPECT_NEAR(c["ft_N"]["cv"].get<double>(), section_cv(c), 1e-9);
  }
}

// Case #2: blade 1's second cutter set at 0 deg back rake has no clearance behind its edge, and
// its substrate rides on the rock the edge leaves; at 10 deg it clears, and cuts as before.
TEST(CaseStudies, ACutterEditEndsOneSubstratesRubbing) {
  const std::vector<std::string> coarse = {"voxel.size=1", "run.step_deg=3", "run.revolutions=1"};
  const Json before = summary_of(example("case2-substrate-rubbing.json"), coarse);
  const Json after = summary_of(example("case2-substrate-rubbing-redesign.json"), coarse);
  const Json* rubbing = contact(before, "substrate_b1_02");
  ASSERT_NE(rubbing, nullptr);
  EXPECT_GT((*rubbing)["max_area_mm2"].get<double>(), 5.0);
  EXPECT_GT((*rubbing)["max_penetration_mm"].get<double>(), 0.1);
  EXPECT_GT((*rubbing)["mean_fn_N"].get<double>(), 1000.0);
  // No other substrate rubs, and after the edit none. (The tilted bit's gauge pads bear on the
  // wall as it builds, edit or not.)
  for (const Json& c : before["contacts"]) {
    if (c["role"] != "substrate" || c["part"] == "substrate_b1_02") continue;
    EXPECT_EQ(c["max_area_mm2"].get<double>(), 0.0) << c["part"];
  }
  for (const Json& c : after["contacts"]) {
    if (c["role"] != "substrate") continue;
    EXPECT_EQ(c["max_area_mm2"].get<double>(), 0.0) << c["part"];
  }
  // The edited cutter still cuts: its removed volume within 1 % of the rubbing one's.
  const auto volume = [](const Json& s) { return s["cutters"][3]["removed_volume_mm3"].get<double>(); };
  ASSERT_EQ(before["cutters"][3]["blade"], 1);
  ASSERT_EQ(before["cutters"][3]["row"], 2);
  EXPECT_GT(volume(before), 0);
  EXPECT_NEAR(volume(after), volume(before), 0.01 * volume(before));
}

// The smallest height of a blade top above the bottom of the rock the cutters leave turning on
// the bit's axis, over the annuli both reach, mm: the rock a helix leaves stands at most one
// depth of cut per revolution above that bottom, so no blade top touches it below this depth.
double smallest_blade_clearance_mm(const core::Bit& bit) {
  constexpr double bin_mm = 0.05;
  const core::RadialBottom cut = bit.cutting_bottom(bin_mm);
  core::RadialBottom blades(bin_mm, bit.reach_radius_mm());
  for (const core::Part& part : bit.parts)
    if (part.role == core::PartRole::blade) blades.add_mesh(part.mesh);
  double smallest = 1e300;
  for (std::size_t k = 0; k < cut.lowest_z().size(); ++k)
    if (std::isfinite(cut.lowest_z()[k]) && std::isfinite(blades.lowest_z()[k]))
      smallest = std::min(smallest, blades.lowest_z()[k] - cut.lowest_z()[k]);
  return smallest;
}

// Case #3: the 222 mm bit on a vertical helix at 120 rpm through a ROP sweep. The blade tops
// start to rub (a penetration over 0.1 mm) at a depth of cut per revolution no smaller than
// their clearance above the cutters' bottom, and not beyond 1.6 x the exposure; from there the
// blades' largest area and penetration only grow with ROP.
TEST(CaseStudies, BladeTopsStartToRubNearTheExposureAndRubMoreWithROP) {
  const std::vector<std::string> base = {"bit.template=pdc-8.75in-7blade-deep-cone", "motion.rpm=120",
                                         "voxel.size=1", "run.step_deg=3"};
  const core::Config config = core::load_config("", base);
  const core::Bit bit = core::load_bit(config.bit);
  const double exposure_mm = 4, rev_per_s = 2;
  ASSERT_DOUBLE_EQ(bit.cutters.front().design.exposure_mm, exposure_mm);
  const double clearance_mm = smallest_blade_clearance_mm(bit);
  double onset_doc_mm = -1, area = 0, penetration = 0;
  for (const double rop_m_h : {16, 20, 24, 28, 32, 40, 60, 100}) {
    std::vector<std::string> at = base;
    at.push_back("motion.rop=" + std::to_string(rop_m_h));
    const Json s = summary_of("", at);
    double blade_area = 0, blade_penetration = 0;
    for (const Json& c : s["contacts"])
      if (c["role"] == "blade") {
        blade_area = std::max(blade_area, c["max_area_mm2"].get<double>());
        blade_penetration = std::max(blade_penetration, c["max_penetration_mm"].get<double>());
      }
    const double doc_mm = rop_m_h / 3.6 / rev_per_s;
    if (onset_doc_mm < 0 && blade_penetration > 0.1) onset_doc_mm = doc_mm;
    EXPECT_GE(blade_area, area) << rop_m_h << " m/h";
    EXPECT_GE(blade_penetration, penetration) << rop_m_h << " m/h";
    area = blade_area;
    penetration = blade_penetration;
  }
  EXPECT_GE(onset_doc_mm, clearance_mm) << "clearance " << clearance_mm << " mm";
  EXPECT_LE(onset_doc_mm, 1.6 * exposure_mm);
  EXPECT_GT(clearance_mm, 0.5 * exposure_mm);
}

}  // namespace
}  // namespace bitsim
