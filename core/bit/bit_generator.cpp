#include "core/bit/bit_generator.hpp"
#include "core/base/units.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

#include "core/bit/bit_contact_parts.hpp"
#include "core/bit/bit_layout.hpp"
#include "core/bit/cutter_edits.hpp"
#include "core/bit/cutter_geometry.hpp"
#include "core/base/error.hpp"
#include "core/bit/profile.hpp"
#include "core/mesh/radial_bottom.hpp"

namespace bitsim::core {
namespace {

constexpr double max_rake_rad = 80.0 * pi / 180;  // beyond this the face no longer looks forward
constexpr double min_blade_start_mm = 0.5;  // blades stop short of the axis, where their facets would collapse
constexpr double shank_length_mm = 25;      // body above the highest blade, pad or gauge point
constexpr int body_segments = 180;          // 2 deg facets: sagitta < 0.02 mm at 108 mm
constexpr double envelope_bin_mm = 0.05;    // annuli and edge samples the cutters' reach is found in
// A blade top keeps this share of the exposure from the rock the cutters leave; the rest goes to
// the scallops between neighbouring cutters, where the rock stands a little proud of the profile.
constexpr double blade_clearance_share = 0.75;

[[noreturn]] void fail(const std::string& field, double value, const char* unit, const std::string& why) {
  std::ostringstream out;
  out << field << " = " << value << unit << ": " << why;
  throw InputError(out.str());
}

void validate_orientation(const CutterDesign& c) {
  if (!(std::abs(c.back_rake_rad) < max_rake_rad))
    fail("bit.cutter.back_rake", c.back_rake_rad * 180 / pi, " deg", "must be within +-80 deg");
  if (!(std::abs(c.side_rake_rad) < max_rake_rad))
    fail("bit.cutter.side_rake", c.side_rake_rad * 180 / pi, " deg", "must be within +-80 deg");
  if (!(c.exposure_mm >= 0 && c.exposure_mm < c.diameter_mm))
    fail("bit.cutter.exposure", c.exposure_mm, " mm", "must be in [0, cutter diameter)");
}

void validate_body(const BitDesign& d, const Profile& profile, const std::vector<BladeInfo>& blades) {
  const double gauge_r = profile.gauge_radius();
  const double e = d.cutter.exposure_mm;
  const double tightest = std::min(d.profile.nose_radius_mm, d.profile.shoulder_radius_mm);
  if (!(e < tightest))
    fail("bit.cutter.exposure", e, " mm",
         "must be smaller than the nose and shoulder radii for the blade tops to follow the profile");
  if (!(d.blades.width_mm > 0)) fail("bit.blades.width", d.blades.width_mm, " mm", "must be positive");
  if (!(d.blades.body_height_mm > 0)) fail("bit.blades.body_height", d.blades.body_height_mm, " mm", "must be positive");
  if (!(d.blades.secondary_start_mm - d.cutter.diameter_mm / 2 < gauge_r - e))
    fail("bit.blades.secondary_start", d.blades.secondary_start_mm, " mm", "leaves no room for secondary blades");
  const GaugeDesign& g = d.gauge;
  if (!(d.profile.gauge_length_mm > 0))
    fail("bit.profile.gauge_length", d.profile.gauge_length_mm, " mm", "must be positive: the gauge pads stand on it");
  if (!(g.angular_width_rad > 0 && g.angular_width_rad <= smallest_blade_gap(blades)))
    fail("bit.gauge.angular_width", g.angular_width_rad * 180 / pi, " deg",
         "must be positive and no wider than the smallest angle between blades");
  if (!(g.thickness_mm > 0 && g.thickness_mm + std::max(g.relief_mm, 0.0) < gauge_r))
    fail("bit.gauge.thickness", g.thickness_mm, " mm", "must be positive and, with the relief, less than diameter / 2");
  if (!(g.relief_mm >= 0 && g.relief_mm < g.thickness_mm))
    fail("bit.gauge.relief", g.relief_mm, " mm", "must be in [0, thickness)");
}

// The cutters' tables turning on the bit's axis: the rock they leave, as its bottom per annulus
// (the (r, z) points of the annuli's middles that they reach).
std::vector<Vec2> cutters_envelope(const Bit& bit) {
  const RadialBottom bottom = bit.cutting_bottom(envelope_bin_mm);
  std::vector<Vec2> curve;
  for (std::size_t k = 0; k < bottom.lowest_z().size(); ++k)
    if (std::isfinite(bottom.lowest_z()[k])) curve.emplace_back((k + 0.5) * envelope_bin_mm, bottom.lowest_z()[k]);
  return curve;
}

// The radius a blade may start at: walking its top out from the axis, the first point that
// keeps `clearance` from the rock the cutters leave. Around the axis the tables, raked, cross it
// higher than the profile, and a blade reaching in there would rub the nub of rock they leave.
double clear_blade_start(const Profile& profile, double exposure, const std::vector<Vec2>& envelope,
                         double clearance) {
  const double step_mm = envelope_bin_mm;
  for (double s = 0; s <= profile.gauge_start(); s += step_mm) {
    const Vec2 top = profile.point(s) - exposure * profile.normal(s);
    double nearest = 1e300;
    bool in_rock = false;
    for (const Vec2& p : envelope) {
      nearest = std::min(nearest, (p - top).norm());
      if (std::abs(p.x() - top.x()) <= envelope_bin_mm / 2 && top.y() <= p.y()) in_rock = true;
    }
    if (!in_rock && nearest >= clearance) return std::max(0.0, top.x());
  }
  return profile.gauge_radius();
}

// The highest point at which the cutters' tables reach `radius` or beyond (their triangles'
// edges sampled envelope_bin apart), -infinity where none does: above it a gauge pad of that
// radius finds the wall already cut back to it, whatever the angle.
double highest_reach(const Bit& bit, double radius) {
  double highest = -std::numeric_limits<double>::infinity();
  for (const Part& part : bit.parts)
    if (removes_rock(part.role))
      for_each_edge_point(part.mesh, envelope_bin_mm, [&](const Vec3& p) {
        if (std::hypot(p.x(), p.y()) >= radius) highest = std::max(highest, p.z());
      });
  return highest;
}

std::string two_digits(int n) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "%02d", n);
  return buf;
}

void add_cutter_parts(Bit& bit, std::vector<PlacedCutter>& placed) {
  for (std::size_t i = 0; i < placed.size(); ++i) {
    PlacedCutter& p = placed[i];
    bit.cutters.push_back(p.record);
    const int blade = p.record.blade;
    const std::string tag = "b" + std::to_string(blade) + "_" + two_digits(p.record.row);
    Part table;
    table.name = "cutter_" + tag;
    table.role = PartRole::cutter;
    table.mesh = std::move(p.meshes.table);
    table.triangle_regions = std::move(p.meshes.table_regions);
    table.cutter = static_cast<int>(i);
    table.blade = blade;
    Part substrate;
    substrate.name = "substrate_" + tag;
    substrate.role = PartRole::substrate;
    substrate.mesh = std::move(p.meshes.substrate);
    substrate.cutter = static_cast<int>(i);
    substrate.blade = blade;
    bit.parts.push_back(std::move(table));
    bit.parts.push_back(std::move(substrate));
  }
}

void add_contact_parts(Bit& bit, const BitDesign& d, const Profile& profile, const std::vector<BladeInfo>& blades) {
  const double gauge_r = profile.gauge_radius();
  const double top_z = profile.nose_height() + d.blades.body_height_mm;
  const double clear_start =
      clear_blade_start(profile, d.cutter.exposure_mm, cutters_envelope(bit), blade_clearance_share * d.cutter.exposure_mm);
  // The pads cover the profile's gauge from where the cutters stop reaching their radius.
  const double pad_r = gauge_r - d.gauge.relief_mm;
  const double gauge_top = profile.point(profile.length()).y();
  const double pad_bottom = std::max(profile.point(profile.gauge_start()).y(), highest_reach(bit, pad_r));
  if (!(pad_bottom < gauge_top)) {
    std::ostringstream why;
    why << "leaves no gauge above z = " << pad_bottom << " mm, where the cutters stop reaching the pads' radius";
    fail("bit.profile.gauge_length", d.profile.gauge_length_mm, " mm", why.str());
  }
  std::vector<BladeInfo> by_number = blades;
  std::sort(by_number.begin(), by_number.end(), [](const BladeInfo& a, const BladeInfo& b) { return a.number < b.number; });
  std::vector<Part> pads;
  for (const BladeInfo& blade : by_number) {
    // A blade starts where its first cutter needs support: at the centre for primaries, half a
    // cutter inside secondary_start otherwise, and never outside a cutter it carries; but not
    // before its top clears the rock the cutters leave (the centre cutter may then overhang it).
    double start = blade.primary ? min_blade_start_mm : d.blades.secondary_start_mm - d.cutter.diameter_mm / 2;
    for (const Cutter& c : bit.cutters)
      if (c.blade == blade.number) start = std::min(start, c.radius_mm - c.design.diameter_mm / 2);
    start = std::max({start, min_blade_start_mm, clear_start});
    BladeShape shape;
    shape.azimuth_rad = blade.azimuth_rad;
    shape.start_radius_mm = start;
    shape.exposure_mm = d.cutter.exposure_mm;
    shape.width_mm = d.blades.width_mm;
    shape.max_sweep_rad = smallest_blade_gap(blades) / 2;  // primaries meeting at the centre leave the next blade room
    shape.top_z_mm = top_z;
    Part part;
    part.name = "blade_" + std::to_string(blade.number);
    part.role = PartRole::blade;
    part.blade = blade.number;
    part.mesh = blade_mesh(profile, shape);
    bit.parts.push_back(std::move(part));

    GaugePadShape pad;
    pad.azimuth_rad = blade.azimuth_rad;
    pad.angular_width_rad = d.gauge.angular_width_rad;
    pad.outer_radius_mm = pad_r;
    pad.thickness_mm = d.gauge.thickness_mm;
    pad.bottom_z_mm = pad_bottom;
    pad.length_mm = gauge_top - pad_bottom;
    Part gauge;
    gauge.name = "gauge_" + std::to_string(blade.number);
    gauge.role = PartRole::gauge;
    gauge.blade = blade.number;
    gauge.mesh = gauge_pad_mesh(pad);
    pads.push_back(std::move(gauge));
  }
  for (Part& p : pads) bit.parts.push_back(std::move(p));

  const double highest = std::max(top_z, gauge_top);
  const double body_r = std::min(pad_r - d.gauge.thickness_mm, gauge_r - d.cutter.exposure_mm);
  Part body;
  body.name = "body";
  body.role = PartRole::body;
  body.mesh = cylinder_mesh(body_r, top_z, highest + shank_length_mm, body_segments);
  bit.parts.push_back(std::move(body));
}

}  // namespace

Bit generate_bit(const BitDesign& design) {
  const Profile profile(design.profile, design.diameter_mm);
  validate_cutter_shape(design.cutter);
  validate_orientation(design.cutter);
  const std::vector<BladeInfo> blades = blade_arrangement(design.blades);
  if (design.with_body) validate_body(design, profile, blades);

  std::vector<PlacedCutter> placed = lay_out_cutters(design, profile, blades);
  apply_cutter_edits(design, profile, blades, placed);
  Bit bit;
  bit.name = design.name;
  bit.diameter_mm = design.diameter_mm;
  bit.blade_count = design.blades.count;
  add_cutter_parts(bit, placed);
  if (design.with_body) add_contact_parts(bit, design, profile, blades);
  return bit;
}

}  // namespace bitsim::core
