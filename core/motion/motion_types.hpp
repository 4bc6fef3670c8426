#pragma once
/// @file motion_types.hpp
/// @brief Internal to the kinematics layer: the concrete motions behind make_motion
/// (motion.hpp). Other code asks make_motion for a `Motion` and never names these classes.
///
/// Every constructor takes its own options (motion_options.hpp), checked where they entered.
/// Poses map B to W; twists are the analytic derivative of the pose (linear = velocity of the
/// B origin in W, angular in W).

#include <string>
#include <vector>

#include "core/motion/motion.hpp"

namespace bitsim::core {

/// Rotation about +Z of W (or of whichever frame it is applied in) by `angle_rad`.
inline Eigen::Quaterniond rotation_about_z(double angle_rad) {
  return axis_angle(Vec3::UnitZ(), angle_rad);
}

/// The pose p -> rotation * p + translation_mm (Pose::from without the round trip through a matrix).
inline Pose make_pose(const Eigen::Quaterniond& rotation, const Vec3& translation_mm) {
  Pose p;
  p.rotation = rotation;
  p.translation = translation_mm;
  return p;
}

/// The pose that only translates by `offset_mm`.
inline Pose translation(const Vec3& offset_mm) {
  return make_pose(Eigen::Quaterniond::Identity(), offset_mm);
}


/// `helix`: vertical hole, constant rop and bit speed w: Translate(0,0,-rop t) * Rz(-w t).
class HelixMotion final : public Motion {
public:
  explicit HelixMotion(const HelixOptions& options);
  Pose pose(double t_s) const override;
  Twist twist(double t_s) const override;
  double spin_rate_rad_s() const override { return spin_rad_s_; }
  double rop_mm_s() const override { return rop_mm_s_; }
  MotionType type() const override { return MotionType::helix; }
  /// The bit turning about the hole axis, which is its own.
  std::optional<SteadyState> steady_state() const override { return SteadyState{}; }

private:
  double rop_mm_s_;
  double spin_rad_s_;
};

/// `build` and `kickoff`: the bit face centre follows a hole path that runs straight down -Z for
/// `straight_length_mm` (kickoff; none for build), then bends toward the build direction on a circle of
/// curvature `build_rate_rad_per_mm` in the vertical plane of that direction. The bit axis is
/// tilted from the path tangent by `tilt_rad` toward the build direction, and the bit spins
/// about its own axis.
class CurvedHoleMotion final : public Motion {
public:
  explicit CurvedHoleMotion(const BuildOptions& options);
  explicit CurvedHoleMotion(const KickoffOptions& options);
  Pose pose(double t_s) const override;
  Twist twist(double t_s) const override;
  double spin_rate_rad_s() const override { return spin_rad_s_; }
  double rop_mm_s() const override { return rop_mm_s_; }
  MotionType type() const override { return type_; }
  /// The bit turning about its own axis, tilted from the hole's.
  std::optional<SteadyState> steady_state() const override;

private:
  CurvedHoleMotion(const BuildOptions& options, MotionType type, double straight_length_mm);
  /// Arc length drilled along the curve itself (0 on the straight part), mm.
  double curve_length_mm(double t_s) const;
  /// Orientation of the non-spinning bit: rotation about tilt_axis_ by tilt + curve angle.
  Eigen::Quaterniond inclination(double t_s) const;

  MotionType type_;
  double rop_mm_s_;
  double spin_rad_s_;
  double tilt_rad_;
  double curvature_per_mm_;
  double straight_length_mm_;
  Vec3 build_direction_;  ///< horizontal unit vector d
  Vec3 tilt_axis_;        ///< (-Z) x d: rotating -Z about it turns the bit toward d
};

/// `motor`: bent-housing motor in rotating mode. The housing below the bend turns with the
/// string about the hole axis; the bit turns relative to the housing about its own (bent) axis.
class MotorMotion final : public Motion {
public:
  explicit MotorMotion(const MotorOptions& options);
  Pose pose(double t_s) const override;
  Twist twist(double t_s) const override;
  double spin_rate_rad_s() const override { return string_rad_s_ + motor_rad_s_; }
  double rop_mm_s() const override { return rop_mm_s_; }
  MotionType type() const override { return MotionType::motor; }
  /// Rotating: the housing turning about the hole axis, the bit on it at the eccentricity and
  /// bend, turning about its own axis where the motor turns it. Sliding (no string rotation): the
  /// bit turning about its own axis only, tilted and off the hole axis.
  std::optional<SteadyState> steady_state() const override;

private:
  double rop_mm_s_;
  double string_rad_s_;
  double motor_rad_s_;
  Pose lower_housing_;  ///< B at t = 0 relative to the string frame: face centre at (e, 0, 0)
};

/// `whirl`: the bit centre orbits the hole axis at `whirl_radius_mm` and `whirl_rate_rad_s`
/// (positive = forward, same sense as the bit) while the bit spins at `rotation_rate_rad_s`.
class WhirlMotion final : public Motion {
public:
  explicit WhirlMotion(const WhirlOptions& options);
  Pose pose(double t_s) const override;
  Twist twist(double t_s) const override;
  double spin_rate_rad_s() const override { return spin_rad_s_; }
  double rop_mm_s() const override { return rop_mm_s_; }
  MotionType type() const override { return MotionType::whirl; }
  /// The bit's centre on its orbit about the hole axis, the bit turning about its own axis
  /// relative to the orbit unless it turns with it.
  std::optional<SteadyState> steady_state() const override;

private:
  double rop_mm_s_;
  double spin_rad_s_;
  double whirl_radius_mm_;
  double whirl_rate_rad_s_;
};

/// `linear`: single-cutter scratch test. The bit's first cutter is turned about Z so that its
/// face looks along +X, and translated along +X at `speed_mm_s` at constant depth.
/// @throw InputError when the bit has no first cutter with a diamond-table part, or when that
///        cutter's axis is vertical (no forward direction).
class LinearMotion final : public Motion {
public:
  LinearMotion(const LinearOptions& options, const Bit& bit);
  Pose pose(double t_s) const override;
  Twist twist(double t_s) const override;
  double spin_rate_rad_s() const override { return 0; }
  double rop_mm_s() const override { return 0; }
  double duration_s() const override { return duration_s_; }
  MotionType type() const override { return MotionType::linear; }

private:
  Pose start_;  ///< pose at t = 0
  double speed_mm_s_;
  double duration_s_;
};

/// `vtl`: single cutter on a vertical turret lathe. W is the frame of the turning rock disk, so
/// the cutter orbits the disk axis (the Z axis) like a bit cutter and descends
/// `depth_per_rev_mm` per revolution. At t = 0 the cutter is turned to azimuth 0 (keeping its
/// angle to its travel) and slid along +X until its lowest point (the mean of the vertices
/// within 1e-9 mm of the lowest) is at radius `radius_mm` exactly, z = 0; that point then
/// sits asin(y / radius) off +X, where y is its lateral offset from the cutter's radial line.
/// @throw InputError when the bit has no first cutter with a diamond-table part, or when
///        `radius_mm` is too small to place the cutter's lowest point on.
class VtlMotion final : public Motion {
public:
  VtlMotion(const VtlOptions& options, const Bit& bit);
  Pose pose(double t_s) const override;
  Twist twist(double t_s) const override;
  double spin_rate_rad_s() const override { return spin_rad_s_; }
  double rop_mm_s() const override { return rop_mm_s_; }
  MotionType type() const override { return MotionType::vtl; }

private:
  Pose start_;  ///< pose at t = 0: cutter's lowest point at (~radius, ~0, 0)
  double spin_rad_s_;
  double rop_mm_s_;
};

/// `table`: piecewise interpolation of samples (lerp of the position, slerp of the rotation),
/// holding the end poses outside the sampled time span (twist 0 there). The twist is constant
/// per segment. Nominal rates over the sampled span [t_first, t_last]: spin = |signed rotation
/// about the bit's own axis| / span, rop = drop in Z of the B origin / span (negative when the
/// table pulls up); both 0 for a single sample.
class TableMotion final : public Motion {
public:
  /// `samples`: non-empty, strictly increasing in time, unit quaternions (read_pose_table checks).
  explicit TableMotion(std::vector<PoseSample> samples);
  Pose pose(double t_s) const override;
  Twist twist(double t_s) const override;
  double spin_rate_rad_s() const override { return spin_rad_s_; }
  double rop_mm_s() const override { return rop_mm_s_; }
  double duration_s() const override { return samples_.back().t_s; }
  MotionType type() const override { return MotionType::table; }

private:
  /// Constant rates between samples i and i + 1.
  struct Segment {
    Vec3 linear_mm_s;      ///< (p1 - p0) / dt
    Vec3 rotation_axis;    ///< unit axis (W) of q1 q0^-1, taken the short way round
    double rotation_rad;   ///< its angle, in [0, pi]
  };
  /// Index i of the segment with t_i <= t < t_{i+1}; t must lie inside the sampled span.
  std::size_t segment_at(double t_s) const;

  std::vector<PoseSample> samples_;
  std::vector<Segment> segments_;
  double spin_rad_s_ = 0;
  double rop_mm_s_ = 0;
};

}  // namespace bitsim::core
