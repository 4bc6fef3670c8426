#include "core/bit/cutter_edits.hpp"

#include <algorithm>
#include <cmath>

#include "core/base/error.hpp"
#include "core/base/text.hpp"
#include "core/bit/cutter_geometry.hpp"

namespace bitsim::core {
namespace {

std::string describe(const Cutter& c) {
  return "cutter " + std::to_string(c.id) + ", blade " + std::to_string(c.blade) + " row " + std::to_string(c.row);
}

// Index into `placed` of the cutter `edit` chooses.
std::size_t chosen(const CutterEdit& edit, const std::vector<PlacedCutter>& placed) {
  const bool by_id = edit.id != 0, by_row = edit.blade != 0 || edit.row != 0;
  if (by_id == by_row)
    throw InputError(edit.key + ": choose the cutter by id, or by blade and row" +
                     (by_id ? std::string(", not both") : std::string()));
  if (by_id) {
    if (edit.id < 1 || edit.id > static_cast<int>(placed.size()))
      throw InputError(edit.key + ".id = " + std::to_string(edit.id) + ": the bit has cutters 1 to " +
                       std::to_string(placed.size()));
    return static_cast<std::size_t>(edit.id - 1);
  }
  if (edit.blade == 0 || edit.row == 0) throw InputError(edit.key + ": give both blade and row");
  int blades = 0, rows = 0;
  for (const PlacedCutter& p : placed) blades = std::max(blades, p.record.blade);
  if (edit.blade > blades)
    throw InputError(edit.key + ".blade = " + std::to_string(edit.blade) + ": the bit has blades 1 to " +
                     std::to_string(blades));
  for (std::size_t i = 0; i < placed.size(); ++i) {
    if (placed[i].record.blade != edit.blade) continue;
    if (placed[i].record.row == edit.row) return i;
    ++rows;
  }
  throw InputError(edit.key + ".row = " + std::to_string(edit.row) + ": blade " + std::to_string(edit.blade) +
                   " has rows 1 to " + std::to_string(rows));
}

// How far beyond the gauge radius an edited table may reach: the layout's rounding.
constexpr double gauge_overreach_mm = 1e-9;

// The shape checks name the template's keys.
constexpr const char* design_prefix = "bit.cutter.";

// The arc position in [lo, hi] where `of` (rising along the profile there: the face centre's
// radius over cone, nose and shoulder, its height from the nose up) equals `target`. A profile
// curving tighter than the face centre lies deep makes it fall somewhere: then it is refused
// unless the search still lands on the target.
template <class Of>
double arc_where(const std::string& what, double target, double lo, double hi, Of&& of) {
  const double at_lo = of(lo), at_hi = of(hi);
  if (!(target >= at_lo && target <= at_hi))
    throw InputError(what + " = " + format_number(target) + " mm: along the profile the cutter's face centre goes from " +
                     format_number(at_lo) + " to " + format_number(at_hi) + " mm");
  for (int i = 0; i < 100 && hi - lo > 1e-10; ++i) {
    const double mid = 0.5 * (lo + hi);
    (of(mid) < target ? lo : hi) = mid;
  }
  const double arc = 0.5 * (lo + hi);
  if (!(std::abs(of(arc) - target) < 1e-6))
    throw InputError(what + " = " + format_number(target) + " mm: no place along the profile puts the cutter's face centre there");
  return arc;
}

void take(double& target, double value) {
  if (!std::isnan(value)) target = value;
}

}  // namespace

void apply_cutter_edits(const BitDesign& design, const Profile& profile, const std::vector<BladeInfo>& blades,
                        std::vector<PlacedCutter>& placed) {
  for (const CutterEdit& edit : design.cutter_edits) {
    const std::size_t index = chosen(edit, placed);
    PlacedCutter& target = placed[index];
    const Cutter before = target.record;
    const std::string who = edit.key + " (" + describe(before) + ")";

    // Its own shape and rakes; placed with the design's exposure, its edge then moved out by the difference.
    CutterDesign shape = before.design;
    shape.exposure_mm = design.cutter.exposure_mm;
    double exposure = before.design.exposure_mm;
    take(shape.back_rake_rad, edit.back_rake_rad);
    take(shape.side_rake_rad, edit.side_rake_rad);
    take(shape.diameter_mm, edit.diameter_mm);
    take(shape.chamfer_size_mm, edit.chamfer_size_mm);
    take(exposure, edit.exposure_mm);
    try {
      validate_cutter_shape(shape);
    } catch (const InputError& e) {
      std::string what = e.what();
      if (what.rfind(design_prefix, 0) == 0) what = what.substr(std::string(design_prefix).size());
      throw InputError(who + ": " + what);
    }
    if (!(exposure < shape.diameter_mm))
      throw InputError(who + ": exposure = " + format_number(exposure) + " mm leaves the table out of its blade (the diameter is " +
                       format_number(shape.diameter_mm) + " mm)");

    // Its normal: the one the edit gives, else the profile's at its (new) point, unless an
    // earlier edit turned it.
    PlacementOffset offset;
    offset.outward_mm = exposure - design.cutter.exposure_mm;
    offset.turned = !std::isnan(edit.profile_angle_rad) || before.profile_angle_rad != profile.angle(target.arc_mm);
    offset.profile_angle_rad = std::isnan(edit.profile_angle_rad) ? before.profile_angle_rad : edit.profile_angle_rad;
    const CutterMeshes local = local_cutter_meshes(shape);
    // As the layout does: placed at azimuth 0, then turned onto its blade.
    auto place = [&](double arc) { return place_cutter(profile, shape, local, 0, 0.0, arc, offset); };

    double arc = target.arc_mm;
    if (!std::isnan(edit.radius_mm) && !std::isnan(edit.height_mm))
      throw InputError(who + ": give radius or height, not both");
    if (!std::isnan(edit.radius_mm))
      arc = arc_where(who + ": radius", edit.radius_mm, 0, profile.gauge_start(),
                      [&](double s) { return place(s).record.radius_mm; });
    if (!std::isnan(edit.height_mm))
      arc = arc_where(who + ": height", edit.height_mm, profile.nose_arc_position(), profile.length(),
                      [&](double s) { return place(s).record.height_mm; });

    const BladeInfo& blade =
        *std::find_if(blades.begin(), blades.end(), [&](const BladeInfo& b) { return b.number == before.blade; });
    PlacedCutter again = turned_about_axis(place(arc), blade.azimuth_rad, blade.number);
    again.record.id = before.id;
    again.record.row = before.row;
    if (again.record.reach_max_mm > profile.gauge_radius() + gauge_overreach_mm)
      throw InputError(who + ": its table reaches r = " + format_number(again.record.reach_max_mm) +
                       " mm, beyond the gauge radius " + format_number(profile.gauge_radius()) + " mm: the bit would drill over gauge");
    for (std::size_t j = 0; j < placed.size(); ++j) {
      if (j == index || !cutters_clash(again.record, placed[j].record, cutter_clearance_mm)) continue;
      throw InputError(who + ": clashes with " + describe(placed[j].record) + " at " +
                       format_number(placed[j].record.radius_mm) + " mm (cutters need " + format_number(cutter_clearance_mm) +
                       " mm clearance)");
    }
    target = std::move(again);
  }
}

}  // namespace bitsim::core
