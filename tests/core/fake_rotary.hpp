#pragma once
/// @file fake_rotary.hpp
/// @brief A helix-like motion for tests of what is made of a run's records: the bit turns about
/// -z at `spin` and descends at `rop`, from the origin at t = 0.

#include "core/base/units.hpp"
#include "core/motion/motion.hpp"

namespace bitsim::test {

class FakeRotary final : public core::Motion {
public:
  double spin = 2 * core::pi;  ///< rad/s: 60 rpm
  double rop = 1;              ///< mm/s
  core::Pose pose(double t) const override {
    core::Pose p;
    p.rotation = core::axis_angle(-core::Vec3::UnitZ(), spin * t);
    p.translation = core::Vec3(0, 0, -rop * t);
    return p;
  }
  core::Twist twist(double) const override { return {core::Vec3(0, 0, -rop), core::Vec3(0, 0, -spin)}; }
  double spin_rate_rad_s() const override { return spin; }
  double rop_mm_s() const override { return rop; }
  core::MotionType type() const override { return core::MotionType::helix; }
};

}  // namespace bitsim::test
