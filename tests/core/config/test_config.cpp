#include "core/config/config.hpp"

#include <cmath>
#include <fstream>

#include <gtest/gtest.h>

#include "core/base/units.hpp"

#include "core/config/config_schema.hpp"
#include "core/base/error.hpp"

namespace bitsim::core {
namespace {

using nlohmann::json;

std::string error_of(const json& user, const std::vector<std::string>& overrides = {}) {
  try {
    resolve_config(user, "case.json", overrides);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Config, DefaultCaseIsTheEmbeddedOne) {
  const Config c = load_config("");
  EXPECT_EQ(c.resolved["bit"]["template"], "pdc-8.5in-6blade");
  EXPECT_EQ(c.resolved["motion"]["type"], "helix");
  EXPECT_DOUBLE_EQ(c.resolved["motion"]["rop"].get<double>(), 20.0);
  EXPECT_DOUBLE_EQ(c.resolved["motion"]["rpm"].get<double>(), 120.0);
  EXPECT_EQ(c.resolved["rock"]["initial"], "steady");
  EXPECT_DOUBLE_EQ(c.resolved["run"]["warmup_revolutions"].get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(c.resolved["run"]["revolutions"].get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(c.resolved["run"]["step_deg"].get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(c.resolved["voxel"]["size"].get<double>(), 0.25);
  // Internal units.
  const auto& helix = std::get<HelixOptions>(c.motion);
  EXPECT_NEAR(helix.rop_mm_s, 20000.0 / 3600.0, 1e-12);
  EXPECT_NEAR(helix.rotation_rate_rad_s, 4 * pi, 1e-12);
  EXPECT_NEAR(c.run.step_rad, pi / 180, 1e-15);
  ASSERT_EQ(c.rock.layers.size(), 1u);
  EXPECT_EQ(c.rock.initial, InitialRock::steady);
}

TEST(Config, ResolvedEchoesTemplateValues) {
  const Config c = load_config("");
  // bit.cutter.* default to the template's own values, and the echo says what they were.
  EXPECT_DOUBLE_EQ(c.resolved["bit"]["cutter"]["diameter"].get<double>(), 16.0);
  EXPECT_DOUBLE_EQ(c.resolved["bit"]["cutter"]["diameter"].get<double>(), c.bit.design.cutter.diameter_mm);
  EXPECT_NEAR(c.resolved["bit"]["cutter"]["back_rake"].get<double>() * pi / 180, c.bit.design.cutter.back_rake_rad, 1e-9);
}

TEST(Config, StringsWithUnitsAreConverted) {
  const Config c = resolve_config(json{{"motion", {{"rop", "60 ft/h"}, {"rpm", "2 rev/s"}}},
                                       {"bit", {{"cutter", {{"diameter", "0.75 in"}}}}}},
                                  "case.json");
  EXPECT_NEAR(c.resolved["motion"]["rop"].get<double>(), 18.288, 1e-12);
  EXPECT_NEAR(std::get<HelixOptions>(c.motion).rotation_rate_rad_s, 4 * pi, 1e-12);
  EXPECT_DOUBLE_EQ(c.bit.design.cutter.diameter_mm, 19.05);
  EXPECT_DOUBLE_EQ(c.resolved["bit"]["cutter"]["diameter"].get<double>(), 19.05);
}

TEST(Config, UnknownKeySuggestsTheClosest) {
  const std::string m = error_of(json{{"motion", {{"rmp", 150}}}});
  EXPECT_NE(m.find("case.json"), std::string::npos) << m;
  EXPECT_NE(m.find("motion.rmp"), std::string::npos) << m;
  EXPECT_NE(m.find("did you mean 'motion.rpm'"), std::string::npos) << m;
  const std::string s = error_of(json{{"motoin", {{"rpm", 150}}}});
  EXPECT_NE(s.find("motoin: unknown key (did you mean 'motion'?)"), std::string::npos) << s;
  const std::string l = error_of(json{{"motion", {{"builld_rate", 3}}}});
  EXPECT_NE(l.find("did you mean 'motion.build_rate'"), std::string::npos) << l;
  // Far from everything: no suggestion rather than a wrong one.
  const std::string far = error_of(json{{"motion", {{"colour", "red"}}}});
  EXPECT_NE(far.find("motion.colour: unknown key"), std::string::npos) << far;
  EXPECT_EQ(far.find("did you mean"), std::string::npos) << far;
  // Right key, wrong section.
  const std::string w = error_of(json{{"run", {{"rpm", 150}}}});
  EXPECT_NE(w.find("did you mean 'motion.rpm'"), std::string::npos) << w;
}

TEST(Config, RangesAreChecked) {
  EXPECT_NE(error_of(json{{"motion", {{"rpm", -5}}}}).find("motion.rpm: must be (0, 10000] (got -5)"), std::string::npos);
  EXPECT_NE(error_of(json{{"voxel", {{"size", 0}}}}).find("voxel.size: must be > 0"), std::string::npos);
  EXPECT_NE(error_of(json{{"motion", {{"depth", 0}}}}).find("motion.depth: must be > 0"), std::string::npos);
  EXPECT_NE(error_of(json{{"voxel", {{"band", 2.5}}}}).find("whole number"), std::string::npos);
  EXPECT_NE(error_of(json{{"models", {{"contact", {{"poisson", 0.5}}}}}}).find("models.contact.poisson"), std::string::npos);
  EXPECT_NE(error_of(json{{"run", {{"step_deg", 0}}}}).find("run.step_deg"), std::string::npos);
}

// Every range of the motion keys is checked where the config is read (the motions themselves
// take checked values), the message naming the key and the value in its config unit.
TEST(Config, EveryMotionKeysRangeIsCheckedWhereItIsRead) {
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"motion.rpm", "-5"},          {"motion.rpm", "0"},           {"motion.rop", "-1"},
      {"motion.build_rate", "-0.1"}, {"motion.tilt", "95"},         {"motion.tilt", "-1"},
      {"motion.build_direction", "400"}, {"motion.straight_length", "-1"}, {"motion.string_rpm", "-1"},
      {"motion.bend_angle", "90"},   {"motion.bend_distance", "0"}, {"motion.whirl_radius", "-1"},
      {"motion.depth", "0"},         {"motion.speed", "-2"},        {"motion.length", "0"},
      {"motion.radius", "0"},        {"motion.depth_per_rev", "-0.1"}};
  for (const auto& [key, value] : bad) {
    const std::string m = error_of(json::object(), {key + "=" + value});
    EXPECT_EQ(m.rfind("case.json: " + key + " (from --set): must be ", 0), 0u) << key << "=" << value << ": " << m;
    EXPECT_NE(m.find("(got " + value + ")"), std::string::npos) << m;
  }
  EXPECT_NE(error_of(json::object(), {"motion.rpm=\"-5 rpm\""}).find("must be (0, 10000] (got -5)"), std::string::npos);
  EXPECT_NE(error_of(json::object(), {"motion.type=motor", "motion.string_rpm=0", "motion.motor_rpm=0"})
                .find("motion.motor_rpm (from --set): motor motion needs motion.string_rpm or motion.motor_rpm > 0"),
            std::string::npos);
  // The edges are accepted: rotating off bottom, sliding, no bend.
  EXPECT_EQ(error_of(json::object(), {"motion.rop=0"}), "");
  EXPECT_EQ(error_of(json::object(), {"motion.type=motor", "motion.string_rpm=0"}), "");
  EXPECT_EQ(error_of(json::object(), {"motion.type=motor", "motion.motor_rpm=0", "motion.bend_angle=0"}), "");
}

TEST(Config, EachMotionTypeFillsItsOwnOptions) {
  const Config c = resolve_config(json::object(), "case.json",
                                  {"motion.type=kickoff", "motion.rop=36", "motion.tilt=1", "motion.straight_length=5"});
  const auto& kickoff = std::get<KickoffOptions>(c.motion);
  EXPECT_NEAR(kickoff.rop_mm_s, 10, 1e-12);
  EXPECT_NEAR(kickoff.tilt_rad, pi / 180, 1e-15);
  EXPECT_DOUBLE_EQ(kickoff.straight_length_mm, 5);
  EXPECT_NEAR(kickoff.build_rate_rad_per_mm, 4 * pi / 180 / 30000, 1e-18);  // the default
  const Config v = resolve_config(json::object(), "case.json", {"motion.type=vtl", "motion.rpm=30", "motion.radius=40"});
  EXPECT_NEAR(std::get<VtlOptions>(v.motion).rotation_rate_rad_s, pi, 1e-12);
  EXPECT_DOUBLE_EQ(std::get<VtlOptions>(v.motion).radius_mm, 40);
  // The reference names the motions that read a key.
  EXPECT_NE(find_key("motion.tilt")->doc.find("(build, kickoff)"), std::string::npos);
  EXPECT_NE(find_key("motion.rop")->doc.find("(helix, build, kickoff, motor, whirl)"), std::string::npos);
  EXPECT_EQ(find_key("models.cutting.epsilon")->doc.find("("), find_key("models.cutting.epsilon")->doc.find("(about"));
  EXPECT_NE(find_key("models.cutting.zeta")->doc.find("(detournay)"), std::string::npos);
}

TEST(Config, WrongTypesAndChoices) {
  EXPECT_NE(error_of(json{{"motion", {{"type", "helics"}}}}).find("did you mean 'helix'"), std::string::npos);
  EXPECT_NE(error_of(json{{"motion", {{"rpm", true}}}}).find("expected a number"), std::string::npos);
  EXPECT_NE(error_of(json{{"motion", 3}}).find("motion: expected a section"), std::string::npos);
  EXPECT_NE(error_of(json{{"bit", {{"template", "pdc-9in"}}}}).find("pdc-8.5in-6blade"), std::string::npos);
  EXPECT_NE(error_of(json{{"rock", {{"initial", "mesh"}}}}).find("rock.mesh: required"), std::string::npos);
  EXPECT_NE(error_of(json{{"motion", {{"type", "table"}}}}).find("motion.file: required"), std::string::npos);
}

TEST(Config, OverridesByDottedPath) {
  const Config c = resolve_config(json::object(), "case.json",
                                  {"motion.rpm=150", "voxel.size=0.2mm", "models.cutting.type=gerbaud",
                                   "motion.type=\"build\""});
  EXPECT_DOUBLE_EQ(c.resolved["motion"]["rpm"].get<double>(), 150.0);
  EXPECT_DOUBLE_EQ(c.voxel.size_mm, 0.2);
  EXPECT_TRUE(std::holds_alternative<GerbaudOptions>(c.rock.layers.front().cutting));
  EXPECT_EQ(motion_type(c.motion), MotionType::build);
}

TEST(Config, OverrideErrorsNameTheOverride) {
  const std::string m = error_of(json::object(), {"motion.rpm=-3"});
  EXPECT_NE(m.find("motion.rpm (from --set): must be (0, 10000]"), std::string::npos) << m;
  EXPECT_NE(error_of(json::object(), {"motion.rmp=3"}).find("did you mean 'motion.rpm'"), std::string::npos);
  EXPECT_NE(error_of(json::object(), {"motion.rpm"}).find("expected KEY=VALUE"), std::string::npos);
  EXPECT_NE(error_of(json::object(), {"motion.rpm.x=3"}).find("not a section"), std::string::npos);
}

TEST(Config, LayersInheritModelsAndAreOrdered) {
  const json user{{"models", {{"cutting", {{"epsilon", 80}}}}},
                  {"rock", {{"layers", json::array({json{{"name", "shale"}},
                                                    json{{"name", "lime"}, {"top", "1 m"}, {"dip", 10},
                                                         {"cutting", {{"epsilon", "20 ksi"}}}}})}}}};
  const Config c = resolve_config(user, "case.json");
  ASSERT_EQ(c.rock.layers.size(), 2u);
  EXPECT_DOUBLE_EQ(std::get<DetournayOptions>(c.rock.layers[0].cutting).epsilon_MPa, 80.0);
  EXPECT_NEAR(std::get<DetournayOptions>(c.rock.layers[1].cutting).epsilon_MPa, 137.8951458633600, 1e-9);
  EXPECT_DOUBLE_EQ(c.rock.layers[1].top_mm, 1000.0);
  EXPECT_NEAR(c.rock.layers[1].dip_rad, 10 * pi / 180, 1e-15);
  // Inherited values are echoed in the resolved layer.
  EXPECT_DOUBLE_EQ(c.resolved["rock"]["layers"][1]["cutting"]["zeta"].get<double>(), std::get<DetournayOptions>(c.rock.layers[0].cutting).zeta);
  EXPECT_DOUBLE_EQ(c.resolved["rock"]["layers"][0]["cutting"]["epsilon"].get<double>(), 80.0);

  json unordered = user;
  unordered["rock"]["layers"][1]["top"] = -5;
  EXPECT_NE(error_of(unordered).find("rock.layers.1.top"), std::string::npos);
  json typo = user;
  typo["rock"]["layers"][1]["cuting"] = json::object();
  EXPECT_NE(error_of(typo).find("rock.layers.1.cuting: unknown key (did you mean 'rock.layers[].cutting"), std::string::npos)
      << error_of(typo);
  // An override reaches into a list entry.
  const Config o = resolve_config(user, "case.json", {"rock.layers.1.cutting.epsilon=50"});
  EXPECT_DOUBLE_EQ(std::get<DetournayOptions>(o.rock.layers[1].cutting).epsilon_MPa, 50.0);
}

TEST(Config, FileErrorsNameFileAndLine) {
  const std::string path = testing::TempDir() + "bitsim_bad.json";
  {
    std::ofstream out(path);
    out << "{\n  \"motion\": {\n    \"rpm\": 120,\n  }\n}\n";
  }
  try {
    load_config(path);
    FAIL();
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(path + ":4:"), std::string::npos) << m;
  }
  EXPECT_THROW(load_config(testing::TempDir() + "does_not_exist.json"), InputError);
}

TEST(Config, ResolvedConfigRoundTrips) {
  // Feeding a resolved config back in resolves to the same thing: results can be rerun.
  const Config a = resolve_config(json{{"motion", {{"type", "motor"}, {"string_rpm", "50 rpm"}}}}, "case.json");
  const Config b = resolve_config(a.resolved, "summary.json");
  EXPECT_EQ(a.resolved, b.resolved);
}

}  // namespace
}  // namespace bitsim::core
