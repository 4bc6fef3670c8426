#pragma once
/// @file pose.hpp
/// @brief Rigid placements of the bit frame B in the world (hole) frame W, and their rates.
///
/// Frames (docs/conventions.md):
/// - World / hole frame W: origin at the bit face centre at t = 0, +Z up out of the hole; the
///   undrilled rock lies below (Z < 0).
/// - Bit frame B: origin on the bit axis at the bit face centre, +z along the axis toward the
///   drill string (the face points to -z), +x through blade 1.
/// A bit turning "to the right" (clockwise seen from the surface, as drill strings do) turns
/// about -z of its own frame.
/// Lengths are mm, times s, angles rad.

#include <Eigen/Geometry>

namespace bitsim::core {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Vec2 = Eigen::Vector2d;  ///< a point of a plane, such as (r, z) in a meridian half-plane, mm

/// Maps a point p given in B to W: p_W = rotation * p_B + translation.
struct Pose {
  Eigen::Quaterniond rotation = Eigen::Quaterniond::Identity();  ///< unit quaternion, B -> W
  Vec3 translation = Vec3::Zero();  ///< position of the B origin in W, mm

  static Pose identity() { return {}; }
  static Pose from(const Mat3& rotation_matrix, const Vec3& translation_mm);

  Vec3 apply(const Vec3& point_b) const { return rotation * point_b + translation; }
  Vec3 rotate(const Vec3& vector_b) const { return rotation * vector_b; }
  Mat3 matrix() const { return rotation.toRotationMatrix(); }
  Pose inverse() const;

  /// Composition: (a * b).apply(p) == a.apply(b.apply(p)).
  Pose operator*(const Pose& inner) const;
};

/// A pose as a matrix, cheaper than the quaternion to apply to many points.
struct RigidMap {
  Mat3 rotation;
  Vec3 translation;
  explicit RigidMap(const Pose& pose) : rotation(pose.matrix()), translation(pose.translation) {}
  Vec3 apply(const Vec3& p) const { return rotation * p + translation; }
};

/// Rigid-body velocity of the bit, all in W.
struct Twist {
  Vec3 linear_mm_s = Vec3::Zero();     ///< velocity of the B origin, in W, mm/s
  Vec3 angular_rad_s = Vec3::Zero();   ///< angular velocity, in W, rad/s

  /// Velocity (W, mm/s) of the material point of the bit that is at `point_w` when the B origin
  /// is at `origin_w`.
  Vec3 velocity_at(const Vec3& point_w, const Vec3& origin_w) const {
    return linear_mm_s + angular_rad_s.cross(point_w - origin_w);
  }
};

/// Rotation by `angle_rad` about the unit `axis` (right-handed).
Eigen::Quaterniond axis_angle(const Vec3& axis, double angle_rad);

/// Angle (rad, in [0, pi]) of the rotation taking a to b.
double rotation_angle_between(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b);

}  // namespace bitsim::core
