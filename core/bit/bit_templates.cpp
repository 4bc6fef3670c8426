#include "core/bit/bit_templates.hpp"

#include "core/base/error.hpp"
#include "core/base/units.hpp"

namespace bitsim::core {
namespace {

constexpr double inch = 25.4;

// Every template's design in one place. Fields not set keep the BitDesign defaults
// (bit_design.hpp): 16 mm x 13 mm cutters (2.5 mm table), 4 mm exposure, 18 mm blades,
// 50 mm gauge pads of 15 deg.

// 8.5 in, 6 blades (3 primary): the default, a medium-profile bit for general drilling.
BitDesign pdc_8_5in_6blade() {
  BitDesign d;
  d.diameter_mm = 8.5 * inch;
  d.profile.cone_angle_rad = 20 * deg;   // a moderate cone: centre cutters supported, little core
  d.profile.nose_position_mm = 50;       // nose near mid-radius, typical of medium profiles
  d.profile.nose_radius_mm = 65;         // large enough to reach the gauge through the shoulder
  d.profile.shoulder_radius_mm = 20;     // a rounded shoulder that still carries 16 mm cutters
  d.profile.gauge_length_mm = 50;        // ~2 in of gauge, as 8.5 in PDC bits have
  d.cutter.chamfer_size_mm = 0.4;        // the common 0.4 mm x 45 deg edge chamfer
  d.cutter.chamfer_angle_rad = 45 * deg;
  d.cutter.back_rake_rad = 20 * deg;     // the usual face-cutter back rake
  d.layout.spacing_fraction = 0.2;       // <= 3.2 mm between neighbouring positions: each radius cut by
                                         // two to three cutters, 32 along the profile
  d.layout.innermost_radius_mm = 4;      // the centre cutter's table crosses the axis: no core left
  d.layout.gauge_cutters_per_blade = 1;  // every blade cuts the wall to full gauge: a bent motor's bit
                                         // reaches the wall at each blade in turn
  d.blades.count = 6;
  d.blades.primary_count = 3;
  d.blades.secondary_start_mm = 35;      // secondary blades start inside the nose
  d.blades.body_height_mm = 60;          // blades rise above the shoulder/gauge joint (~41 mm)
  return d;
}

// 8.75 in, 7 blades, deep cone: the offset design of the paper's case study #1 (core-out on a
// bent motor), whose deep cone lets the cone cutters bite the formation core when the bit
// drills eccentrically.
BitDesign pdc_8_75in_7blade_deep_cone() {
  BitDesign d = pdc_8_5in_6blade();
  d.diameter_mm = 8.75 * inch;
  d.profile.cone_angle_rad = 30 * deg;   // deep: about twice the depth of the 20 deg default
  d.profile.nose_position_mm = 55;
  d.profile.nose_radius_mm = 70;         // <= 2 x nose_position, so the 30 deg cone line meets it at r >= 0
  d.profile.shoulder_radius_mm = 20;
  d.layout.innermost_radius_mm = 2.5;    // on a 30 deg cone the table needs to start closer to the axis to cover it
  d.blades.count = 7;
  d.blades.primary_count = 3;
  return d;
}

// The redesign of case study #1: the same bit with the cone angle halved ("50% reduction in
// cone angle"), nothing else changed.
BitDesign pdc_8_75in_7blade_shallow_cone() {
  BitDesign d = pdc_8_75in_7blade_deep_cone();
  d.profile.cone_angle_rad /= 2;
  return d;
}

// One cutter for lab tests (linear scratch, vertical turret lathe): a sharp 16 mm cutter at
// 20 deg back rake, face centre at r = 50 mm on blade 1 (azimuth 0), its lowest point at z = 0.
// The profile is flat out to r = 60 mm, beyond the cutter's reach, so it only sets the height.
BitDesign single_cutter() {
  BitDesign d;
  d.diameter_mm = 160;                   // nominal only: a flat profile to r = 60 mm needs R >= 60 + shoulder
  d.profile.cone_angle_rad = 0;
  d.profile.nose_position_mm = 60;
  d.profile.nose_radius_mm = 30;
  d.profile.shoulder_radius_mm = 10;
  d.profile.gauge_length_mm = 10;
  d.cutter.chamfer_size_mm = 0;          // sharp: the straight-cut closed form applies (docs/validation.md)
  d.cutter.back_rake_rad = 20 * deg;
  d.blades.count = 1;
  d.blades.primary_count = 1;
  d.blades.angular_positions_rad = {0};
  d.layout.radial_positions = {{50}};
  d.with_body = false;
  return d;
}

struct Template {
  const char* name;
  BitDesign (*design)();
};

const Template templates[] = {
    {"pdc-8.5in-6blade", pdc_8_5in_6blade},
    {"pdc-8.75in-7blade-deep-cone", pdc_8_75in_7blade_deep_cone},
    {"pdc-8.75in-7blade-shallow-cone", pdc_8_75in_7blade_shallow_cone},
    {"single-cutter", single_cutter},
};

}  // namespace

std::vector<std::string> template_names() {
  std::vector<std::string> names;
  for (const Template& t : templates) names.emplace_back(t.name);
  return names;
}

BitDesign template_design(const std::string& name) {
  for (const Template& t : templates) {
    if (name != t.name) continue;
    BitDesign d = t.design();
    d.name = name;
    return d;
  }
  std::string known;
  for (const Template& t : templates) known += (known.empty() ? "" : ", ") + std::string(t.name);
  throw InputError("bit.template = '" + name + "': unknown template; known: " + known);
}

}  // namespace bitsim::core
