#pragma once
/// @file bit_design.hpp
/// @brief The parameters of the parametric bit generator (docs/bits.md). A template
/// is one `BitDesign` value; config keys `bit.*` override its fields. Lengths mm, angles rad.
///
/// Profile (in the half plane r >= 0, z of frame B, face toward -z): a cone line from the
/// axis at z = 0 descending outward at `cone_angle` below the horizontal, tangent to the nose
/// arc (radius `nose_radius`, lowest point at radius `nose_position`), then the shoulder arc
/// (radius `shoulder_radius`) tangent to the nose arc and to the gauge, then the gauge line
/// r = diameter/2 rising `gauge_length`. This profile is the cutting profile: the envelope that
/// the cutters' cutting edges sweep. Blade tops lie `exposure` inside it.

#include <limits>
#include <string>
#include <vector>

#include "core/base/units.hpp"

namespace bitsim::core {

struct ProfileDesign {
  double cone_angle_rad = 20 * deg;   ///< angle of the cone line below the horizontal
  double nose_radius_mm = 50;         ///< radius of the nose arc
  double nose_position_mm = 55;       ///< radial position of the nose (lowest point of the profile)
  double shoulder_radius_mm = 15;     ///< radius of the shoulder arc joining the nose to the gauge
  double gauge_length_mm = 50;        ///< axial length of the gauge above the shoulder
};

struct CutterDesign {
  double diameter_mm = 16;
  double table_thickness_mm = 2.5;    ///< diamond table
  double substrate_length_mm = 10.5;  ///< carbide substrate behind the table
  double chamfer_size_mm = 0.4;       ///< axial leg of the edge chamfer; 0 = sharp edge
  double chamfer_angle_rad = 45 * deg;  ///< chamfer face angle from the cutter axis
  double back_rake_rad = 20 * deg;
  double side_rake_rad = 0;
  double exposure_mm = 4;             ///< cutting edge above the blade top, along the profile normal
  int segments = 72;                  ///< facets around the cutter circumference
};

/// How cutters are laid out on the blades.
struct LayoutDesign {
  /// Automatic coverage when `radial_positions` is empty: cutters spaced along the profile arc
  /// by `spacing_fraction` x cutter diameter from the innermost position outward, given out to
  /// the blades in turn in the order of rotation (a spiral), each position going to the next
  /// blade that reaches that radius.
  double spacing_fraction = 0.55;
  double innermost_radius_mm = 6;     ///< radial position of the first (centre) cutter
  /// Explicit layout: radial positions (mm) of the cutters of each blade, blade by blade; when
  /// given, must list one vector per blade.
  std::vector<std::vector<double>> radial_positions;
  int gauge_cutters_per_blade = 0;    ///< extra cutters on the gauge line (0 = none)
};

struct BladeDesign {
  int count = 6;
  int primary_count = 3;              ///< blades reaching the centre; the others start at `secondary_start`
  double secondary_start_mm = 35;     ///< radial position where secondary blades start
  std::vector<double> angular_positions_rad;  ///< azimuth of each blade; empty = evenly spaced from +x
  double width_mm = 18;               ///< tangential thickness of a blade behind the cutter faces
  double body_height_mm = 60;         ///< how far above the nose the blades join the body
};

/// The gauge pads, one behind each blade over the profile's gauge: from where the cutters stop
/// reaching the pads' radius up to the gauge's top (bit_generator.hpp).
struct GaugeDesign {
  double angular_width_rad = 15 * deg;
  double thickness_mm = 10;           ///< radial thickness of a pad
  double relief_mm = 0.25;            ///< pads ground this far under the gauge radius: pad radius = diameter/2 - relief
};

/// One entry of `bit.cutters`: a cutter of the laid-out bit chosen by id, or by blade and row
/// (its rank on the blade from the centre), with the values it takes instead of the layout's.
/// Unset values (NaN) keep the layout's. The edited cutter keeps its id, row and part names.
struct CutterEdit {
  static constexpr double unset = std::numeric_limits<double>::quiet_NaN();
  std::string key;                    ///< "bit.cutters.<i>", for messages
  int id = 0;                         ///< 0 = chosen by blade and row
  int blade = 0;
  int row = 0;
  double radius_mm = unset;           ///< radius of its face centre: moved along the profile to it
  double height_mm = unset;           ///< or height of its face centre (z in B), up the nose, shoulder and gauge
  double exposure_mm = unset;         ///< its cutting edge this far above the blade top
  double profile_angle_rad = unset;   ///< the normal it stands on, instead of the profile's at its point
  double back_rake_rad = unset;
  double side_rake_rad = unset;
  double diameter_mm = unset;
  double chamfer_size_mm = unset;
};

struct BitDesign {
  std::string name = "pdc-8.5in-6blade";
  double diameter_mm = 215.9;
  ProfileDesign profile;
  CutterDesign cutter;
  LayoutDesign layout;
  BladeDesign blades;
  GaugeDesign gauge;
  std::vector<CutterEdit> cutter_edits;  ///< applied in order after the layout
  bool with_body = true;              ///< false for `single-cutter`: no blades, pads or body
};

}  // namespace bitsim::core
