// Tests for report/ (`bitsim report`): report.json's numbers against the run they come from,
// recomputed here from the engine's step records, not from summary.json; the page self-contained
// (a policy forbidding every request, no address, the data inside it intact).
#include <cmath>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/base/error.hpp"
#include "core/config/config.hpp"
#include "core/physics/loads.hpp"
#include "core/results/results.hpp"
#include "core/run/case.hpp"
#include "core/run/simulation.hpp"
#include "engines/engine_factory.hpp"
#include "report/report_data.hpp"
#include "report/report_page.hpp"
#include "report/rubbing_view.hpp"
#include "tests/core/test_support.hpp"

namespace bitsim {
namespace {

using Json = nlohmann::ordered_json;

// Case #2's rubbing cutter on the build motion, coarse: a run with cutting, rubbing and a tilt.
struct Reported {
  test::TempDir dir;
  core::Case c{core::load_config(std::string(BITSIM_SOURCE_DIR) + "/examples/case2-substrate-rubbing.json",
                                 {"voxel.size=1", "run.step_deg=6", "run.warmup_revolutions=0.5", "run.revolutions=0.5"})};
  core::RunResult run;
  Json report;

  Reported() {
    const auto engine = engines::make_engine(engines::EngineKind::voxel, c.config());
    run = core::run_simulation(c, *engine);
    core::write_results(dir.path().string(), c, run, core::RunTiming{});
    report = report::report_data({dir.path().string()});
  }
  std::vector<const core::StepResult*> measured() const {
    std::vector<const core::StepResult*> out;
    for (const auto& s : run.steps)
      if (s.measured) out.push_back(&s);
    return out;
  }
};

const Reported& reported() {
  static const Reported r;
  return r;
}

double mean(const std::vector<double>& v) {
  double sum = 0;
  for (double x : v) sum += x;
  return sum / static_cast<double>(v.size());
}

TEST(Report, CutterMeansAreTheRunsOwn) {
  const Reported& r = reported();
  const Json& cutters = r.report["results"][0]["cutters"];
  ASSERT_EQ(cutters.size(), r.c.bit().cutters.size());
  for (std::size_t k = 0; k < cutters.size(); ++k) {
    const int part = r.c.bit().cutter_part(static_cast<int>(k));
    std::vector<double> section;
    for (const core::StepResult* s : r.measured()) section.push_back(s->interactions.parts[part].cut.section_mm2);
    EXPECT_NEAR(cutters[k]["section_mm2"]["mean"].get<double>(), mean(section), 1e-9 * (1 + mean(section))) << k;
    EXPECT_EQ(cutters[k]["id"], r.c.bit().cutters[k].id);
    EXPECT_NEAR(cutters[k]["height_mm"].get<double>(), r.c.bit().cutters[k].height_mm, 1e-12);
  }
}

TEST(Report, BitLoadsOverTimeAreEveryStepsOwn) {
  const Reported& r = reported();
  const Json& loads = r.report["results"][0]["loads"];
  ASSERT_EQ(loads["t_s"].size(), r.run.steps.size());  // fewer than max_series_points: not reduced
  for (std::size_t i = 0; i < r.run.steps.size(); ++i) {
    EXPECT_NEAR(loads["t_s"][i].get<double>(), r.run.steps[i].t1_s, 1e-12);
    // The warm-up's steps only take their rock out (voxel.warmup): their loads are blank.
    if (!r.run.steps[i].interactions.recorded) {
      EXPECT_TRUE(loads["wob_N"][i].is_null()) << i;
      continue;
    }
    EXPECT_NEAR(loads["wob_N"][i].get<double>(), r.run.steps[i].loads.wob_N, 1e-9 * (1 + r.run.steps[i].loads.wob_N));
  }
  EXPECT_FALSE(r.run.steps.front().interactions.recorded);  // the case has a warm-up
  // The warm-up ends at the last step not measured.
  double warmup_end = 0;
  for (const auto& s : r.run.steps)
    if (!s.measured) warmup_end = s.t1_s;
  EXPECT_NEAR(loads["warmup_end_s"].get<double>(), warmup_end, 1e-12);
}

TEST(Report, MetricsFollowTheirFormulas) {
  const Reported& r = reported();
  const Json& metrics = r.report["results"][0]["metrics"];
  std::vector<double> wob, rubbing, mse, side;
  for (const core::StepResult* s : r.measured()) {
    wob.push_back(s->loads.wob_N);
    rubbing.push_back(core::reported_shares(s->loads)[core::rubbing_share_index].wob_N);
    mse.push_back(s->loads.mse_MPa);
    side.push_back(s->loads.side_force_N);
  }
  EXPECT_GT(metrics["rubbing_wob_pct"]["value"].get<double>(), 10);
  EXPECT_NEAR(metrics["rubbing_wob_pct"]["value"].get<double>(), 100 * mean(rubbing) / mean(wob), 1e-9);
  const double epsilon_MPa = r.c.config().resolved["models"]["cutting"]["epsilon"].get<double>();
  EXPECT_NEAR(metrics["mse_over_epsilon"]["value"].get<double>(), mean(mse) / epsilon_MPa, 1e-9);
  // Steerability: the side force along the build direction, per degree of tilt.
  const double tilt_deg = r.c.config().resolved["motion"]["tilt"].get<double>();
  std::vector<double> along;
  for (const core::StepResult* s : r.measured())
    along.push_back(s->loads.side_force_N * std::cos(s->loads.walk_angle_rad));
  EXPECT_NEAR(metrics["steerability_N_per_deg"]["value"].get<double>(), mean(along) / tilt_deg, 1e-6 * mean(side));
  // Uniformity: the spread of the mean sections of the cutters cutting in half the steps or more.
  std::vector<double> means;
  for (std::size_t k = 0; k < r.c.bit().cutters.size(); ++k) {
    const int part = r.c.bit().cutter_part(static_cast<int>(k));
    std::vector<double> section;
    int idle = 0;
    for (const core::StepResult* s : r.measured()) {
      section.push_back(s->interactions.parts[part].cut.section_mm2);
      if (!(s->interactions.parts[part].cut.removed_volume_mm3 > 0)) ++idle;
    }
    if (mean(section) > 0 && 2 * idle <= static_cast<int>(section.size())) means.push_back(mean(section));
  }
  double squares = 0;
  for (double m : means) squares += (m - mean(means)) * (m - mean(means));
  EXPECT_NEAR(metrics["cutter_section_cv"]["value"].get<double>(),
              std::sqrt(squares / static_cast<double>(means.size())) / mean(means), 1e-9);
  for (const auto& [name, m] : metrics.items()) EXPECT_FALSE(m["formula"].get<std::string>().empty()) << name;
}

TEST(Report, RubbingPartsAndTheirShareOfStepsInContact) {
  const Reported& r = reported();
  bool substrate = false;
  ASSERT_FALSE(r.report["results"][0]["rubbing"].empty());
  for (const Json& part : r.report["results"][0]["rubbing"]) {
    substrate = substrate || part["part"] == "substrate_b1_02";
    int index = -1;
    for (std::size_t p = 0; p < r.c.bit().parts.size(); ++p)
      if (r.c.bit().parts[p].name == part["part"]) index = static_cast<int>(p);
    ASSERT_GE(index, 0);
    int in_contact = 0;
    for (const core::StepResult* s : r.measured()) in_contact += s->interactions.parts[index].contact.area_mm2 > 0;
    EXPECT_NEAR(part["contact_pct"].get<double>(), 100.0 * in_contact / static_cast<double>(r.measured().size()), 1e-9)
        << part["part"];
    if (part["part"] == "substrate_b1_02") {
      EXPECT_GT(in_contact, 0);
    }
  }
  EXPECT_TRUE(substrate);
}

// The 3D view: the bit's own facets in order, each contact facet's share of the measured steps
// in contact counted here from the step records, and each part's rubbing work against its
// friction force times the sliding distance of its patch's centroid.
TEST(Report, TheRubbingViewHoldsEachFacetsTimeInContact) {
  const Reported& r = reported();
  const Json& view = r.report["results"][0]["rubbing_view"];
  ASSERT_TRUE(view.is_object());
  const core::Bit& bit = r.c.bit();
  ASSERT_EQ(view["parts"].size(), bit.parts.size());
  std::size_t first_triangle = 0, first_vertex = 0, contact_facets = 0;
  double work_seen_J = 0;
  for (std::size_t p = 0; p < bit.parts.size(); ++p) {
    const core::Part& part = bit.parts[p];
    EXPECT_EQ(view["parts"][p]["name"], part.name);
    EXPECT_EQ(view["parts"][p]["contact_part"].get<bool>(), !core::removes_rock(part.role)) << part.name;
    const core::Vec3& v0 = part.mesh.vertices[part.mesh.triangles[0][0]];
    const std::size_t corner = view["triangles"][3 * first_triangle].get<std::size_t>();
    for (int k = 0; k < 3; ++k)
      EXPECT_NEAR(view["positions"][3 * corner + k].get<double>(), v0[k], 0.5 * report::view_rounding_mm) << part.name;
    if (!core::removes_rock(part.role)) {
      std::vector<int> steps_in_contact(part.mesh.triangles.size(), 0);
      double work_J = 0;
      for (const core::StepResult* s : r.measured()) {
        for (const core::FacetContact& f : s->interactions.parts[p].contact.facets) steps_in_contact[f.facet] += f.area_mm2 > 0;
        const core::ContactRecord& c = s->interactions.parts[p].contact;
        if (c.area_mm2 <= 0) continue;
        const core::Vec3 n = c.normal.normalized();
        const core::Vec3 sliding = c.velocity_mm_s - c.velocity_mm_s.dot(n) * n;
        work_J += s->forces[p].tangential_N * sliding.norm() * (s->t1_s - s->t0_s) / 1000;
      }
      double view_work = 0;
      for (std::size_t t = 0; t < part.mesh.triangles.size(); ++t) {
        const double expected = 100.0 * steps_in_contact[t] / static_cast<double>(r.measured().size());
        EXPECT_NEAR(view["contact_share_pct"][first_triangle + t].get<double>(), expected, 0.005 + 1e-9) << part.name << " " << t;
        view_work += view["rubbing_work_J"][first_triangle + t].get<double>();
        contact_facets += steps_in_contact[t] > 0;
      }
      EXPECT_NEAR(view_work, work_J, 0.02 * work_J + 1e-9) << part.name;
      work_seen_J += work_J;
    }
    first_triangle += part.mesh.triangles.size();
    first_vertex += part.mesh.vertices.size();
  }
  EXPECT_GT(work_seen_J, 0);  // the substrate rubs: not a check of zeros
  EXPECT_EQ(view["part"].size(), first_triangle);
  EXPECT_EQ(view["positions"].size(), 3 * first_vertex);
  EXPECT_GT(contact_facets, 0u);
}

// Each cutter's row of the swing map holds its section at each measured step (not reduced here).
TEST(Report, TheSwingMapHoldsEveryCuttersSection) {
  const Reported& r = reported();
  const Json& swing = r.report["results"][0]["swing"];
  const auto measured = r.measured();
  ASSERT_EQ(swing["t_s"].size(), measured.size());
  for (std::size_t k = 0; k < r.c.bit().cutters.size(); ++k) {
    EXPECT_EQ(swing["cutters"][k], r.c.bit().cutters[k].id);
    const int part = r.c.bit().cutter_part(static_cast<int>(k));
    for (std::size_t j = 0; j < measured.size(); ++j)
      EXPECT_NEAR(swing["section_mm2"][k][j].get<double>(), measured[j]->interactions.parts[part].cut.section_mm2, 1e-9)
          << k << ", " << j;
  }
}

// The walk angle's circular mean and spread, against the steps' own angles.
TEST(Report, TheWalkAngleIsCircular) {
  const Reported& r = reported();
  double s = 0, c = 0;
  int n = 0;
  for (const core::StepResult* step : r.measured())
    if (step->loads.side_force_N > 0) {
      s += std::sin(step->loads.walk_angle_rad);
      c += std::cos(step->loads.walk_angle_rad);
      ++n;
    }
  const Json& walk = r.report["results"][0]["dynamic"]["walk_angle"];
  EXPECT_NEAR(walk["mean_deg"].get<double>(), std::atan2(s, c) * 180 / M_PI, 1e-6);
  EXPECT_NEAR(walk["spread_deg"].get<double>(), std::sqrt(-2 * std::log(std::hypot(s, c) / n)) * 180 / M_PI, 1e-6);
}

// A name that would end the data's element or open a comment in it leaves the page whole.
TEST(Report, NoNameCanBreakThePage) {
  Json data = reported().report;
  data["results"][0]["header"]["folder"] = "a</script><!--<script>x<!--bitsim:script-->";
  const std::string page = report::report_page(data);
  const std::string open = "<script id=\"bitsim-data\" type=\"application/json\">";
  const auto from = page.find(open) + open.size();
  const auto to = page.find("</script>", from);
  EXPECT_EQ(Json::parse(page.substr(from, to - from)), data);
  EXPECT_EQ(page.find("a</script>"), std::string::npos);
}

TEST(Report, ThePageIsSelfContained) {
  const std::string page = report::report_page(reported().report);
  EXPECT_NE(page.find("Content-Security-Policy\" content=\"default-src 'none';"), std::string::npos);
  EXPECT_EQ(page.find("http://"), std::string::npos);
  // three.js's namespace name stays whole, as two joined literals.
  EXPECT_NE(page.find("\"http:/\" + \"/www.w3.org/1999/xhtml\""), std::string::npos);
  EXPECT_EQ(page.find("https://"), std::string::npos);
  EXPECT_EQ(page.find("<!--bitsim:"), std::string::npos);
  // The data sits whole inside its script element.
  const std::string open = "<script id=\"bitsim-data\" type=\"application/json\">";
  const auto from = page.find(open) + open.size();
  const auto to = page.find("</script>", from);
  const Json inside = Json::parse(page.substr(from, to - from));
  EXPECT_EQ(inside, reported().report);
}

// A sweep folder whose sweep.csv has the swept `keys`, then sweep.csv's columns, and `rows`.
void write_sweep(const test::TempDir& dir, const std::string& keys, const std::string& rows) {
  { std::ofstream(dir.path() / "sweep.json") << "{}"; }
  std::ofstream(dir.path() / "sweep.csv")
      << "set," << keys << ","
      << "status,doc_per_rev_mm,wob_N_mean,tob_Nm_mean,side_force_N_mean,mse_MPa_mean,aggressiveness_mean,"
         "imbalance_pct_mean,rubbing_wob_pct,blade_max_area_mm2,blade_max_penetration_mm,blade_wob_pct,"
         "gauge_max_area_mm2,gauge_max_penetration_mm,gauge_wob_pct,substrate_max_area_mm2,"
         "substrate_max_penetration_mm,substrate_wob_pct,body_max_area_mm2,body_max_penetration_mm,body_wob_pct,flags\n"
      << rows;
}

// A sweep of ROP and RPM: one rubbing curve per RPM, its points in order of depth of cut, the
// largest contact area the largest of the roles' areas.
TEST(Report, ASweepGivesOneRubbingCurvePerRPM) {
  const test::TempDir dir;
  write_sweep(dir, "motion.rpm,motion.rop",
              "1,60,20,ok,5.56,1,1,1,1,1,1,30,7,0.5,20,2,0.1,10,0,0,0,0,0,0,3\n"
              "2,60,10,ok,2.78,1,1,1,1,1,1,0,0,0,0,1,0.1,0,0,0,0,0,0,0,3\n"
              "3,120,20,ok,2.78,1,1,1,1,1,1,5,1,0.2,1,0,0,0,9,0.3,4,0,0,0,3\n"
              "4,120,10,failed,,,,,,,,,,,,,,,,,,,,,\n");
  const Json s = report::report_data({dir.path().string()})["sweeps"][0];
  EXPECT_EQ(s["keys"], Json::array({"motion.rpm", "motion.rop"}));
  ASSERT_EQ(s["rows"].size(), 4u);
  ASSERT_EQ(s["curves"].size(), 2u);
  const Json& rpm60 = s["curves"][0];
  EXPECT_EQ(s["x"], "doc_per_rev_mm");
  EXPECT_EQ(rpm60["label"], "motion.rpm = 60");
  ASSERT_EQ(rpm60["points"].size(), 2u);
  EXPECT_EQ(rpm60["points"][0]["set"], "2");  // the smaller depth of cut first
  EXPECT_DOUBLE_EQ(rpm60["points"][0]["largest_contact_area_mm2"].get<double>(), 1);
  EXPECT_DOUBLE_EQ(rpm60["points"][1]["largest_contact_area_mm2"].get<double>(), 7);
  EXPECT_DOUBLE_EQ(rpm60["points"][1]["rubbing_wob_pct"].get<double>(), 30);
  const Json& rpm120 = s["curves"][1];
  ASSERT_EQ(rpm120["points"].size(), 1u);  // the failed set has no point
  EXPECT_DOUBLE_EQ(rpm120["points"][0]["largest_contact_area_mm2"].get<double>(), 9);
}

// A sweep of neither ROP nor RPM: its curves run along its first key.
TEST(Report, ASweepOfAnotherKeyRunsAlongIt) {
  const test::TempDir dir;
  write_sweep(dir, "bit.cutters.0.back_rake",
              "1,10,ok,2.78,1,1,1,1,1,1,0,0,0,0,0,0,0,0,0,0,0,0,0,3\n"
              "2,0,ok,2.78,1,1,1,1,1,1,37,0,0,0,0,0,0,16,0.2,37,0,0,0,3\n");
  const Json s = report::report_data({dir.path().string()})["sweeps"][0];
  EXPECT_EQ(s["x"], "bit.cutters.0.back_rake");
  ASSERT_EQ(s["curves"].size(), 1u);
  EXPECT_EQ(s["curves"][0]["label"], "all sets");
  EXPECT_DOUBLE_EQ(s["curves"][0]["points"][0]["x"].get<double>(), 0);
  EXPECT_DOUBLE_EQ(s["curves"][0]["points"][0]["largest_contact_area_mm2"].get<double>(), 16);
}

TEST(Report, AFolderThatIsNoResultIsRefusedNamingIt) {
  const test::TempDir empty;
  try {
    report::report_data({empty.path().string()});
    FAIL() << "accepted";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find(empty.path().string() + ": not a complete results folder (no summary.json)"),
              std::string::npos);
  }
}

}  // namespace
}  // namespace bitsim
