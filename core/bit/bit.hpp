#pragma once
/// @file bit.hpp
/// @brief A drill bit as engines and writers see it: parts with roles and closed surfaces in
/// the bit frame B, and the placement of every cutter.
///
/// Two sources produce a `Bit`: the parametric generator (bit_generator.hpp, templates in
/// bit_templates.hpp) and CAD import (bit_file.hpp). Everything downstream depends only on
/// this plain data.

#include <optional>
#include <string>
#include <vector>

#include "core/bit/bit_design.hpp"
#include "core/mesh/mesh.hpp"
#include "core/mesh/radial_bottom.hpp"

namespace bitsim::core {

/// What a part does to the rock.
enum class PartRole {
  cutter,     ///< cutting part: the diamond table of a cutter; removes rock
  substrate,  ///< contact part: the carbide substrate behind a diamond table
  blade,      ///< contact part: a blade, whose top carries the cutters
  gauge,      ///< contact part: a gauge pad
  body,       ///< contact part: the bit body
};
constexpr std::size_t part_role_count = static_cast<std::size_t>(PartRole::body) + 1;  // body is the last

/// "cutter", "substrate", "blade", "gauge", "body".
const char* to_string(PartRole role);
/// Inverse of to_string; nullopt for an unknown name.
std::optional<PartRole> part_role_from_string(const std::string& name);
inline bool removes_rock(PartRole role) { return role == PartRole::cutter; }

/// Regions of a cutter's diamond table, for splitting removed volume (docs/results.md, cutters.csv).
enum class CutterRegion { face = 0, chamfer = 1, side = 2 };
constexpr int cutter_region_count = 3;

/// One part: a closed, outward-oriented surface in B.
struct Part {
  std::string name;            ///< unique, e.g. "cutter_b1_03", "gauge_2"
  PartRole role = PartRole::body;
  TriangleMesh mesh;           ///< closed, outward, frame B, mm
  int cutter = -1;             ///< index into Bit::cutters for cutter and substrate parts, else -1
  int blade = -1;              ///< blade number (1-based) where meaningful, else -1
  /// For cutter parts: per-triangle region (CutterRegion), same length as mesh.triangles;
  /// empty when the part carries no region labels (e.g. a CAD cutter).
  std::vector<CutterRegion> triangle_regions;
  /// Convex pieces whose union is the part, frame B, for engines that sweep only convex solids:
  /// for an imported table that is not a chamfered cylinder, its closed shells when each is
  /// convex (core/mesh/convex_pieces.hpp); empty otherwise, and for generated parts.
  std::vector<TriangleMesh> convex_pieces;
};

/// The placement and geometry of one cutter, in B. Angles in rad, lengths in mm.
struct Cutter {
  int id = 0;                  ///< 1-based, in the order of Bit::cutters
  int blade = 1;               ///< 1-based blade number
  int row = 1;                 ///< 1-based rank on its blade from the centre (in its part names)
  double radius_mm = 0;        ///< radial distance of the face centre from the bit axis
  double height_mm = 0;        ///< z of the face centre in B
  double angular_position_rad = 0;  ///< azimuth of the face centre about +z from +x
  double profile_angle_rad = 0;     ///< angle of the profile normal from the bit axis (0 = flat bottom, pi/2 = gauge)
  /// Its geometry and orientation on the profile: diameter, table, substrate, chamfer, back
  /// and side rake, exposure (`segments` is the generator's faceting, unused for CAD cutters;
  /// the exposure NaN for a CAD cutter whose blade the bit file does not give).
  CutterDesign design;
  /// True when the diamond table is exactly the chamfered cylinder the fields above describe:
  /// generated cutters, and imported (CAD) tables that are such a cylinder up to their faceting
  /// (core/bit/cutter_fit.hpp); false for other imported tables, whose shape only their mesh gives
  /// (as convex pieces, Part::convex_pieces, where it is a union of convex shells).
  bool cylindrical = false;
  /// For an imported table not taken as a cylinder: why not, and, when it is not a union of
  /// convex shells either, why not that.
  std::string shape_note;
  Vec3 face_centre = Vec3::Zero();  ///< centre of the cutting face, B, mm
  Vec3 axis = Vec3::UnitY();        ///< unit cutter axis, pointing out of the face (toward the rock it meets)
  double reach_min_mm = 0;     ///< smallest radial distance any point of the diamond table has
  double reach_max_mm = 0;     ///< largest radial distance any point of the diamond table has
};

struct Bit {
  std::string name;            ///< template name or bit file name
  double diameter_mm = 0;      ///< nominal (gauge) diameter
  int blade_count = 0;
  std::vector<Cutter> cutters;
  std::vector<Part> parts;

  /// Largest radial distance any cutting part reaches, mm (the helix conservation radius).
  double reach_radius_mm() const;
  /// The bottom of the surface of revolution the cutting parts sweep turning about B's axis, in
  /// annuli `bin_mm` wide out to the reach radius.
  RadialBottom cutting_bottom(double bin_mm) const;
  /// Index of the diamond-table part of cutter `cutter_index`, or -1.
  int cutter_part(int cutter_index) const;
};

/// Every part of `bit` as a named mesh (its name, its mesh in B), in the parts' order: what the
/// mesh writers take.
std::vector<NamedMesh> part_meshes(const Bit& bit);

/// Smallest and largest distance from the z axis of a mesh's vertices (exact for the outer
/// bound of a polyhedron; the inner bound is the distance to the polyhedron, see the .cpp).
std::pair<double, double> radial_extent(const TriangleMesh& mesh);

}  // namespace bitsim::core
