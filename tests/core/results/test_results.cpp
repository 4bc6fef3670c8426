// The results folder writers on a hand-built bit and run: every summary number against a sum or
// statistic computed here by hand, the CSV files read back, and the atomicity of the folder.
#include "core/results/results.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include <gtest/gtest.h>

#include "core/base/error.hpp"
#include "core/base/units.hpp"
#include "tests/core/fake_rotary.hpp"
#include "tests/core/mesh_shapes.hpp"
#include "tests/core/test_support.hpp"

namespace bitsim::core {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

Part make_part(const std::string& name, PartRole role, const TriangleMesh& mesh, int cutter = -1) {
  Part p;
  p.name = name;
  p.role = role;
  p.mesh = mesh;
  p.cutter = cutter;
  return p;
}

// Parts: 0 cutter_1, 1 substrate_1, 2 cutter_2, 3 substrate_2, 4 gauge_1, 5 blade_1,
// 6 "body, upper" (a name that needs CSV quoting).
Bit two_cutter_bit() {
  Bit bit;
  bit.name = "synthetic";
  bit.diameter_mm = 110;
  bit.blade_count = 2;
  const Vec3 lo[2] = {{40, -2, -4}, {-52, -3, -4}};
  const Vec3 hi[2] = {{48, 2, 4}, {-44, 3, 4}};
  for (int k = 0; k < 2; ++k) {
    Cutter c;
    c.id = k + 1;
    c.blade = 2 - k;  // not the id, so a swapped column shows
    c.radius_mm = k == 0 ? 44 : 48;
    c.reach_min_mm = k == 0 ? 40 : 44;
    c.reach_max_mm = k == 0 ? std::hypot(48, 2) : std::hypot(52, 3);
    bit.cutters.push_back(c);
    bit.parts.push_back(make_part("cutter_" + std::to_string(k + 1), PartRole::cutter, test::box_mesh(lo[k], hi[k]), k));
    const Vec3 back(0, 0, 8);
    bit.parts.push_back(make_part("substrate_" + std::to_string(k + 1), PartRole::substrate,
                                  test::box_mesh(lo[k] + back, hi[k] + back), k));
  }
  bit.parts.push_back(make_part("gauge_1", PartRole::gauge, test::box_mesh({50, -5, 10}, {55, 5, 40})));
  bit.parts.push_back(make_part("blade_1", PartRole::blade, test::box_mesh({0, -5, 0}, {40, 5, 10})));
  bit.parts.push_back(make_part("body, upper", PartRole::body, test::box_mesh({-20, -20, 10}, {20, 20, 60})));
  return bit;
}

using test::FakeRotary;

// Scratch test: translates along +X at 1 mm/s from X = -`start` at t = 0.
class FakeLinear final : public Motion {
public:
  double start = 1;
  Pose pose(double t) const override {
    Pose p;
    p.translation = Vec3(t - start, 0, 0);
    return p;
  }
  Twist twist(double) const override { return {Vec3(1, 0, 0), Vec3::Zero()}; }
  double spin_rate_rad_s() const override { return 0; }
  double rop_mm_s() const override { return 0; }
  MotionType type() const override { return MotionType::linear; }
};

StepResult empty_step(std::size_t k, double dt, bool measured, std::size_t parts) {
  StepResult s;
  s.index = k;
  s.t0_s = k * dt;
  s.t1_s = (k + 1) * dt;
  s.measured = measured;
  s.interactions.parts.resize(parts);
  s.forces.resize(parts);
  return s;
}

constexpr std::size_t warmup_steps = 2;
constexpr std::size_t step_count = 6;
constexpr double dt = 0.125;  // 45 deg at 60 rpm: the 4 measured steps are half a revolution

// Known values per step i: cutter k removes (i + 1) (k + 1) mm^3 (0.1 + 0.2 for cutter 1 on
// step 3, a number that needs 17 digits); TOB 1500 (i + 1) N mm; imbalance 0.1 i; side force
// 100 N on even steps only, walk angle 0.1 i rad; substrate 2 overlaps 0.25 i mm^3 on every
// step; the gauge touches on steps 0 (warm-up, deepest), 3 and 5.
RunResult rotary_run(const Bit& bit) {
  RunResult run;
  run.engine = "voxel";
  for (std::size_t i = 0; i <= step_count; ++i) run.schedule.times_s.push_back(i * dt);
  run.schedule.first_measured_step = warmup_steps;
  for (std::size_t i = 0; i < step_count; ++i) {
    StepResult s = empty_step(i, dt, i >= warmup_steps, bit.parts.size());
    s.bit_angle_rad = 2 * pi * s.t1_s;
    s.pose.translation = Vec3(0, 0, -s.t1_s);
    for (int k = 0; k < 2; ++k) {
      const auto p = static_cast<std::size_t>(bit.cutter_part(k));
      CutRecord& cut = s.interactions.parts[p].cut;
      cut.removed_volume_mm3 = (i == 3 && k == 0) ? 0.1 + 0.2 : double((i + 1) * (k + 1));
      cut.region_volume_mm3 = {0.5 * cut.removed_volume_mm3, 0.25 * cut.removed_volume_mm3, 0.25 * cut.removed_volume_mm3};
      cut.section_mm2 = 10.0 * (k + 1) + i;
      cut.depth_mm = 0.5 * (i + 1);
      s.forces[p].tangential_N = 100.0 * (k + 1) * (i + 1);
      s.forces[p].normal_N = 50.0 * (k + 1) * (i + 1);
      s.forces[p].force_N = Vec3(1, 2, 3) * double(k + 1);
    }
    ContactRecord& sub2 = s.interactions.parts[3].contact;
    sub2.overlap_volume_mm3 = 0.25 * i;
    sub2.area_mm2 = i > 0 ? 1.0 : 0.0;
    if (i == 0 || i == 3 || i == 5) {
      ContactRecord& gauge = s.interactions.parts[4].contact;
      gauge.overlap_volume_mm3 = i == 0 ? 9.0 : 0.5 * i;
      gauge.area_mm2 = i == 0 ? 30.0 : 2.0 * i;
      gauge.max_penetration_mm = i == 0 ? 0.9 : 0.05 * i;
      gauge.mean_penetration_mm = 0.01 * i;
      gauge.patches = 1;
      gauge.normal = Vec3(1, 0, 0);
      gauge.centroid = Vec3(3, 4, 20 - s.t1_s);
      s.forces[4].normal_N = 7.0 * i;
      s.forces[4].force_N = Vec3(-7.0 * i, 0, 0);
    }
    if (i == 4) {  // the body touches once, to check that its quoted name reads back
      s.interactions.parts[6].contact.area_mm2 = 1;
      s.interactions.parts[6].contact.overlap_volume_mm3 = 0.125;
    }
    StepLoads& l = s.loads;
    l.wob_N = 1000.0 * (i + 1);
    l.tob_Nmm = 1500.0 * (i + 1);
    l.imbalance = 0.1 * i;
    l.side_force_N = i % 2 == 0 ? 100 : 0;
    l.force_bit_N = Vec3(l.side_force_N, 0, -l.wob_N);
    l.moment_bit_Nmm = Vec3(0, 2000, -l.tob_Nmm);
    l.walk_angle_rad = 0.1 * i;
    l.mse_MPa = 20.0 + i;
    l.aggressiveness = 0.5;
    l.doc_per_rev_mm = 1;
    // Cutting bears 80 % of it, the gauge pad the rest.
    l.by_role[static_cast<std::size_t>(PartRole::cutter)] = {0.8 * l.wob_N, 0.9 * l.tob_Nmm, 40};
    l.by_role[static_cast<std::size_t>(PartRole::gauge)] = {0.2 * l.wob_N, 0.1 * l.tob_Nmm, 7.0 * i};
    l.rubbing = l.by_role[static_cast<std::size_t>(PartRole::gauge)];
    if (i == 1 || i == 3) {  // step 1 is in the warm-up: its flag is left out
      Flag f;
      f.part = 4;
      f.reason = "thin_contact";
      f.t0_s = s.t0_s;
      f.t1_s = s.t1_s;
      f.box.extend(Vec3(50, -1, -2));
      f.box.extend(Vec3(55, 1, 3));
      f.value = 0.02;
      s.interactions.flags.push_back(f);
    }
    if (i == 4) {
      Flag f;
      f.reason = "sliver";
      f.box.extend(Vec3(0, 0, 0));
      s.interactions.flags.push_back(f);
    }
    run.steps.push_back(std::move(s));
  }
  return run;
}

Case rotary_case() {
  Config config;
  config.resolved = Json{{"motion", {{"type", "helix"}, {"rpm", 60}}}};
  return Case(std::move(config), two_cutter_bit(), std::make_unique<FakeRotary>());
}

struct RotaryCase {
  Case run_case = rotary_case();
  RunResult run = rotary_run(run_case.bit());
  RunTiming timing{1.5, {{"steps", 1.25}, {"start", 0.25}}};
};

using test::TempDir;

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void write_text(const fs::path& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

// Splits CSV text into rows of fields, honouring RFC 4180 quotes.
std::vector<std::vector<std::string>> parse_csv(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::vector<std::string> row;
  std::string field;
  bool quoted = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quoted) {
      if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') field += text[++i];
      else if (c == '"') quoted = false;
      else field += c;
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      row.push_back(field);
      field.clear();
    } else if (c == '\n') {
      row.push_back(field);
      field.clear();
      rows.push_back(row);
      row.clear();
    } else {
      field += c;
    }
  }
  return rows;
}

std::size_t column(const std::vector<std::string>& header, const std::string& name) {
  for (std::size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return i;
  ADD_FAILURE() << "no column " << name;
  return 0;
}

void expect_statistics(const Json& j, double mean, double median, double min, double max) {
  EXPECT_DOUBLE_EQ(j.at("mean").get<double>(), mean) << j;
  EXPECT_DOUBLE_EQ(j.at("median").get<double>(), median) << j;
  EXPECT_DOUBLE_EQ(j.at("min").get<double>(), min) << j;
  EXPECT_DOUBLE_EQ(j.at("max").get<double>(), max) << j;
  EXPECT_DOUBLE_EQ(j.at("p2p").get<double>(), max - min) << j;
}

TEST(Results, SummaryTotalsAndBitCoverTheMeasuredSteps) {
  RotaryCase c;
  const Json s = Json(summary_json(c.run_case, c.run, c.timing));
  EXPECT_EQ(s.at("engine"), "voxel");
  EXPECT_EQ(s.at("config"), c.run_case.config().resolved);
  EXPECT_EQ(s.at("steps"), step_count);
  EXPECT_DOUBLE_EQ(s.at("simulated_time_s").get<double>(), step_count * dt);
  EXPECT_DOUBLE_EQ(s.at("wall_time_s").get<double>(), 1.5);
  EXPECT_DOUBLE_EQ(s.at("phase_times_s").at("start").get<double>(), 0.25);
  // 4 steps of 45 deg.
  EXPECT_DOUBLE_EQ(s.at("measured_revolutions").get<double>(), 0.5);
  // Measured steps 2..5: cutter 1 removes 3, 0.1 + 0.2, 5, 6; cutter 2 removes 2 (i + 1).
  const double cutter1 = 3 + (0.1 + 0.2) + 5 + 6, cutter2 = 2.0 * (3 + 4 + 5 + 6);
  EXPECT_NEAR(s.at("removed_volume_mm3").get<double>(), cutter1 + cutter2, 1e-12);
  EXPECT_NEAR(s.at("removed_volume_per_rev_mm3").get<double>(), (cutter1 + cutter2) / 0.5, 1e-12);
  const Json& bit = s.at("bit");
  EXPECT_EQ(bit.at("cutters"), 2);
  EXPECT_EQ(bit.at("blades"), 2);
  EXPECT_DOUBLE_EQ(bit.at("diameter_mm").get<double>(), 110);
  EXPECT_DOUBLE_EQ(bit.at("reach_radius_mm").get<double>(), std::hypot(52.0, 3.0));
}

TEST(Results, LoadStatisticsAreInOutputUnits) {
  RotaryCase c;
  const Json loads = Json(summary_json(c.run_case, c.run, c.timing)).at("loads");
  // Measured i = 2..5: TOB 1.5 (i + 1) N m, imbalance 10 i %.
  expect_statistics(loads.at("tob_Nm"), 6.75, 6.75, 4.5, 9.0);
  expect_statistics(loads.at("wob_N"), 4500, 4500, 3000, 6000);
  expect_statistics(loads.at("imbalance_pct"), 35, 35, 20, 50);
  expect_statistics(loads.at("mse_MPa"), 23.5, 23.5, 22, 25);
  expect_statistics(loads.at("bending_moment_Nm"), 0, 0, 0, 0);  // loads left it 0
  // Only the steps with a side force (i = 2, 4) have a walk angle.
  expect_statistics(loads.at("walk_angle_deg"), 0.3 / deg, 0.3 / deg, 0.2 / deg, 0.4 / deg);
  expect_statistics(loads.at("side_force_N"), 50, 50, 0, 100);
  EXPECT_DOUBLE_EQ(loads.at("doc_per_rev_mm").get<double>(), 1);
  // Who bears them: 80 % of the WOB the cutting, 20 % the gauge pad's rubbing.
  const Json& shares = loads.at("shares");
  expect_statistics(shares.at("cutting").at("wob_N"), 3600, 3600, 2400, 4800);
  expect_statistics(shares.at("rubbing").at("tob_Nm"), 0.675, 0.675, 0.45, 0.9);
  expect_statistics(shares.at("gauge").at("side_force_N"), 24.5, 24.5, 14, 35);
  expect_statistics(shares.at("body").at("wob_N"), 0, 0, 0, 0);
  EXPECT_DOUBLE_EQ(loads.at("rubbing_wob_pct").get<double>(), 20);
}

TEST(Results, CutterSummaryHasReachSumsStatisticsAndRubbing) {
  RotaryCase c;
  const Json cutters = Json(summary_json(c.run_case, c.run, c.timing)).at("cutters");
  ASSERT_EQ(cutters.size(), 2u);
  const Json& c2 = cutters[1];
  EXPECT_EQ(c2.at("id"), 2);
  EXPECT_EQ(c2.at("blade"), 1);
  EXPECT_DOUBLE_EQ(c2.at("radius_mm").get<double>(), 48);
  EXPECT_DOUBLE_EQ(c2.at("reach_mm")[0].get<double>(), 44);
  EXPECT_DOUBLE_EQ(c2.at("reach_mm")[1].get<double>(), std::hypot(52.0, 3.0));
  EXPECT_DOUBLE_EQ(c2.at("removed_volume_mm3").get<double>(), 36);
  expect_statistics(c2.at("section_mm2"), 23.5, 23.5, 22, 25);
  expect_statistics(c2.at("depth_mm"), 2.25, 2.25, 1.5, 3);
  expect_statistics(c2.at("ft_N"), 900, 900, 600, 1200);
  expect_statistics(c2.at("fn_N"), 450, 450, 300, 600);
  // Substrate 2 overlaps 0.25 i on measured i = 2..5 (its warm-up overlap is left out).
  EXPECT_DOUBLE_EQ(c2.at("substrate_rubbing_mm3").get<double>(), 0.25 * (2 + 3 + 4 + 5));
  EXPECT_DOUBLE_EQ(cutters[0].at("substrate_rubbing_mm3").get<double>(), 0);
}

TEST(Results, ContactsListEveryContactPartAndFlagsEveryStep) {
  RotaryCase c;
  const Json s = Json(summary_json(c.run_case, c.run, c.timing));
  const Json& contacts = s.at("contacts");
  ASSERT_EQ(contacts.size(), 5u);  // 2 substrates, gauge, blade, body; no cutter
  std::set<std::string> names;
  for (const Json& j : contacts) names.insert(j.at("part").get<std::string>());
  EXPECT_EQ(names, (std::set<std::string>{"substrate_1", "substrate_2", "gauge_1", "blade_1", "body, upper"}));
  const Json* gauge = nullptr;
  const Json* blade = nullptr;
  for (const Json& j : contacts) {
    if (j.at("part") == "gauge_1") gauge = &j;
    if (j.at("part") == "blade_1") blade = &j;
  }
  ASSERT_TRUE(gauge && blade);
  // The deeper warm-up contact of step 0 is not part of the measured run.
  EXPECT_EQ(gauge->at("role"), "gauge");
  EXPECT_EQ(gauge->at("steps_in_contact"), 2);
  EXPECT_DOUBLE_EQ(gauge->at("max_volume_mm3").get<double>(), 2.5);
  EXPECT_DOUBLE_EQ(gauge->at("max_area_mm2").get<double>(), 10);
  EXPECT_DOUBLE_EQ(gauge->at("max_penetration_mm").get<double>(), 0.25);
  EXPECT_EQ(blade->at("steps_in_contact"), 0);
  EXPECT_DOUBLE_EQ(blade->at("max_volume_mm3").get<double>(), 0);

  const Json& flags = s.at("flags");
  ASSERT_EQ(flags.size(), 2u);
  EXPECT_EQ(flags[0].at("part"), "gauge_1");
  EXPECT_EQ(flags[0].at("reason"), "thin_contact");
  EXPECT_DOUBLE_EQ(flags[0].at("t0_s").get<double>(), 3 * dt);
  EXPECT_DOUBLE_EQ(flags[0].at("t1_s").get<double>(), 4 * dt);
  EXPECT_EQ(flags[0].at("box_mm"), Json::array({50, -1, -2, 55, 1, 3}));
  EXPECT_DOUBLE_EQ(flags[0].at("value").get<double>(), 0.02);
  EXPECT_TRUE(flags[1].at("part").is_null());
  EXPECT_EQ(flags[1].at("reason"), "sliver");
}

TEST(Results, LinearPassStatisticsCoverTheFullyEngagedSteps) {
  // One cutter whose table spans X in [-3, 0] in B, starting with its front at X = -1 and moving
  // at 1 mm/s, steps of 1 s, rock 0 <= X <= 10: the table is inside the rock over the whole of
  // step k = [k, k + 1] when k - 4 >= 0 and k <= 10.
  Bit bit;
  bit.name = "single";
  bit.diameter_mm = 16;
  bit.blade_count = 1;
  bit.cutters.push_back(Cutter{});
  bit.parts.push_back(make_part("cutter_1", PartRole::cutter, test::box_mesh({-3, -8, -8}, {0, 8, 8}), 0));
  const auto pass_of = [&bit](double length_mm) {
    Config config;
    LinearOptions pass;
    pass.length_mm = length_mm;
    config.motion = pass;
    return Case(std::move(config), bit, std::make_unique<FakeLinear>());
  };
  const Case pass = pass_of(10);
  RunResult run;
  run.engine = "brep";
  double total = 0, engaged_sum = 0;
  for (std::size_t k = 0; k < 15; ++k) {
    StepResult s = empty_step(k, 1.0, true, 1);
    // Entry and exit ramps cut less; engaged steps cut 6 mm^2 with some engine noise.
    const bool engaged = k >= 4 && k <= 10;
    const double section = engaged ? 6.0 + 0.1 * ((k % 3) - 1.0) : (k >= 1 && k <= 13 ? 2.0 : 0.0);
    s.interactions.parts[0].cut.section_mm2 = section;
    s.interactions.parts[0].cut.removed_volume_mm3 = section;  // 1 mm of travel per step
    total += section;
    if (engaged) engaged_sum += section;
    run.steps.push_back(std::move(s));
  }
  EXPECT_EQ(cutter_statistics_steps(pass, run, 0), (std::vector<std::size_t>{4, 5, 6, 7, 8, 9, 10}));
  const Json s = Json(summary_json(pass, run, {}));
  const Json& cutter = s.at("cutters")[0];
  EXPECT_NEAR(cutter.at("section_mm2").at("mean").get<double>(), engaged_sum / 7, 1e-12);
  EXPECT_DOUBLE_EQ(cutter.at("section_mm2").at("min").get<double>(), 5.9);
  EXPECT_DOUBLE_EQ(cutter.at("removed_volume_mm3").get<double>(), total);  // the whole pass
  EXPECT_DOUBLE_EQ(s.at("measured_revolutions").get<double>(), 0);
  EXPECT_TRUE(s.at("removed_volume_per_rev_mm3").is_null());

  // A rock shorter than the table never holds it whole: the cutting steps stand in.
  const std::vector<std::size_t> cutting = cutter_statistics_steps(pass_of(2), run, 0);
  ASSERT_EQ(cutting.size(), 13u);
  EXPECT_EQ(cutting.front(), 1u);
  EXPECT_EQ(cutting.back(), 13u);
}

TEST(Results, StepsCsvHasOneRowPerStepInOutputUnits) {
  RotaryCase c;
  TempDir dir;
  write_results(dir.path().string(), c.run_case, c.run, c.timing);
  const auto rows = parse_csv(read_text(dir.path() / "steps.csv"));
  ASSERT_EQ(rows.size(), 1 + step_count);
  const auto& h = rows[0];
  EXPECT_EQ(h.size(), 27u + 6 * 3);  // and WOB, TOB, side force of the cutting, rubbing and four roles
  for (const auto& row : rows) EXPECT_EQ(row.size(), h.size());
  const auto& r3 = rows[1 + 3];
  EXPECT_EQ(r3[column(h, "step")], "3");
  EXPECT_EQ(r3[column(h, "measured")], "1");
  EXPECT_EQ(rows[1][column(h, "measured")], "0");
  EXPECT_DOUBLE_EQ(std::stod(r3[column(h, "t_s")]), 4 * dt);
  EXPECT_DOUBLE_EQ(std::stod(r3[column(h, "bit_angle_deg")]), 180);
  EXPECT_DOUBLE_EQ(std::stod(r3[column(h, "z_mm")]), -0.5);
  EXPECT_DOUBLE_EQ(std::stod(r3[column(h, "tob_Nm")]), 6);
  EXPECT_DOUBLE_EQ(std::stod(r3[column(h, "moment_y_Nm")]), 2);
  EXPECT_DOUBLE_EQ(std::stod(r3[column(h, "imbalance_pct")]), 30);
  // Shortest round-trip digits: 0.1 + 0.2 + 8 reads back as the same double.
  EXPECT_EQ(std::stod(r3[column(h, "removed_volume_mm3")]), (0.1 + 0.2) + 8.0);
  // Contact parts on step 3: substrate 2 (0.75 mm^3, 1 mm^2) and the gauge (1.5, 6).
  EXPECT_DOUBLE_EQ(std::stod(r3[column(h, "contact_volume_mm3")]), 2.25);
  EXPECT_DOUBLE_EQ(std::stod(r3[column(h, "contact_area_mm2")]), 7);
  EXPECT_DOUBLE_EQ(std::stod(r3[column(h, "cutting_wob_N")]), 3200);
  EXPECT_DOUBLE_EQ(std::stod(r3[column(h, "gauge_tob_Nm")]), 0.6);
  EXPECT_DOUBLE_EQ(std::stod(r3[column(h, "rubbing_side_force_N")]), 21);
  EXPECT_DOUBLE_EQ(std::stod(r3[column(h, "blade_wob_N")]), 0);
}

TEST(Results, CuttersAndContactsCsvRows) {
  RotaryCase c;
  TempDir dir;
  write_results(dir.path().string(), c.run_case, c.run, c.timing);
  const auto cutters = parse_csv(read_text(dir.path() / "cutters.csv"));
  ASSERT_EQ(cutters.size(), 1 + step_count * 2);  // every cutter every step
  const auto& h = cutters[0];
  EXPECT_EQ(h.size(), 15u);
  const auto& row = cutters[1 + 2 * 4 + 1];  // step 4, cutter 2
  EXPECT_EQ(row[column(h, "step")], "4");
  EXPECT_EQ(row[column(h, "cutter")], "2");
  EXPECT_EQ(row[column(h, "blade")], "1");
  EXPECT_DOUBLE_EQ(std::stod(row[column(h, "volume_mm3")]), 10);
  EXPECT_DOUBLE_EQ(std::stod(row[column(h, "volume_chamfer_mm3")]), 2.5);
  EXPECT_DOUBLE_EQ(std::stod(row[column(h, "ft_N")]), 1000);
  EXPECT_DOUBLE_EQ(std::stod(row[column(h, "fz_N")]), 6);

  const auto contacts = parse_csv(read_text(dir.path() / "contacts.csv"));
  const auto& hc = contacts[0];
  EXPECT_EQ(hc.size(), 22u);
  // In contact: substrate 2 on steps 1..5, the gauge on 0, 3, 5, the body on 4.
  ASSERT_EQ(contacts.size(), 1u + 5 + 3 + 1);
  std::size_t gauge_rows = 0;
  bool body_seen = false;
  for (std::size_t i = 1; i < contacts.size(); ++i) {
    const auto& r = contacts[i];
    ASSERT_EQ(r.size(), hc.size());
    if (r[column(hc, "part")] == "body, upper") body_seen = r[column(hc, "role")] == "body";
    if (r[column(hc, "part")] != "gauge_1") continue;
    ++gauge_rows;
    if (r[column(hc, "step")] == "5") {
      EXPECT_DOUBLE_EQ(std::stod(r[column(hc, "area_mm2")]), 10);
      EXPECT_DOUBLE_EQ(std::stod(r[column(hc, "fn_N")]), 35);
      EXPECT_DOUBLE_EQ(std::stod(r[column(hc, "fx_N")]), -35);
      EXPECT_DOUBLE_EQ(std::stod(r[column(hc, "nx")]), 1);
      EXPECT_EQ(r[column(hc, "patches")], "1");
      // The centroid in W, and in B (the bit 0.75 mm lower at step 5's end) as radius and height.
      EXPECT_DOUBLE_EQ(std::stod(r[column(hc, "z_mm")]), 19.25);
      EXPECT_DOUBLE_EQ(std::stod(r[column(hc, "radius_mm")]), 5);
      EXPECT_DOUBLE_EQ(std::stod(r[column(hc, "height_mm")]), 20);
    }
  }
  EXPECT_EQ(gauge_rows, 3u);
  EXPECT_TRUE(body_seen);
}

// A step the engine moved through without measuring it (the exact engine's warm-up) keeps its
// time and pose; what would have been measured is left blank, not written as zeros.
TEST(Results, StepsTheEngineDidNotMeasureAreLeftBlank) {
  RotaryCase c;
  c.run.steps[0].interactions.recorded = false;  // a warm-up step, the gauge's deepest contact
  TempDir dir;
  write_results(dir.path().string(), c.run_case, c.run, c.timing);
  const auto steps = parse_csv(read_text(dir.path() / "steps.csv"));
  const auto& h = steps[0];
  ASSERT_EQ(steps[1].size(), h.size());
  EXPECT_EQ(steps[1][column(h, "step")], "0");
  EXPECT_DOUBLE_EQ(std::stod(steps[1][column(h, "z_mm")]), -dt);
  for (std::size_t i = column(h, "wob_N"); i < h.size(); ++i) EXPECT_EQ(steps[1][i], "") << h[i];
  EXPECT_DOUBLE_EQ(std::stod(steps[2][column(h, "wob_N")]), 2000);  // step 1, recorded

  const auto cutters = parse_csv(read_text(dir.path() / "cutters.csv"));
  const auto& hc = cutters[0];
  for (const std::size_t row : {1, 2}) {  // step 0's two cutters
    ASSERT_EQ(cutters[row].size(), hc.size());
    EXPECT_EQ(cutters[row][column(hc, "cutter")], std::to_string(row));
    for (std::size_t i = column(hc, "volume_mm3"); i < hc.size(); ++i) EXPECT_EQ(cutters[row][i], "") << hc[i];
  }
  const auto contacts = parse_csv(read_text(dir.path() / "contacts.csv"));
  for (std::size_t i = 1; i < contacts.size(); ++i) EXPECT_NE(contacts[i][column(contacts[0], "step")], "0");
}

TEST(Results, SameRunGivesSameBytes) {
  RotaryCase c;
  TempDir dir;
  write_results((dir.path() / "a").string(), c.run_case, c.run, c.timing);
  write_results((dir.path() / "b").string(), c.run_case, c.run, c.timing);
  for (const char* name : {"summary.json", "steps.csv", "cutters.csv", "contacts.csv"})
    EXPECT_EQ(read_text(dir.path() / "a" / name), read_text(dir.path() / "b" / name)) << name;
  EXPECT_EQ(Json::parse(read_text(dir.path() / "a" / "summary.json")), Json(summary_json(c.run_case, c.run, c.timing)));
}

TEST(Results, OlderResultIsReplacedAndNoStagingIsLeft) {
  RotaryCase c;
  TempDir dir;
  write_text(dir.path() / "summary.json", "{\"engine\": \"old\"}");
  write_text(dir.path() / "steps.csv", "old\n");
  write_text(dir.path() / "notes.txt", "mine\n");
  fs::create_directories(dir.path() / ".partial");
  write_text(dir.path() / ".partial" / "steps.csv", "stale\n");  // an interrupted earlier write
  write_results(dir.path().string(), c.run_case, c.run, c.timing);
  EXPECT_EQ(Json::parse(read_text(dir.path() / "summary.json")).at("engine"), "voxel");
  EXPECT_EQ(parse_csv(read_text(dir.path() / "steps.csv")).size(), 1 + step_count);
  std::set<std::string> entries;
  for (const auto& e : fs::directory_iterator(dir.path())) entries.insert(e.path().filename().string());
  EXPECT_EQ(entries, (std::set<std::string>{"summary.json", "steps.csv", "cutters.csv", "contacts.csv", "bit_rubbing.vtp",
                                             "bit_rubbing.ply", "notes.txt"}));
}

TEST(Results, UnwritableFolderIsARunErrorNamingIt) {
  RotaryCase c;
  TempDir dir;
  write_text(dir.path() / "file", "x");
  const fs::path out = dir.path() / "file" / "results";
  try {
    write_results(out.string(), c.run_case, c.run, c.timing);
    FAIL() << "no error";
  } catch (const RunError& e) {
    EXPECT_NE(std::string(e.what()).find(out.string()), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(out / "summary.json"));
}

TEST(Results, FailureAfterStartLeavesNoSummary) {
  // An older result whose cutters.csv cannot be replaced (it is a folder): the write fails
  // after the new steps.csv is in place, and the folder must not look complete.
  RotaryCase c;
  TempDir dir;
  write_text(dir.path() / "summary.json", "{\"engine\": \"old\"}");
  fs::create_directories(dir.path() / "cutters.csv" / "inside");
  try {
    write_results(dir.path().string(), c.run_case, c.run, c.timing);
    FAIL() << "no error";
  } catch (const RunError& e) {
    EXPECT_NE(std::string(e.what()).find("cutters.csv"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(dir.path() / "summary.json"));
  EXPECT_FALSE(fs::exists(dir.path() / ".partial"));
}

}  // namespace
}  // namespace bitsim::core
