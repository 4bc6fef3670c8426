#include "core/bit/bit_layout.hpp"
#include "core/base/units.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "core/base/error.hpp"
#include "core/base/text.hpp"

namespace bitsim::core {
namespace {

constexpr int max_blades = 64;
constexpr double push_step_mm = 0.25;       // how far a blocked position moves outward per try
constexpr double outer_scan_step_mm = 1.0;  // finer than any bump of the table's reach along the profile
constexpr double reach_tolerance_mm = 1e-11;  // rounding of the placement, far below any engine's resolution

// The angle in [0, 2 pi) (a tiny negative angle would otherwise round up to 2 pi itself).
double wrap_angle(double a) {
  const double w = a - 2 * pi * std::floor(a / (2 * pi));
  return w < 2 * pi ? w : 0.0;
}

struct Layout {
  const BitDesign& design;
  const Profile& profile;
  const std::vector<BladeInfo>& blades;
  CutterMeshes local;
  std::vector<PlacedCutter> placed;
  // The cutter at the latest arc position asked for, at azimuth 0: every blade's candidate at
  // that position is this one turned.
  PlacedCutter at_zero;
  double at_zero_arc = -1;

  const PlacedCutter& unturned(double arc) {
    if (arc != at_zero_arc) {
      at_zero = place_cutter(profile, design.cutter, local, 0, 0.0, arc);
      at_zero_arc = arc;
    }
    return at_zero;
  }
  Cutter candidate(const BladeInfo& blade, double arc) {
    return turned_about_axis(unturned(arc).record, blade.azimuth_rad, blade.number);
  }
  void accept(const BladeInfo& blade, double arc) {
    placed.push_back(turned_about_axis(unturned(arc), blade.azimuth_rad, blade.number));
  }
  // Index into `placed` of a cutter clashing with `c`, or -1.
  int clash(const Cutter& c) const {
    for (std::size_t i = 0; i < placed.size(); ++i)
      if (cutters_clash(placed[i].record, c, cutter_clearance_mm)) return static_cast<int>(i);
    return -1;
  }
  bool reaches(const BladeInfo& blade, double arc) const {
    return blade.primary || profile.point(arc).x() >= design.blades.secondary_start_mm;
  }
};

void lay_out_explicit(Layout& layout) {
  const auto& positions = layout.design.layout.radial_positions;
  const auto& blades = layout.blades;
  if (positions.size() != blades.size())
    throw InputError("bit.layout.radial_positions: lists " + std::to_string(positions.size()) +
                     " blades, the bit has " + std::to_string(blades.size()));
  const double gauge_r = layout.profile.gauge_radius();
  for (std::size_t k = 0; k < positions.size(); ++k) {
    const BladeInfo& blade = *std::find_if(blades.begin(), blades.end(),
                                           [&](const BladeInfo& b) { return b.number == static_cast<int>(k) + 1; });
    for (std::size_t i = 0; i < positions[k].size(); ++i) {
      const double r = positions[k][i];
      const std::string field =
          "bit.layout.radial_positions[" + std::to_string(k) + "][" + std::to_string(i) + "] = " + format_number(r) + " mm";
      if (!(r >= 0 && r <= gauge_r)) throw InputError(field + ": must be in [0, " + format_number(gauge_r) + "] mm");
      const double arc = layout.profile.arc_at_radius(r);
      const int other = layout.clash(layout.candidate(blade, arc));
      if (other >= 0) {
        const PlacedCutter& o = layout.placed[other];
        throw InputError(field + ": the cutter on blade " + std::to_string(blade.number) +
                         " overlaps the cutter at " + format_number(layout.profile.point(o.arc_mm).x()) + " mm on blade " +
                         std::to_string(o.record.blade) + " (cutters need " + format_number(cutter_clearance_mm) +
                         " mm clearance)");
      }
      layout.accept(blade, arc);
    }
  }
}

void lay_out_automatic(Layout& layout) {
  const LayoutDesign& d = layout.design.layout;
  const Profile& profile = layout.profile;
  const auto& blades = layout.blades;
  const double first = profile.arc_at_radius(d.innermost_radius_mm);
  const double last = outermost_cutter_arc(profile, layout.design.cutter, first);
  if (last < first)
    throw InputError("bit.layout.innermost_radius = " + format_number(d.innermost_radius_mm) +
                     " mm: lies beyond the outermost cutter position (r = " + format_number(profile.point(last).x()) + " mm)");
  const double pitch = d.spacing_fraction * layout.design.cutter.diameter_mm;

  std::size_t next_blade = 0;  // index into `blades` (rotation order) of the blade next in turn
  double arc = first;
  for (;;) {
    bool placed = false;
    while (!placed) {
      const bool final = arc >= last;
      if (final) arc = last;
      for (std::size_t j = 0; j < blades.size() && !placed; ++j) {
        const BladeInfo& blade = blades[(next_blade + j) % blades.size()];
        if (!layout.reaches(blade, arc)) continue;
        const Cutter c = layout.candidate(blade, arc);
        if (final) {
          // The outermost cutter must exist: it displaces whatever blocks it on the next blade in turn.
          for (int other = layout.clash(c); other >= 0; other = layout.clash(c))
            layout.placed.erase(layout.placed.begin() + other);
        } else if (layout.clash(c) >= 0) {
          continue;
        }
        layout.accept(blade, arc);
        next_blade = (next_blade + j + 1) % blades.size();
        placed = true;
      }
      if (!placed) arc += push_step_mm;
    }
    if (arc >= last) break;
    // Spread what is left evenly, so the last position lands on `last` and none is more than a
    // pitch from the previous one (a pushed position restarts the spacing).
    const int intervals = static_cast<int>(std::ceil((last - arc) / pitch - 1e-9));
    arc = intervals <= 1 ? last : arc + (last - arc) / intervals;
  }
}

void add_gauge_cutters(Layout& layout) {
  const int count = layout.design.layout.gauge_cutters_per_blade;
  const Profile& profile = layout.profile;
  for (const BladeInfo& blade : layout.blades) {
    for (int k = 0; k < count; ++k) {
      bool placed = false;
      for (double arc = profile.gauge_start(); arc <= profile.length() && !placed; arc += push_step_mm) {
        if (layout.clash(layout.candidate(blade, arc)) >= 0) continue;
        layout.accept(blade, arc);
        placed = true;
      }
      if (!placed)
        throw InputError("bit.layout.gauge_cutters_per_blade = " + std::to_string(count) + ": only " +
                         std::to_string(k) + " fit on the gauge line of blade " + std::to_string(blade.number) +
                         " (bit.profile.gauge_length = " + format_number(layout.design.profile.gauge_length_mm) + " mm)");
    }
  }
}

}  // namespace

std::vector<BladeInfo> blade_arrangement(const BladeDesign& d) {
  if (d.count < 1 || d.count > max_blades)
    throw InputError("bit.blades.count = " + std::to_string(d.count) + ": must be in [1, " +
                     std::to_string(max_blades) + "]");
  if (d.primary_count < 1 || d.primary_count > d.count)
    throw InputError("bit.blades.primary_count = " + std::to_string(d.primary_count) + ": must be in [1, " +
                     std::to_string(d.count) + "] (the blade count)");
  if (!d.angular_positions_rad.empty() && static_cast<int>(d.angular_positions_rad.size()) != d.count)
    throw InputError("bit.blades.angular_positions: lists " + std::to_string(d.angular_positions_rad.size()) +
                     " azimuths, the bit has " + std::to_string(d.count) + " blades");
  std::vector<BladeInfo> blades(d.count);
  for (int k = 0; k < d.count; ++k) {
    blades[k].number = k + 1;
    const double a = d.angular_positions_rad.empty() ? 2 * pi * k / d.count : d.angular_positions_rad[k];
    if (!std::isfinite(a)) throw InputError("bit.blades.angular_positions[" + std::to_string(k) + "]: not a number");
    blades[k].azimuth_rad = wrap_angle(a);
  }
  const double start = blades[0].azimuth_rad;
  std::stable_sort(blades.begin(), blades.end(), [start](const BladeInfo& a, const BladeInfo& b) {
    return wrap_angle(a.azimuth_rad - start) < wrap_angle(b.azimuth_rad - start);
  });
  // Gaps between neighbours in rotation order, the last one wrapping round to blade 1.
  for (int k = 0; k < d.count && d.count > 1; ++k) {
    const BladeInfo& a = blades[k];
    const BladeInfo& b = blades[(k + 1) % d.count];
    if (wrap_angle(b.azimuth_rad - a.azimuth_rad) < 1e-9)
      throw InputError("bit.blades.angular_positions: blades " + std::to_string(a.number) + " and " +
                       std::to_string(b.number) + " share the azimuth " + format_number(b.azimuth_rad * 180 / pi) + " deg");
  }
  for (auto& b : blades) b.primary = false;
  for (int j = 0; j < d.primary_count; ++j)
    blades[std::lround(static_cast<double>(j) * d.count / d.primary_count)].primary = true;
  return blades;
}

double smallest_blade_gap(const std::vector<BladeInfo>& blades) {
  double smallest = 2 * pi;
  for (std::size_t k = 0; k < blades.size() && blades.size() > 1; ++k)
    smallest = std::min(smallest, wrap_angle(blades[(k + 1) % blades.size()].azimuth_rad - blades[k].azimuth_rad));
  return smallest;
}

double outermost_cutter_arc(const Profile& profile, const CutterDesign& design, double from_arc_mm) {
  const CutterMeshes local = local_cutter_meshes(design);
  const double gauge_r = profile.gauge_radius();
  auto reached = [&](double arc) {
    return place_cutter(profile, design, local, 1, 0.0, arc).record.reach_max_mm >= gauge_r - reach_tolerance_mm;
  };
  // Usually the table touches the gauge line by the shoulder/gauge joint; a side-raked one may
  // need to climb it.
  const double end = profile.length();
  if (from_arc_mm >= end || reached(from_arc_mm)) return std::min(from_arc_mm, end);
  // No point of a table is farther from its contact point than its diameter, so the search
  // can start a diameter inside the gauge.
  const double scan_from = std::max(from_arc_mm, profile.arc_at_radius(std::max(0.0, gauge_r - design.diameter_mm)));
  double lo = scan_from, hi = end;
  for (double arc = scan_from + outer_scan_step_mm; arc < end; arc += outer_scan_step_mm) {
    if (reached(arc)) {
      hi = arc;
      break;
    }
    lo = arc;
  }
  if (!reached(hi)) return hi;  // the gauge line is too short for the table to touch it
  while (hi - lo > 1e-9) {
    const double mid = 0.5 * (lo + hi);
    (reached(mid) ? hi : lo) = mid;
  }
  return hi;
}

std::vector<PlacedCutter> lay_out_cutters(const BitDesign& design, const Profile& profile,
                                          const std::vector<BladeInfo>& blades) {
  const LayoutDesign& d = design.layout;
  const double gauge_r = profile.gauge_radius();
  if (d.radial_positions.empty()) {
    if (!(d.spacing_fraction > 0 && d.spacing_fraction <= 1))
      throw InputError("bit.layout.spacing_fraction = " + format_number(d.spacing_fraction) +
                       ": must be in (0, 1] so that neighbouring positions overlap");
    if (!(d.innermost_radius_mm >= 0 && d.innermost_radius_mm < gauge_r))
      throw InputError("bit.layout.innermost_radius = " + format_number(d.innermost_radius_mm) + " mm: must be in [0, " +
                       format_number(gauge_r) + ") mm");
    if (!(design.blades.secondary_start_mm >= 0 && design.blades.secondary_start_mm < gauge_r))
      throw InputError("bit.blades.secondary_start = " + format_number(design.blades.secondary_start_mm) +
                       " mm: must be in [0, " + format_number(gauge_r) + ") mm");
  }
  if (d.gauge_cutters_per_blade < 0)
    throw InputError("bit.layout.gauge_cutters_per_blade = " + std::to_string(d.gauge_cutters_per_blade) +
                     ": must not be negative");
  Layout layout{design, profile, blades, local_cutter_meshes(design.cutter), {}, {}, -1};
  if (d.radial_positions.empty())
    lay_out_automatic(layout);
  else
    lay_out_explicit(layout);
  add_gauge_cutters(layout);
  std::stable_sort(layout.placed.begin(), layout.placed.end(), [](const PlacedCutter& a, const PlacedCutter& b) {
    return a.arc_mm != b.arc_mm ? a.arc_mm < b.arc_mm : a.record.blade < b.record.blade;
  });
  std::map<int, int> rows;  // per blade, the rows given out so far
  for (std::size_t i = 0; i < layout.placed.size(); ++i) {
    Cutter& c = layout.placed[i].record;
    c.id = static_cast<int>(i) + 1;
    c.row = ++rows[c.blade];
  }
  return std::move(layout.placed);
}

}  // namespace bitsim::core
