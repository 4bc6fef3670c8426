#pragma once
/// @file cutter_placement.hpp
/// @brief Puts one cutter of a parametric bit on a blade at a profile position, in frame B, and
/// tells whether two placed cutters clash.
///
/// Conventions (frame B, docs/conventions.md): blade k's front plane is the half-plane at its
/// azimuth phi; the bit turns about -z, so a point at azimuth phi moves along the cutting
/// direction c(phi) = (sin phi, -cos phi, 0). At the profile point P (arc position s) with
/// outward normal m (the profile normal turned into the blade plane):
/// - axis (out of the face) a = cos(back_rake) c + sin(back_rake) m, then turned about m by the
///   side rake (right-handed): with back rake the face looks forward and down into the rock;
/// - the face centre lies on the normal line through P, inside the profile, at the depth where
///   the table just touches the profile: the largest signed distance of its vertices from the
///   profile is 0. The distance is measured in the meridian half-plane, i.e. after turning every
///   table vertex about the bit axis into the blade plane: the profile is the envelope the
///   cutting edges sweep as the bit turns. (The touching vertex is near P, not exactly at it.)
/// - the local +x' of the cutter points to the rim point deepest along m, so a rim vertex, not
///   a facet's chord, is what touches the profile.

#include "core/bit/bit.hpp"
#include "core/bit/bit_design.hpp"
#include "core/bit/cutter_geometry.hpp"
#include "core/bit/profile.hpp"

namespace bitsim::core {

/// A cutter placed in B: its record and meshes.
struct PlacedCutter {
  Cutter record;        ///< everything but id and row, which the layout sets
  CutterMeshes meshes;  ///< table and substrate in B
  double arc_mm = 0;    ///< profile arc position of the point P the cutter is placed at
};

/// Cutting direction (unit, B) of a point at azimuth `azimuth_rad`: (sin phi, -cos phi, 0).
Vec3 cutting_direction(double azimuth_rad);

/// The profile point and normal at arc position `arc_mm`, as 3D point/vector in the half-plane
/// at `azimuth_rad`.
Vec3 profile_point_3d(const Profile& profile, double arc_mm, double azimuth_rad);
Vec3 profile_normal_3d(const Profile& profile, double arc_mm, double azimuth_rad);

/// Where a cutter edited in the config (bit.cutters) departs from the profile at its point:
/// the normal it stands on, and how far its edge stands out beyond the profile along it.
struct PlacementOffset {
  double profile_angle_rad = 0;  ///< the normal (sin a, -cos a) in the meridian plane, used when `turned`
  bool turned = false;
  double outward_mm = 0;         ///< its exposure minus the design's: > 0 stands proud of the profile
};

/// Places a cutter of shape and orientation `design` on blade `blade` (1-based) whose front
/// plane is at `azimuth_rad`, at profile arc position `arc_mm`. `local` must be
/// local_cutter_meshes(design). With an `offset`, the cutter stands on its normal instead of the
/// profile's, and is moved out along it by its `outward_mm` after touching the profile.
/// The record's exposure is the design's plus `outward_mm`.
PlacedCutter place_cutter(const Profile& profile, const CutterDesign& design, const CutterMeshes& local, int blade,
                          double azimuth_rad, double arc_mm, const PlacementOffset& offset = {});

/// `cutter` turned about the bit axis by `angle_rad` and put on blade `blade`. Placement
/// commutes with turns about the axis, so this is the cutter placed at the same arc position on
/// a blade `angle_rad` further round, without solving for its depth again.
Cutter turned_about_axis(const Cutter& cutter, double angle_rad, int blade);
/// As above, with the meshes turned too and the reach measured on the turned table.
PlacedCutter turned_about_axis(const PlacedCutter& cutter, double angle_rad, int blade);

/// True when the two cutters (table plus substrate) may come closer than `clearance_mm`. Each
/// cutter lies within its radius of its axis segment (face centre to substrate end), so axis
/// segments at least two radii plus the clearance apart cannot clash; closer ones count as a
/// clash (conservative where the axes converge behind the faces).
bool cutters_clash(const Cutter& a, const Cutter& b, double clearance_mm);

}  // namespace bitsim::core
