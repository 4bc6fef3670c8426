// Tests of the parametric bit generator (core/bit/bit_generator.hpp) on the built-in templates,
// each property of the whole bit checked by an independent computation on the generated meshes.
#include "core/bit/bit_generator.hpp"
#include "core/run/steady_hole.hpp"

#include <gtest/gtest.h>

#include "core/base/units.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <string>

#include "core/bit/bit_templates.hpp"
#include "core/base/error.hpp"
#include "core/mesh/mesh_check.hpp"
#include "core/bit/profile.hpp"

namespace bitsim::core {
namespace {


// ---- independent geometry helpers -------------------------------------------------------

TriangleMesh box_mesh(const Vec3& lo, const Vec3& hi) {
  TriangleMesh m;
  for (int i = 0; i < 8; ++i)
    m.vertices.emplace_back(i & 1 ? hi.x() : lo.x(), i & 2 ? hi.y() : lo.y(), i & 4 ? hi.z() : lo.z());
  m.triangles = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                 {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  return m;
}

// A convex polyhedron as its face planes (outward unit normal n, offset d: inside n.x < d) and
// its edges.
struct Convex {
  std::vector<std::pair<Vec3, double>> planes;
  std::vector<std::pair<Vec3, Vec3>> edges;
  explicit Convex(const TriangleMesh& m) {
    for (std::size_t t = 0; t < m.triangles.size(); ++t) {
      const Vec3 n = triangle_normal(m, t).normalized();
      planes.emplace_back(n, n.dot(m.vertices[m.triangles[t][0]]));
      for (int k = 0; k < 3; ++k) {
        const auto a = m.triangles[t][k], b = m.triangles[t][(k + 1) % 3];
        if (a < b) edges.emplace_back(m.vertices[a], m.vertices[b]);  // each edge once
      }
    }
  }
};

// Does some edge of `a` pass through the interior of `b` (deeper than `margin`)?
bool edge_enters(const Convex& a, const Convex& b, double margin) {
  for (const auto& [p, q] : a.edges) {
    double t0 = 0, t1 = 1;
    for (const auto& [n, d] : b.planes) {
      const double fp = n.dot(p) - d + margin, fq = n.dot(q) - d + margin;  // < 0: inside
      if (fp >= 0 && fq >= 0) {
        t0 = 1, t1 = 0;
        break;
      }
      if (fp < 0 && fq < 0) continue;
      const double t = fp / (fp - fq);
      if (fp >= 0)
        t0 = std::max(t0, t);
      else
        t1 = std::min(t1, t);
      if (t0 >= t1) break;
    }
    if (t0 < t1) return true;
  }
  return false;
}

// Two convex polyhedra overlap iff an edge of one meets the other's interior.
bool convex_overlap(const Convex& a, const Convex& b, double margin = 1e-6) {
  return edge_enters(a, b, margin) || edge_enters(b, a, margin);
}

// No table or substrate of cutter i overlaps one of cutter j, for the pairs `check` selects.
template <class Select>
void expect_no_overlaps(const Bit& bit, Select check, const std::string& what) {
  std::vector<Convex> shapes;
  for (const Part& p : bit.parts) shapes.emplace_back(p.mesh);
  const std::size_t n = bit.cutters.size();
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) {
      const Cutter& a = bit.cutters[i];
      const Cutter& b = bit.cutters[j];
      if (!check(a, b)) continue;
      // Bounding spheres about the middle of the cutters first.
      const double half = (a.design.table_thickness_mm + a.design.substrate_length_mm) / 2;
      const double bound = 2 * std::hypot(a.design.diameter_mm / 2, half);
      if ((a.face_centre - half * a.axis - b.face_centre + half * b.axis).norm() > bound) continue;
      const int pa = bit.cutter_part(static_cast<int>(i)), pb = bit.cutter_part(static_cast<int>(j));
      for (int da : {0, 1})
        for (int db : {0, 1})  // table, then the substrate that follows it in the parts
          EXPECT_FALSE(convex_overlap(shapes[pa + da], shapes[pb + db]))
              << what << ": " << bit.parts[pa + da].name << " and " << bit.parts[pb + db].name;
    }
}

Vec2 meridian(const Vec3& v) { return {std::hypot(v.x(), v.y()), v.z()}; }

// Signed distance of q outside the convex bit side of the profile: the largest distance beyond
// any of its tangent lines (the support-function form of the distance to a convex set), here
// over tangent lines every 0.05 mm, which underestimates by less than 2e-5 mm.
struct SampledProfile {
  std::vector<Vec2> points, normals;
  explicit SampledProfile(const Profile& p) {
    for (double s = 0; s <= p.length(); s += 0.05) points.push_back(p.point(s)), normals.push_back(p.normal(s));
  }
  double beyond(const Vec2& q) const {
    double best = -1e300;
    for (std::size_t i = 0; i < points.size(); ++i) best = std::max(best, (q - points[i]).dot(normals[i]));
    return best;
  }
};

std::vector<const Part*> parts_with(const Bit& bit, PartRole role) {
  std::vector<const Part*> out;
  for (const Part& p : bit.parts)
    if (p.role == role) out.push_back(&p);
  return out;
}

// Generated once per design name: the meshes are small but the overlap checks are not free.
const Bit& generated(const std::string& name) {
  static std::map<std::string, Bit> cache;
  auto it = cache.find(name);
  if (it == cache.end()) it = cache.emplace(name, generate_bit(template_design(name))).first;
  return it->second;
}

std::vector<std::string> pdc_templates() {
  return {"pdc-8.5in-6blade", "pdc-8.75in-7blade-deep-cone", "pdc-8.75in-7blade-shallow-cone"};
}

void expect_rejected(const BitDesign& d, const std::string& field) {
  try {
    generate_bit(d);
    ADD_FAILURE() << "accepted a design that should name " << field;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
  }
}

TEST(OverlapOracle, SeesOverlapsAndNotContacts) {
  const Convex unit(box_mesh({0, 0, 0}, {1, 1, 1}));
  EXPECT_TRUE(convex_overlap(unit, Convex(box_mesh({0.5, 0.5, 0.5}, {1.5, 1.5, 1.5}))));
  EXPECT_TRUE(convex_overlap(unit, Convex(box_mesh({0.2, 0.2, -1}, {0.8, 0.8, 2}))));  // a rod through it
  EXPECT_FALSE(convex_overlap(unit, Convex(box_mesh({1, 0, 0}, {2, 1, 1}))));          // face contact
  EXPECT_FALSE(convex_overlap(unit, Convex(box_mesh({1.1, 1.1, 0}, {2, 2, 1}))));
}

TEST(BitGenerator, TheShallowConeTemplateIsTheDeepConeWithHalfTheConeAngle) {
  BitDesign deep = template_design("pdc-8.75in-7blade-deep-cone");
  BitDesign shallow = template_design("pdc-8.75in-7blade-shallow-cone");
  EXPECT_DOUBLE_EQ(shallow.profile.cone_angle_rad, deep.profile.cone_angle_rad / 2);
  // Nothing else differs: equalise the cone and compare the generated bits.
  shallow.profile.cone_angle_rad = deep.profile.cone_angle_rad;
  shallow.name = deep.name;
  const Bit a = generate_bit(deep), b = generate_bit(shallow);
  ASSERT_EQ(a.parts.size(), b.parts.size());
  for (std::size_t i = 0; i < a.parts.size(); ++i) EXPECT_EQ(a.parts[i].mesh.vertices, b.parts[i].mesh.vertices);
  // The generated cone: the innermost cutters sit on the cone line at -cone_angle.
  const double deep_cone = -generated("pdc-8.75in-7blade-deep-cone").cutters.front().profile_angle_rad;
  const double shallow_cone = -generated("pdc-8.75in-7blade-shallow-cone").cutters.front().profile_angle_rad;
  EXPECT_NEAR(deep_cone, 30 * deg, 1e-12);
  EXPECT_NEAR(shallow_cone, deep_cone / 2, 1e-12);
}

// ---- every template -----------------------------------------------------------------------

TEST(BitGenerator, EveryPartIsClosedAndOutward) {
  for (const std::string& name : template_names()) {
    const Bit& bit = generated(name);
    for (const Part& p : bit.parts) {
      const MeshReport r = check_mesh(p.mesh);
      EXPECT_TRUE(r.ok()) << name << " " << p.name << ": " << r.describe();
    }
  }
}

TEST(BitGenerator, PartsAreNamedAndCountedAsDesigned) {
  for (const std::string& name : template_names()) {
    const BitDesign d = template_design(name);
    const Bit& bit = generated(name);
    EXPECT_EQ(bit.name, name);
    EXPECT_EQ(bit.diameter_mm, d.diameter_mm);
    EXPECT_EQ(bit.blade_count, d.blades.count);
    std::set<std::string> names;
    for (const Part& p : bit.parts) EXPECT_TRUE(names.insert(p.name).second) << "duplicate " << p.name;
    const std::size_t n = bit.cutters.size();
    EXPECT_EQ(parts_with(bit, PartRole::cutter).size(), n) << name;
    EXPECT_EQ(parts_with(bit, PartRole::substrate).size(), n) << name;
    const std::size_t per_blade = d.with_body ? static_cast<std::size_t>(d.blades.count) : 0;
    EXPECT_EQ(parts_with(bit, PartRole::blade).size(), per_blade) << name;
    EXPECT_EQ(parts_with(bit, PartRole::gauge).size(), per_blade) << name;
    EXPECT_EQ(parts_with(bit, PartRole::body).size(), d.with_body ? 1u : 0u) << name;
    std::map<int, int> rank;
    for (std::size_t i = 0; i < n; ++i) {
      const Cutter& c = bit.cutters[i];
      EXPECT_EQ(c.id, static_cast<int>(i) + 1);
      const int part = bit.cutter_part(static_cast<int>(i));
      ASSERT_GE(part, 0);
      char expected[32];
      std::snprintf(expected, sizeof expected, "cutter_b%d_%02d", c.blade, ++rank[c.blade]);
      EXPECT_EQ(bit.parts[part].name, expected);
      EXPECT_EQ(bit.parts[part].blade, c.blade);
      EXPECT_EQ(bit.parts[part].triangle_regions.size(), bit.parts[part].mesh.triangles.size());
      EXPECT_TRUE(bit.parts[part].convex_pieces.empty());
    }
    for (int k = 1; k <= static_cast<int>(per_blade); ++k) {
      EXPECT_TRUE(names.count("blade_" + std::to_string(k))) << k;
      EXPECT_TRUE(names.count("gauge_" + std::to_string(k))) << k;
    }
  }
  // A typical 8.5 in 6-blade PDC bit carries some 30 to 45 cutters.
  EXPECT_GE(generated("pdc-8.5in-6blade").cutters.size(), 30u);
  EXPECT_LE(generated("pdc-8.5in-6blade").cutters.size(), 45u);
  EXPECT_EQ(generated("single-cutter").cutters.size(), 1u);
}

TEST(BitGenerator, DrillsFullGaugeAndNothingPassesIt) {
  for (const std::string& name : pdc_templates()) {
    const Bit& bit = generated(name);
    const double gauge_r = bit.diameter_mm / 2;
    EXPECT_NEAR(bit.reach_radius_mm(), gauge_r, 1e-9) << name;
    double widest = 0;
    for (const Part& p : bit.parts) widest = std::max(widest, radial_extent(p.mesh).second);
    EXPECT_NEAR(2 * widest, bit.diameter_mm, 0.01) << name;
  }
  EXPECT_NEAR(generated("pdc-8.5in-6blade").reach_radius_mm(), 107.95, 1e-9);
}

TEST(BitGenerator, CutterRecordsDescribeTheirMeshes) {
  for (const std::string& name : template_names()) {
    const Bit& bit = generated(name);
    for (std::size_t i = 0; i < bit.cutters.size(); ++i) {
      const Cutter& c = bit.cutters[i];
      const Part& table = bit.parts[bit.cutter_part(static_cast<int>(i))];
      // The face centre is the centroid of the face's rim; the face normal is the axis.
      Vec3 rim_mean = Vec3::Zero();
      std::set<std::uint32_t> rim;
      for (std::size_t t = 0; t < table.mesh.triangles.size(); ++t) {
        if (table.triangle_regions[t] != CutterRegion::face) continue;
        EXPECT_NEAR(triangle_normal(table.mesh, t).normalized().dot(c.axis), 1.0, 1e-12);
        rim.insert(table.mesh.triangles[t][1]);
        rim.insert(table.mesh.triangles[t][2]);
      }
      for (std::uint32_t v : rim) rim_mean += table.mesh.vertices[v] / static_cast<double>(rim.size());
      EXPECT_NEAR((rim_mean - c.face_centre).norm(), 0, 1e-9) << name << " cutter " << c.id;
      EXPECT_NEAR(c.radius_mm, std::hypot(c.face_centre.x(), c.face_centre.y()), 1e-12);
      EXPECT_EQ(c.height_mm, c.face_centre.z());
      const auto [lo, hi] = radial_extent(table.mesh);
      EXPECT_EQ(c.reach_min_mm, lo);
      EXPECT_EQ(c.reach_max_mm, hi);
      EXPECT_NEAR(c.axis.norm(), 1, 1e-12);
    }
  }
}

TEST(BitGenerator, FacesCentreOnTheirBladesFrontPlane) {
  const Bit& bit = generated("pdc-8.5in-6blade");
  for (const Cutter& c : bit.cutters) {
    const double blade_azimuth = 2 * pi * (c.blade - 1) / 6;
    EXPECT_NEAR(std::remainder(c.angular_position_rad - blade_azimuth, 2 * pi), 0, 1e-12) << c.id;
    EXPECT_NEAR(std::remainder(std::atan2(c.face_centre.y(), c.face_centre.x()) - blade_azimuth, 2 * pi), 0, 1e-12);
  }
}

TEST(BitGenerator, AxesMakeTheBackRakeWithTheCuttingDirection) {
  for (const std::string& name : template_names()) {
    const BitDesign d = template_design(name);
    for (const Cutter& c : generated(name).cutters) {
      const double phi = c.angular_position_rad;
      const Vec3 cutting(std::sin(phi), -std::cos(phi), 0);
      const Vec3 normal = std::sin(c.profile_angle_rad) * Vec3(std::cos(phi), std::sin(phi), 0) -
                          std::cos(c.profile_angle_rad) * Vec3::UnitZ();
      EXPECT_NEAR(std::acos(std::clamp(c.axis.dot(cutting), -1.0, 1.0)), d.cutter.back_rake_rad, 1e-9) << c.id;
      // Forward and down into the rock: the axis leans toward the outward normal.
      EXPECT_NEAR(c.axis.dot(normal), std::sin(d.cutter.back_rake_rad), 1e-12) << c.id;
      EXPECT_NEAR(c.design.back_rake_rad, d.cutter.back_rake_rad, 0);
    }
  }
}

TEST(BitGenerator, EveryCutterTouchesTheProfileAndNoneCrossesIt) {
  for (const std::string& name : template_names()) {
    const BitDesign d = template_design(name);
    const SampledProfile profile(Profile(d.profile, d.diameter_mm));
    const Bit& bit = generated(name);
    for (std::size_t i = 0; i < bit.cutters.size(); ++i) {
      const TriangleMesh& table = bit.parts[bit.cutter_part(static_cast<int>(i))].mesh;
      double deepest = -1e300;
      for (const Vec3& v : table.vertices) deepest = std::max(deepest, profile.beyond(meridian(v)));
      EXPECT_NEAR(deepest, 0, 2e-5) << name << " cutter " << bit.cutters[i].id;
    }
  }
}

TEST(BitGenerator, SingleCutterSitsAsSpecified) {
  const Bit& bit = generated("single-cutter");
  ASSERT_EQ(bit.cutters.size(), 1u);
  ASSERT_EQ(bit.parts.size(), 2u);
  const Cutter& c = bit.cutters[0];
  EXPECT_EQ(c.blade, 1);
  EXPECT_NEAR((c.face_centre - Vec3(50, 0, c.face_centre.z())).norm(), 0, 1e-12);
  EXPECT_NEAR(c.angular_position_rad, 0, 1e-12);
  const Box box = bounding_box(bit.parts[0].mesh);
  EXPECT_NEAR(box.min.z(), 0, 1e-9);
  // Sharp, 20 deg back rake on a flat bottom: the face centre is r cos(20 deg) above its edge.
  EXPECT_NEAR(c.face_centre.z(), 8 * std::cos(20 * deg), 1e-9);
  EXPECT_NEAR(c.axis.dot(Vec3(0, -1, 0)), std::cos(20 * deg), 1e-12);
  EXPECT_NEAR(c.axis.z(), -std::sin(20 * deg), 1e-12);
  for (CutterRegion r : bit.parts[0].triangle_regions) EXPECT_NE(r, CutterRegion::chamfer);
  EXPECT_EQ(bit.parts[1].role, PartRole::substrate);
}

TEST(BitGenerator, NoTwoCuttersOverlap) {
  for (const std::string& name : pdc_templates())
    expect_no_overlaps(generated(name), [](const Cutter&, const Cutter&) { return true; }, name);
}

TEST(BitGenerator, ReachIntervalsCoverTheWholeRadius) {
  for (const std::string& name : pdc_templates()) {
    const Bit& bit = generated(name);
    std::vector<std::pair<double, double>> reach;
    for (const Cutter& c : bit.cutters) reach.emplace_back(c.reach_min_mm, c.reach_max_mm);
    std::sort(reach.begin(), reach.end());
    EXPECT_EQ(reach.front().first, 0.0) << name << ": the centre cutter leaves a core";
    double covered = 0;
    for (const auto& [lo, hi] : reach) {
      EXPECT_LE(lo, covered) << name << ": gap between " << covered << " and " << lo << " mm";
      covered = std::max(covered, hi);
    }
    EXPECT_NEAR(covered, bit.diameter_mm / 2, 1e-9) << name;
  }
}

TEST(BitGenerator, OnlyPrimaryBladesCarryCuttersInsideTheSecondaryStart) {
  const BitDesign d = template_design("pdc-8.5in-6blade");
  for (const Cutter& c : generated("pdc-8.5in-6blade").cutters)
    if (c.reach_max_mm < d.blades.secondary_start_mm) {
      EXPECT_EQ(c.blade % 2, 1) << c.id;  // primaries 1, 3, 5
    }
}

TEST(BitGenerator, BladeTopsLieTheExposureInsideTheProfile) {
  for (const std::string& name : pdc_templates()) {
    const BitDesign d = template_design(name);
    const SampledProfile profile(Profile(d.profile, d.diameter_mm));
    for (const Part* blade : parts_with(generated(name), PartRole::blade)) {
      double highest = -1e300;
      for (const Vec3& v : blade->mesh.vertices) highest = std::max(highest, profile.beyond(meridian(v)));
      EXPECT_NEAR(highest, -d.cutter.exposure_mm, 2e-5) << name << " " << blade->name;
      EXPECT_LE(radial_extent(blade->mesh).second, d.diameter_mm / 2 - d.cutter.exposure_mm + 1e-9);
    }
  }
}

// The pads stand `relief` under the gauge radius over the profile's gauge, from the highest
// point where a cutter reaches their radius (below it the wall is cut back to them only where
// that cutter has passed) to the gauge's top: they follow bit.profile.gauge_length.
TEST(BitGenerator, GaugePadsRideOnTheGaugeAboveTheCuttersReach) {
  for (const double gauge_length : {50.0, 65.0}) {
    BitDesign d = template_design("pdc-8.5in-6blade");
    d.profile.gauge_length_mm = gauge_length;
    const Bit bit = generate_bit(d);
    const Profile profile(d.profile, d.diameter_mm);
    const double pad_r = d.diameter_mm / 2 - d.gauge.relief_mm;
    double reach_top = -1e300;
    for (const Part* cutter : parts_with(bit, PartRole::cutter))
      for (const Vec3& v : cutter->mesh.vertices)
        if (std::hypot(v.x(), v.y()) >= pad_r) reach_top = std::max(reach_top, v.z());
    ASSERT_GT(reach_top, profile.point(profile.gauge_start()).y()) << "the gauge cutters reach above the shoulder";
    for (const Part* pad : parts_with(bit, PartRole::gauge)) {
      const auto [lo, hi] = radial_extent(pad->mesh);
      EXPECT_NEAR(hi, pad_r, 1e-9) << pad->name;
      EXPECT_GT(lo, pad_r - d.gauge.thickness_mm - 0.01) << pad->name;
      const Box box = bounding_box(pad->mesh);
      EXPECT_GE(box.min.z(), reach_top) << pad->name;
      EXPECT_LT(box.min.z(), reach_top + 1.0) << pad->name;  // vertices 5 deg apart on the tables' rims
      EXPECT_NEAR(box.max.z(), profile.point(profile.length()).y(), 1e-12) << pad->name;
      // The pad trails its blade's front plane by its angular width.
      const double front = 2 * pi * (pad->blade - 1) / 6;
      double min_turn = 1e300, max_turn = -1e300;
      for (const Vec3& v : pad->mesh.vertices) {
        const double turn = std::remainder(std::atan2(v.y(), v.x()) - front, 2 * pi);
        min_turn = std::min(min_turn, turn), max_turn = std::max(max_turn, turn);
      }
      EXPECT_NEAR(min_turn, 0, 1e-12);
      EXPECT_NEAR(max_turn, d.gauge.angular_width_rad, 1e-12);
    }
    const Part* body = parts_with(bit, PartRole::body).front();
    EXPECT_LE(radial_extent(body->mesh).second, pad_r - d.gauge.thickness_mm + 1e-9);
  }
}

// A blade starts where its top keeps three quarters of the exposure from the rock the cutters
// leave turning on the axis (their steady hole): the primaries stop short of the nub the raked
// centre tables leave at the axis, on every template. On the default bit no blade comes nearer
// anywhere; on the 8.75 in ones the ridges between the cone's first cutters, which stand up to
// 1.5 mm proud of the profile, come nearer (where a designer cuts stripes into the blade tops
// for high rates of penetration).
TEST(BitGenerator, BladeTopsKeepClearOfTheRockTheCuttersLeave) {
  for (const std::string name : {"pdc-8.5in-6blade", "pdc-8.75in-7blade-deep-cone", "pdc-8.75in-7blade-shallow-cone"}) {
    const Bit& bit = generated(name);
    const SteadyHole hole(bit);
    const double clearance = 0.75 * template_design(name).cutter.exposure_mm;
    for (const Part* blade : parts_with(bit, PartRole::blade)) {
      const double start = radial_extent(blade->mesh).first;
      double nearest = 1e300, nearest_at_start = 1e300;
      for (const Vec3& v : blade->mesh.vertices) {
        const double r = std::hypot(v.x(), v.y());
        const double d = hole.exact_signed_distance(r, v.z());
        nearest = std::min(nearest, d);
        if (r < start + 1) nearest_at_start = std::min(nearest_at_start, d);
      }
      EXPECT_GT(nearest_at_start, clearance - 0.05) << name << " " << blade->name;
      if (name == "pdc-8.5in-6blade") {
        EXPECT_GT(nearest, clearance - 0.05) << blade->name;
      }
    }
  }
}

TEST(BitGenerator, IsDeterministic) {
  const Bit a = generate_bit(template_design("pdc-8.5in-6blade"));
  const Bit& b = generated("pdc-8.5in-6blade");
  ASSERT_EQ(a.parts.size(), b.parts.size());
  for (std::size_t i = 0; i < a.parts.size(); ++i) EXPECT_EQ(a.parts[i].mesh.vertices, b.parts[i].mesh.vertices);
}

// ---- design variants ------------------------------------------------------------------------

TEST(BitGenerator, ExplicitPositionsAreHonoured) {
  BitDesign d = template_design("single-cutter");
  d.layout.radial_positions = {{30, 50}};
  const Bit bit = generate_bit(d);
  ASSERT_EQ(bit.cutters.size(), 2u);
  // On the flat profile the face centre is straight above the profile point.
  EXPECT_NEAR(bit.cutters[0].radius_mm, 30, 1e-12);
  EXPECT_NEAR(bit.cutters[1].radius_mm, 50, 1e-12);
  EXPECT_EQ(bit.parts[2].name, "cutter_b1_02");
}

TEST(BitGenerator, OverlappingExplicitPositionsAreRejected) {
  BitDesign d = template_design("single-cutter");
  d.layout.radial_positions = {{40, 50}};  // 10 mm apart, 16 mm cutters
  expect_rejected(d, "bit.layout.radial_positions");
  d.layout.radial_positions = {{50}, {60}};  // two blades listed, one blade designed
  expect_rejected(d, "bit.layout.radial_positions");
  d.layout.radial_positions = {{90}};  // beyond the gauge radius 80
  expect_rejected(d, "bit.layout.radial_positions[0][0]");
}

TEST(BitGenerator, GaugeCuttersSitOnTheGaugeLine) {
  BitDesign d = template_design("pdc-8.5in-6blade");
  ASSERT_EQ(d.layout.gauge_cutters_per_blade, 1);  // the template's: every blade cuts the wall
  const Bit bit = generate_bit(d);
  d.layout.gauge_cutters_per_blade = 0;
  const Bit plain = generate_bit(d);
  d.layout.gauge_cutters_per_blade = 1;
  ASSERT_EQ(bit.cutters.size(), plain.cutters.size() + 6);
  std::map<int, int> on_gauge;
  for (const Cutter& c : bit.cutters) {
    if (c.profile_angle_rad < pi / 2) continue;
    ++on_gauge[c.blade];
    EXPECT_NEAR(c.reach_max_mm, d.diameter_mm / 2, 1e-9);
  }
  expect_no_overlaps(
      bit, [](const Cutter& a, const Cutter& b) { return a.profile_angle_rad == pi / 2 || b.profile_angle_rad == pi / 2; },
      "gauge cutters");
  for (int k = 1; k <= 6; ++k) EXPECT_GE(on_gauge[k], 1) << k;
  d.layout.gauge_cutters_per_blade = 4;  // 4 x 16.5 mm do not fit on 50 mm of gauge
  expect_rejected(d, "bit.layout.gauge_cutters_per_blade");
}

TEST(BitGenerator, SideRakeTurnsTheAxisAboutTheProfileNormal) {
  BitDesign d = template_design("single-cutter");
  d.cutter.side_rake_rad = 10 * deg;
  const Cutter c = generate_bit(d).cutters.at(0);
  EXPECT_NEAR(c.axis.dot(Vec3(0, -1, 0)), std::cos(20 * deg) * std::cos(10 * deg), 1e-12);
  EXPECT_NEAR(c.axis.dot(Vec3(0, 0, -1)), std::sin(20 * deg), 1e-12);
  // Right-handed about m = -z: the cutting direction -y turns toward +x... (-z) x (-y) = -x.
  EXPECT_NEAR(c.axis.x(), -std::cos(20 * deg) * std::sin(10 * deg), 1e-12);
}

// A side-raked outermost cutter touches the shoulder, not the gauge, at the shoulder/gauge
// joint: the search for it must go on up the gauge line (it once stopped 0.02 mm short).
TEST(BitGenerator, SideRakedBitStillDrillsFullGauge) {
  for (double side_rake : {-15 * deg, 15 * deg}) {
    BitDesign d = template_design("pdc-8.5in-6blade");
    d.cutter.side_rake_rad = side_rake;
    const Bit bit = generate_bit(d);
    EXPECT_NEAR(bit.reach_radius_mm(), d.diameter_mm / 2, 1e-9) << side_rake;
    for (const Part& p : bit.parts) EXPECT_TRUE(check_mesh(p.mesh).ok()) << p.name;
  }
}

TEST(BitGenerator, WithoutBodyOnlyCuttersAreMade) {
  BitDesign d = template_design("pdc-8.5in-6blade");
  d.with_body = false;
  const Bit bit = generate_bit(d);
  for (const Part& p : bit.parts) EXPECT_TRUE(p.role == PartRole::cutter || p.role == PartRole::substrate) << p.name;
  EXPECT_EQ(bit.cutters.size(), generated("pdc-8.5in-6blade").cutters.size());
}

TEST(BitGenerator, ImpossibleDesignsNameTheirField) {
  const BitDesign base = template_design("pdc-8.5in-6blade");
  BitDesign d = base;
  d.blades.primary_count = 0;
  expect_rejected(d, "bit.blades.primary_count");
  d = base;
  d.blades.angular_positions_rad = {0, 1, 2};
  expect_rejected(d, "bit.blades.angular_positions");
  d = base;
  d.blades.angular_positions_rad = {0, 1, 2, 3, 4, 2 * pi};  // the last is blade 1's azimuth
  expect_rejected(d, "bit.blades.angular_positions");
  d = base;
  d.cutter.exposure_mm = 25;  // deeper than the 20 mm shoulder radius
  expect_rejected(d, "bit.cutter.exposure");
  d = base;
  d.blades.body_height_mm = 20;  // below the shoulder
  expect_rejected(d, "bit.blades.body_height");
  d = base;
  d.gauge.angular_width_rad = 70 * deg;  // wider than the 60 deg between blades
  expect_rejected(d, "bit.gauge.angular_width");
  d = base;
  d.layout.spacing_fraction = 0;
  expect_rejected(d, "bit.layout.spacing_fraction");
  d = base;
  d.cutter.back_rake_rad = 85 * deg;
  expect_rejected(d, "bit.cutter.back_rake");
  d = base;
  d.profile.nose_radius_mm = 40;  // 50 + 40 < 107.95: the nose cannot reach the gauge
  expect_rejected(d, "bit.profile.nose_radius");
  d = base;
  d.cutter.chamfer_size_mm = 3;
  expect_rejected(d, "bit.cutter.chamfer");
}

}  // namespace
}  // namespace bitsim::core
