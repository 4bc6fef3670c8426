#pragma once
/// @file cutter_orientation.hpp
/// @brief A cutter's profile angle, back rake, side rake and exposure read back from its
/// placement in B, with the definitions the generator places cutters by (cutter_placement.hpp):
/// for an imported (CAD) cutter, and to check the generator against.
///
/// At a cutter of azimuth phi (of its face centre) the cutting direction is c (sin phi, -cos
/// phi, 0) and the profile normal m (sin a e_r - cos a z, a the profile angle). The generator
/// turns the axis c toward m by the back rake, then about m by the side rake:
///   axis = cos(back) (cos(side) c + sin(side) m x c) + sin(back) m,
/// so back = asin(axis . m) and side = atan2(axis . (m x c), axis . c), whatever point the
/// cutter was turned about to give it that axis.

#include <optional>

#include "core/mesh/mesh.hpp"

namespace bitsim::core {

struct CutterOrientation {
  double profile_angle_rad = 0;
  double back_rake_rad = 0;
  double side_rake_rad = 0;
};

/// The unit profile normal of profile angle `angle_rad` in the meridian half-plane at azimuth
/// `azimuth_rad`: sin a e_r - cos a z.
Vec3 profile_normal_on(double azimuth_rad, double angle_rad);
/// The same in the meridian half-plane of `point`.
Vec3 profile_normal_at(const Vec3& point, double angle_rad);

/// The rakes of `unit_axis` at `face_centre` on the profile normal of angle `profile_angle_rad`.
CutterOrientation orientation_on(const Vec3& face_centre, const Vec3& unit_axis, double profile_angle_rad);

/// The orientation when the profile normal is not known: the axis taken as free of side rake,
/// the normal as what of it is not along the cutting direction (turned out of the bit). Right
/// for a cutter without side rake; one with side rake reads a normal turned by it, and a back
/// rake near sqrt(back^2 + side^2).
CutterOrientation orientation_without_side_rake(const Vec3& face_centre, const Vec3& unit_axis);

/// How far the table's cutting edge stands out beyond the blade's top along the profile normal
/// `unit_normal` at the face centre, mm: both taken in the meridian half-plane of the face
/// centre (every point turned about the bit axis into it), the edge as the table's farthest
/// vertex along the normal, the top as the blade's farthest surface point (edges sampled 0.05 mm
/// apart) within 0.25 mm of the normal line through the face centre. nullopt when no point of
/// the blade lies on that line (the cutter overhangs the blade's end).
std::optional<double> exposure_above_blade(const TriangleMesh& table, const Vec3& face_centre, const Vec3& unit_normal,
                                           const TriangleMesh& blade);

/// The centre and unit outward normal of a table mesh's front face: the plane facets of the
/// largest summed area whose normal is along +-`axis_hint` (the front or the back disc of a
/// cylinder), taken with the sign of the hint, and the centre of the vertices on the front face
/// (its rim's, evenly spaced on a faceted cylinder). nullopt when no facet is within 30 deg of
/// the hint.
std::optional<std::pair<Vec3, Vec3>> table_face(const TriangleMesh& table, const Vec3& axis_hint);

}  // namespace bitsim::core
