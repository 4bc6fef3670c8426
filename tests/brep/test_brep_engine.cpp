// The exact engine against the closed forms of docs/validation.md, on small cases so the
// suite stays fast.
#include "brep/brep_engine.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <optional>

#include <gtest/gtest.h>

#include "brep/initial_rock.hpp"
#include "core/bit/bit_source.hpp"
#include "core/mesh/mesh_io.hpp"
#include "core/physics/closed_forms.hpp"
#include "core/config/config.hpp"
#include "core/base/error.hpp"
#include "core/bit/profile.hpp"
#include "core/run/run_reach.hpp"
#include "core/run/simulation.hpp"
#include "core/base/units.hpp"
#include "tests/core/test_support.hpp"

namespace bitsim::brep {
namespace {

struct SimulatedCase {
  core::Config config;
  core::Bit bit;
  std::unique_ptr<core::Motion> motion;
  core::RunResult result;
  BrepWork work;
  double measured_volume = 0;
  double measured_time = 0;
  double rock_length_mm = 0;  ///< of a flat block, along X
};

SimulatedCase simulate(const std::vector<std::string>& overrides,
                       const std::optional<RegionOfInterest>& region = std::nullopt,
                       const std::function<void(core::Bit&)>& edit = {}) {
  SimulatedCase r;
  r.config = core::resolve_config(nlohmann::json::object(), "test", overrides);
  r.bit = core::load_bit(r.config.bit);
  if (edit) edit(r.bit);
  r.motion = core::make_motion(r.config.motion, r.bit);
  BrepEngine engine = region ? BrepEngine(r.config.brep, *region) : BrepEngine(r.config.brep);
  const core::Case in(r.config, r.bit, core::make_motion(r.config.motion, r.bit));
  r.result = core::run_simulation(in, engine);
  r.work = engine.brep_work();
  const core::Box block =
      core::flat_rock_block(r.bit, *r.motion, core::run_reach(r.bit, *r.motion, r.result.schedule.times_s.back()));
  r.rock_length_mm = block.max.x() - block.min.x();
  for (const auto& s : r.result.steps) {
    if (!s.measured) continue;
    r.measured_time += s.t1_s - s.t0_s;
    for (const auto& i : s.interactions.parts) r.measured_volume += i.cut.removed_volume_mm3;
  }
  std::printf("brep: %zu windows, %zu sweeps (%zu hulls), %zu removals; solids %.2f s, removal %.2f s, "
              "chips %.2f s, rounding %.2f s, contacts %.2f s; rock %zu faces, %zu vertices left exact\n",
              r.work.windows, r.work.sweeps, r.work.hull_sweeps, r.work.removals, r.work.sweeps_s, r.work.removal_s,
              r.work.chips_s, r.work.settle_s, r.work.contacts_s,
              r.work.rock_faces.empty() ? 0 : r.work.rock_faces.back(), r.work.exact_vertices);
  return r;
}

// The section a convex part sweeps moving along X below Z = 0: its outline seen along X (the
// convex hull of its vertices' (y, z)) clipped to z <= 0.
double swept_section(const core::TriangleMesh& part, const core::Pose& pose) {
  std::vector<core::Vec2> points;
  for (const core::Vec3& v : part.vertices) {
    const core::Vec3 w = pose.apply(v);
    points.emplace_back(w.y(), w.z());
  }
  std::sort(points.begin(), points.end(), [](const auto& a, const auto& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
  const auto cross = [](const core::Vec2& o, const core::Vec2& a, const core::Vec2& b) {
    return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x();
  };
  std::vector<core::Vec2> hull;  // Andrew's monotone chain, counter-clockwise
  for (int pass = 0; pass < 2; ++pass) {
    const std::size_t base = hull.size();
    for (const core::Vec2& p : points) {
      while (hull.size() >= base + 2 && cross(hull[hull.size() - 2], hull.back(), p) <= 0) hull.pop_back();
      hull.push_back(p);
    }
    hull.pop_back();
    std::reverse(points.begin(), points.end());
  }
  std::vector<core::Vec2> clipped;
  for (std::size_t i = 0; i < hull.size(); ++i) {
    const core::Vec2 &p = hull[i], &q = hull[(i + 1) % hull.size()];
    if (p.y() <= 0) clipped.push_back(p);
    if ((p.y() < 0) != (q.y() < 0)) clipped.push_back(p + (q - p) * (p.y() / (p.y() - q.y())));
  }
  double area = 0;
  for (std::size_t i = 0; i < clipped.size(); ++i) area += cross(core::Vec2::Zero(), clipped[i], clipped[(i + 1) % clipped.size()]);
  return 0.5 * std::abs(area);
}

// A straight pass through a block: every step in the block removes the faceted table's swept
// section times its travel, exactly; the section is within the faceting of the circle's.
TEST(BrepEngine, StraightCutSections) {
  for (const double rake : {0.0, 20.0}) {
    const SimulatedCase r =
        simulate({"bit.template=single-cutter", "bit.cutter.back_rake=" + std::to_string(rake), "bit.cutter.chamfer=0",
                  "motion.type=linear", "motion.depth=2", "motion.length=6", "rock.initial=flat"});
    const core::Part& table = r.bit.parts.at(r.bit.cutter_part(0));
    const double polygon = swept_section(table.mesh, r.motion->pose(0));
    const double circle = core::straight_cut_section(0.5 * r.bit.cutters[0].design.diameter_mm, 2.0, rake * core::deg);
    double most = 0;
    for (const auto& s : r.result.steps) most = std::max(most, s.interactions.parts.at(r.bit.cutter_part(0)).cut.section_mm2);
    // Every step cut by the table's whole section is 2 mm deep: its groove's bottom 2 mm below
    // the flat top, measured along the normals of the groove's facets, which lean from the
    // vertical by up to half the table polygon's angle (its sagitta is brep.tolerance).
    const double half_facet = std::acos(1 - r.config.brep.tolerance_mm / (0.5 * r.bit.cutters[0].design.diameter_mm));
    int engaged = 0;
    for (const auto& s : r.result.steps) {
      const core::CutRecord& cut = s.interactions.parts.at(r.bit.cutter_part(0)).cut;
      if (cut.section_mm2 < (1 - 1e-6) * most) continue;
      EXPECT_GE(cut.depth_mm, 2.0 - 1e-9) << "step " << s.index;
      EXPECT_LE(cut.depth_mm, 2.0 / std::cos(half_facet) + 1e-9) << "step " << s.index;
      ++engaged;
    }
    EXPECT_GT(engaged, 3);
    std::printf("rake %.0f: section %.12f, polygon %.12f, circle %.4f (%.3f %%)\n", rake, most, polygon, circle,
                100 * (polygon / circle - 1));
    EXPECT_NEAR(most, polygon, 1e-9 * polygon);
    EXPECT_NEAR(polygon, circle, 0.005 * circle);
    // The whole pass: the section times the block's length.
    EXPECT_NEAR(r.measured_volume, polygon * r.rock_length_mm, 1e-9 * r.measured_volume);
  }
}

}  // namespace
}  // namespace bitsim::brep

namespace bitsim::brep {
namespace {

// The rock a part turning about Z and advancing p per revolution removes per revolution, once
// steady: at radius r the part reaches the helical heights zeta = z + p phi / 2 pi of its points
// at that radius (phi their azimuth), an interval of some length h(r); each revolution lowers
// the hole there by p where h >= p, and by h where the part is thinner than p (at the edges of
// its radial reach it leaves a helical ridge). So V = integral of 2 pi r min(p, h(r)) dr — the
// annulus times p where the part is thick everywhere. h from points on the part's surface, where
// the extremes of a convex part's slice lie, in radial bins.
double helix_removal_per_revolution(const core::TriangleMesh& part, double p) {
  const double bin = 0.005, spacing = 0.01;
  const auto [r_min, r_max] = core::radial_extent(part);
  const int bins = static_cast<int>(std::ceil((r_max - r_min) / bin));
  std::vector<double> lo(bins, 1e300), hi(bins, -1e300);
  for (std::size_t t = 0; t < part.triangles.size(); ++t) {
    const core::Vec3 &a = part.vertices[part.triangles[t][0]], &b = part.vertices[part.triangles[t][1]],
                     &c = part.vertices[part.triangles[t][2]];
    const int n = 1 + static_cast<int>(std::max({(b - a).norm(), (c - a).norm(), (c - b).norm()}) / spacing);
    for (int i = 0; i <= n; ++i)
      for (int j = 0; i + j <= n; ++j) {
        const core::Vec3 x = a + (b - a) * (double(i) / n) + (c - a) * (double(j) / n);
        const double r = std::hypot(x.x(), x.y());
        const int k = std::clamp(static_cast<int>((r - r_min) / bin), 0, bins - 1);
        const double zeta = x.z() + p * std::atan2(x.y(), x.x()) / (2 * core::pi);
        lo[k] = std::min(lo[k], zeta);
        hi[k] = std::max(hi[k], zeta);
      }
  }
  double volume = 0;
  for (int k = 0; k < bins; ++k) {
    const double r0 = r_min + k * bin, r1 = std::min(r_max, r0 + bin);
    if (hi[k] >= lo[k]) volume += core::pi * (r1 * r1 - r0 * r0) * std::min(p, hi[k] - lo[k]);
  }
  return volume;
}

// Single-cutter helix: the measured revolution (after one of warm-up) removes what the part's
// helical sweep does (above), the circles of its path faceted as the substeps' chords (inscribed
// polygons: sin(a)/a of their area for substeps of angle a).
TEST(BrepEngine, SingleCutterHelixConservesVolume) {
  const SimulatedCase r = simulate({"bit.template=single-cutter", "run.step_deg=6", "brep.tolerance=0.05"});
  const core::TriangleMesh& table = r.bit.parts.at(r.bit.cutter_part(0)).mesh;
  const auto [r_min, r_max] = core::radial_extent(table);
  const double p = std::get<core::HelixOptions>(r.config.motion).rop_mm_s * 2 * core::pi / std::get<core::HelixOptions>(r.config.motion).rotation_rate_rad_s;
  const double revs = r.measured_time * std::get<core::HelixOptions>(r.config.motion).rotation_rate_rad_s / (2 * core::pi);
  const double a = r.config.run.step_rad / r.result.steps.front().substeps;
  const double annulus = core::pi * (r_max * r_max - r_min * r_min) * p;
  const double expected = std::sin(a) / a * helix_removal_per_revolution(table, p) * revs;
  std::printf("single cutter: %.3f mm3 expected %.3f (%.4f %%); the full annulus %.3f\n", r.measured_volume,
              expected, 100 * (r.measured_volume / expected - 1), annulus * revs);
  EXPECT_NEAR(r.measured_volume, expected, 0.001 * expected);
}

// The single cutter's bit with a twin of its cutter a third of a turn counter-clockwise of it.
void add_twin(core::Bit& bit) {
  const core::Mat3 third = Eigen::AngleAxisd(2 * core::pi / 3, core::Vec3::UnitZ()).toRotationMatrix();
  const core::Pose turn = core::Pose::from(third, core::Vec3::Zero());
  core::Cutter twin = bit.cutters.at(0);
  twin.id = 2;
  twin.angular_position_rad += 2 * core::pi / 3;
  twin.face_centre = turn.apply(twin.face_centre);
  twin.axis = turn.rotate(twin.axis);
  bit.cutters.push_back(twin);
  const std::size_t parts = bit.parts.size();
  for (std::size_t p = 0; p < parts; ++p) {
    if (bit.parts[p].cutter != 0) continue;
    core::Part part = bit.parts[p];
    part.name += "_twin";
    part.cutter = 1;
    part.mesh = core::transformed(part.mesh, turn);
    for (core::TriangleMesh& piece : part.convex_pieces) piece = core::transformed(piece, turn);
    bit.parts.push_back(part);
  }
}

// The single cutter and a twin a third of a turn from it, in one groove. The bit turns
// clockwise seen from above (about -z), so the twin, 120 degrees counter-clockwise of the
// cutter, passes each point a third of a turn after it: it cuts the rock the cutter left a
// third of a pitch above its own path, as one cutter of pitch p / 3 does each revolution, and
// the cutter the rock the twin left two thirds of a pitch above. Within a window their sweeps
// keep apart and are taken out of the rock together, each chip told to its own cutter.
TEST(BrepEngine, TwinCuttersInOneGrooveEachCutWhatTheOtherLeft) {
  const SimulatedCase r =
      simulate({"bit.template=single-cutter", "run.step_deg=6", "brep.tolerance=0.05"}, std::nullopt, add_twin);
  ASSERT_EQ(r.bit.cutters.size(), 2u);
  const core::TriangleMesh& table = r.bit.parts.at(r.bit.cutter_part(0)).mesh;
  const double p = std::get<core::HelixOptions>(r.config.motion).rop_mm_s * 2 * core::pi / std::get<core::HelixOptions>(r.config.motion).rotation_rate_rad_s;
  const double revs = r.measured_time * std::get<core::HelixOptions>(r.config.motion).rotation_rate_rad_s / (2 * core::pi);
  const double a = r.config.run.step_rad / r.result.steps.front().substeps;
  const double expected[2] = {std::sin(a) / a * helix_removal_per_revolution(table, 2 * p / 3) * revs,
                              std::sin(a) / a * helix_removal_per_revolution(table, p / 3) * revs};
  double removed[2] = {0, 0};
  for (const auto& s : r.result.steps)
    if (s.measured)
      for (int c = 0; c < 2; ++c) removed[c] += s.interactions.parts.at(r.bit.cutter_part(c)).cut.removed_volume_mm3;
  std::printf("cutter %.3f mm3, expected %.3f (%.4f %%); twin %.3f, expected %.3f (%.4f %%)\n", removed[0],
              expected[0], 100 * (removed[0] / expected[0] - 1), removed[1], expected[1],
              100 * (removed[1] / expected[1] - 1));
  for (int c = 0; c < 2; ++c) EXPECT_NEAR(removed[c], expected[c], 0.001 * expected[c]) << "cutter " << c + 1;
  EXPECT_LT(r.work.removals, r.work.sweeps);  // the twins' sweeps went together
}

// A region of interest: the half space x >= 0 (a box through the axis) over the measured
// revolution. Once steady, a revolution deepens the hole's helical pattern by a pitch, and the
// rock it removes in a half space through the axis is half the whole: the poses of a revolution
// come in pairs half a turn apart (30 steps of 6 degrees), which trade the half space for the
// other. So the region's run, which keeps only the rock in the box, replays the warm-up there
// and measures only the revolution, removes half of what the whole run does over it.
TEST(BrepEngine, ARegionOfInterestRemovesItsShareOfTheHelix) {
  const std::vector<std::string> single{"bit.template=single-cutter", "run.step_deg=6", "brep.tolerance=0.05"};
  const SimulatedCase whole = simulate(single);
  const double reach = 200;  // mm, beyond the bit
  RegionOfInterest half;
  half.box.extend(core::Vec3(0, -reach, -reach));
  half.box.extend(core::Vec3(reach, reach, reach));
  double warmup_end = 0;
  for (const auto& s : whole.result.steps)
    if (!s.measured) warmup_end = s.t1_s;
  half.t0_s = warmup_end;
  half.t1_s = whole.result.steps.back().t1_s;
  const SimulatedCase region = simulate(single, half);
  std::printf("half space: %.4f mm3 of %.4f (%.6f)\n", region.measured_volume, whole.measured_volume,
              region.measured_volume / whole.measured_volume);
  EXPECT_NEAR(region.measured_volume, 0.5 * whole.measured_volume, 1e-4 * whole.measured_volume);
  EXPECT_GT(region.work.skipped_sweeps, 0u);  // the cutter's sweeps over the other half
  // Nothing is measured outside the time window.
  for (const auto& s : region.result.steps) {
    if (s.t1_s > half.t0_s) continue;
    for (const auto& i : s.interactions.parts) EXPECT_FALSE(i.active());
  }
}

// By default (brep.warmup=remove) a warm-up only takes its rock out: its steps come back
// unrecorded, and the measured steps as when the warm-up is measured too, the rock they cut
// being the same.
TEST(BrepEngine, AWarmUpOnlyTakesItsRockOut) {
  const std::vector<std::string> single{"bit.template=single-cutter", "run.step_deg=6", "brep.tolerance=0.05",
                                        "run.revolutions=0.2"};
  const SimulatedCase removing = simulate(single);
  std::vector<std::string> measuring_options = single;
  measuring_options.push_back("brep.warmup=measure");
  const SimulatedCase measuring = simulate(measuring_options);
  ASSERT_EQ(removing.result.steps.size(), measuring.result.steps.size());
  const std::size_t table = static_cast<std::size_t>(removing.bit.cutter_part(0));
  double warmup_volume = 0;
  for (std::size_t k = 0; k < removing.result.steps.size(); ++k) {
    const core::StepResult& a = removing.result.steps[k];
    const core::StepResult& b = measuring.result.steps[k];
    EXPECT_EQ(a.interactions.recorded, a.measured) << "step " << k;
    EXPECT_TRUE(b.interactions.recorded) << "step " << k;
    if (!a.measured) {
      for (const auto& i : a.interactions.parts) EXPECT_FALSE(i.active()) << "step " << k;
      warmup_volume += b.interactions.parts[table].cut.removed_volume_mm3;
      continue;
    }
    for (std::size_t p = 0; p < a.interactions.parts.size(); ++p) {
      const core::Interaction &x = a.interactions.parts[p], &y = b.interactions.parts[p];
      EXPECT_NEAR(x.cut.removed_volume_mm3, y.cut.removed_volume_mm3, 1e-9 * (1 + y.cut.removed_volume_mm3));
      EXPECT_NEAR(x.cut.depth_mm, y.cut.depth_mm, 1e-9);
      EXPECT_NEAR(x.contact.overlap_volume_mm3, y.contact.overlap_volume_mm3,
                  1e-9 * (1 + y.contact.overlap_volume_mm3));
    }
  }
  std::printf("measured %.6f mm3 either way (%.6f); the warm-up, measured, %.3f mm3\n", removing.measured_volume,
              measuring.measured_volume, warmup_volume);
  EXPECT_GT(removing.measured_volume, 0);
  EXPECT_GT(warmup_volume, removing.measured_volume);  // a revolution against a fifth of one
  EXPECT_LT(removing.work.chips_s + removing.work.contacts_s, measuring.work.chips_s + measuring.work.contacts_s);
}

// A region of interest that names a part measures that part alone: the twin's chips as in the
// whole run, nothing of the cutter before it, whose sweeps still take their rock out first.
TEST(BrepEngine, ARegionOfInterestWithAPartMeasuresItAlone) {
  const std::vector<std::string> twins{"bit.template=single-cutter", "run.step_deg=6", "brep.tolerance=0.05",
                                       "run.revolutions=0.2"};
  const SimulatedCase whole = simulate(twins, std::nullopt, add_twin);
  const std::size_t cutter = static_cast<std::size_t>(whole.bit.cutter_part(0));
  const std::size_t twin = static_cast<std::size_t>(whole.bit.cutter_part(1));
  // A box about the tables' annulus, down past where the run takes them (1.2 pitches of 2.8 mm).
  const core::TriangleMesh& table = whole.bit.parts[cutter].mesh;
  const double reach = core::radial_extent(table).second + 1;
  const core::Box table_box = core::bounding_box(table);
  RegionOfInterest everywhere;
  everywhere.box.extend(core::Vec3(-reach, -reach, table_box.min.z() - 5));
  everywhere.box.extend(core::Vec3(reach, reach, table_box.max.z() + 1));
  for (const auto& s : whole.result.steps)
    if (!s.measured) everywhere.t0_s = s.t1_s;
  everywhere.t1_s = whole.result.steps.back().t1_s;
  everywhere.parts = {whole.bit.parts[twin].name};
  const SimulatedCase region = simulate(twins, everywhere, add_twin);
  double twin_volume = 0, cutter_volume = 0;
  for (std::size_t k = 0; k < whole.result.steps.size(); ++k) {
    const core::StepResult& s = region.result.steps[k];
    if (!whole.result.steps[k].measured) continue;
    const double expected = whole.result.steps[k].interactions.parts[twin].cut.removed_volume_mm3;
    EXPECT_NEAR(s.interactions.parts[twin].cut.removed_volume_mm3, expected, 1e-9 * (1 + expected)) << "step " << k;
    EXPECT_FALSE(s.interactions.parts[cutter].active()) << "step " << k;
    twin_volume += expected;
    cutter_volume += whole.result.steps[k].interactions.parts[cutter].cut.removed_volume_mm3;
  }
  std::printf("twin %.4f mm3 (the cutter before it %.4f, not measured in the region)\n", twin_volume, cutter_volume);
  EXPECT_GT(twin_volume, 0);
  EXPECT_GT(cutter_volume, 0);

  everywhere.parts = {"no_such_part"};
  EXPECT_THROW(simulate(twins, everywhere, add_twin), core::InputError);
}

// A piece whose chips are not wanted has its window's sweeps united and taken out at once: the
// default bit's central table (cutter_b1_01), swept as hulls (4 a window here), in a region
// about the axis that measures cutter_b3_01 alone, beside the same region measuring every part
// (the table's hulls then taken out one by one, each chip cut into the steps'). The cutter's
// chips are the same either way: the table takes the same rock before it.
TEST(BrepEngine, SweepsWhoseChipsAreNotWantedGoOutUnited) {
  const std::vector<std::string> centre_cut{"run.warmup_revolutions=0", "run.revolutions=0.2", "run.step_deg=6",
                                            "brep.tolerance=0.05"};
  RegionOfInterest centre;
  centre.box.extend(core::Vec3(-16, -16, -20));
  centre.box.extend(core::Vec3(16, 16, 5));
  centre.t0_s = 0;
  centre.t1_s = 1;
  const SimulatedCase every_part = simulate(centre_cut, centre);
  centre.parts = {"cutter_b3_01"};
  const SimulatedCase one_part = simulate(centre_cut, centre);
  std::size_t part = 0;
  while (every_part.bit.parts[part].name != centre.parts.front()) ++part;
  double volume = 0;
  for (std::size_t k = 0; k < every_part.result.steps.size(); ++k) {
    const double expected = every_part.result.steps[k].interactions.parts[part].cut.removed_volume_mm3;
    EXPECT_NEAR(one_part.result.steps[k].interactions.parts[part].cut.removed_volume_mm3, expected,
                1e-9 * (1 + expected))
        << "step " << k;
    volume += expected;
  }
  std::printf("cutter_b3_01: %.4f mm3 in the region; %zu removals with every part measured, %zu with it alone\n",
              volume, every_part.work.removals, one_part.work.removals);
  EXPECT_GT(volume, 1.0);
  EXPECT_GT(every_part.work.hull_sweeps, every_part.work.windows);  // the table: several hulls a window
  EXPECT_LT(one_part.work.removals, every_part.work.removals);  // the hulls of a window in one
}

// The engine as run_simulation() drives it, without its look-ahead: each window's sweeps built
// when the window comes.
class WithoutLookAhead final : public core::Engine {
public:
  explicit WithoutLookAhead(BrepEngine& engine) : engine_(engine) {}
  std::string name() const override { return engine_.name(); }
  double sagitta_tolerance_mm() const override { return engine_.sagitta_tolerance_mm(); }
  void start(const core::Bit& bit, const core::RockOptions& rock, const core::Motion& motion,
             const core::RunReach& reach) override {
    engine_.start(bit, rock, motion, reach);
  }
  core::StepInteractions advance(const core::StepSpan& span) override { return engine_.advance(span); }
  std::size_t window_steps(const core::Motion& motion, const core::Schedule& schedule) const override {
    return engine_.window_steps(motion, schedule);
  }
  std::vector<core::StepInteractions> advance_window(const std::vector<core::StepSpan>& window) override {
    return engine_.advance_window(window);
  }
  core::TriangleMesh rock_surface() const override { return engine_.rock_surface(); }

private:
  BrepEngine& engine_;
};

// The sweeps built ahead (look_ahead(), while the window before runs) are the ones built when
// their window comes: the records are the same to 1e-12 of themselves (two runs without it
// differ in their last digits too: what both cores do finishes in a different order from run
// to run, a step's chip pieces summed so, and points evaluated exactly on one core before or
// after the rock's rounding reads their intervals on the other).
TEST(BrepEngine, SweepsBuiltAheadAreTheSame) {
  const core::Config config = core::resolve_config(
      nlohmann::json::object(), "test",
      {"bit.template=single-cutter", "run.step_deg=6", "brep.tolerance=0.05", "run.warmup_revolutions=0",
       "run.revolutions=0.3"});
  const core::Bit bit = core::load_bit(config.bit);
  const auto motion = core::make_motion(config.motion, bit);
  const core::Case in(config, bit, core::make_motion(config.motion, bit));
  BrepEngine ahead(config.brep), when_due(config.brep);
  WithoutLookAhead plain(when_due);
  const core::RunResult a = core::run_simulation(in, ahead), b = core::run_simulation(in, plain);
  ASSERT_EQ(a.steps.size(), b.steps.size());
  for (std::size_t k = 0; k < a.steps.size(); ++k)
    for (std::size_t p = 0; p < bit.parts.size(); ++p) {
      const core::Interaction &x = a.steps[k].interactions.parts[p], &y = b.steps[k].interactions.parts[p];
      EXPECT_NEAR(x.cut.removed_volume_mm3, y.cut.removed_volume_mm3, 1e-12 * (1 + y.cut.removed_volume_mm3));
      EXPECT_NEAR(x.contact.area_mm2, y.contact.area_mm2, 1e-12 * (1 + y.contact.area_mm2));
    }
  EXPECT_GT(ahead.brep_work().windows, 2u);
}

// A whirl drawn from the hole the bit drills turning about its own axis, placed where the bit is
// at t = 0, rather than from the whirl's own steady hole: the rock `steady` gave a whirl before
// the steady hole followed the motion.
class WhirlInItsOwnAxisHole final : public core::Motion {
public:
  explicit WhirlInItsOwnAxisHole(const core::Motion& whirl) : whirl_(whirl) {}
  core::Pose pose(double t_s) const override { return whirl_.pose(t_s); }
  core::Twist twist(double t_s) const override { return whirl_.twist(t_s); }
  double spin_rate_rad_s() const override { return whirl_.spin_rate_rad_s(); }
  double rop_mm_s() const override { return whirl_.rop_mm_s(); }
  std::optional<core::SteadyState> steady_state() const override {
    return core::SteadyState{whirl_.pose(0), core::Pose{}, core::SteadyState::Turning::own_axis};
  }
  core::MotionType type() const override { return core::MotionType::whirl; }

private:
  const core::Motion& whirl_;
};

// Regression: the default bit whirling backward 5 mm off its own axis's hole stopped at its
// first window ("steps 0 to 5, part 'cutter_b1_01': removing its sweep: what is removed is not a
// 2-manifold solid": the central table's sweep met the hole's facets along an edge). Such a
// sweep is now swept again, grown by some 1e-8, and the run goes on. A region around the bit's
// centre keeps it to that table and its neighbours.
TEST(BrepEngine, ASweepWhoseChipIsNotASolidIsSweptAgainGrown) {
  const test::TempDir dir;
  const std::string rock_file = (dir.path() / "rock.ply").string();
  const std::vector<std::string> whirl{"motion.type=whirl", "motion.whirl_radius=5", "motion.whirl_rate=-240",
                                       "run.warmup_revolutions=0", "run.revolutions=0.1", "run.step_deg=6",
                                       "brep.tolerance=0.05"};
  {
    const core::Config config = core::resolve_config(nlohmann::json::object(), "test", whirl);
    const core::Bit bit = core::load_bit(config.bit);
    const auto motion = core::make_motion(config.motion, bit);
    const WhirlInItsOwnAxisHole off_centre(*motion);
    const core::RunReach reach = core::run_reach(bit, off_centre, 0.1 * 2 * core::pi / motion->spin_rate_rad_s());
    core::write_mesh_file(rock_file, {{"rock", initial_rock_surface(bit, config.rock, off_centre, reach, 0.05)}});
  }
  RegionOfInterest centre;
  centre.box.extend(core::Vec3(-12, -12, -20));
  centre.box.extend(core::Vec3(12, 12, 5));
  centre.t0_s = 0;
  centre.t1_s = 1;
  std::vector<std::string> from_that_rock = whirl;
  from_that_rock.insert(from_that_rock.end(), {"rock.initial=mesh", "rock.mesh=" + rock_file});
  const SimulatedCase r = simulate(from_that_rock, centre);
  std::printf("centre: %.4f mm3, %zu sweeps swept again\n", r.measured_volume, r.work.nudged_sweeps);
  EXPECT_GE(r.work.nudged_sweeps, 1u);
  EXPECT_GT(r.measured_volume, 10.0);
}

}  // namespace
}  // namespace bitsim::brep
