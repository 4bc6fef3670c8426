/// @file motion_lab.cpp
/// @brief The single-cutter laboratory motions: linear (scratch test) and vtl (vertical turret
/// lathe). Both place the bit so that its first cutter's diamond table sits where the test
/// rig holds it; the rest of the bit moves along rigidly and is not the test's concern.

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/base/error.hpp"
#include "core/base/text.hpp"
#include "core/motion/motion_types.hpp"

namespace bitsim::core {
namespace {

constexpr double two_pi = 2.0 * pi;
/// Vertices within this height of the lowest one count as "the lowest point" together, so a
/// flat-bottomed table gives the centre of its bottom rather than an arbitrary corner.
constexpr double lowest_tolerance_mm = 1e-9;

/// The diamond table of the bit's first cutter, frame B.
/// @throw InputError when the bit has no such part.
const TriangleMesh& first_cutter_table(const Bit& bit, MotionType type) {
  const int part = bit.cutters.empty() ? -1 : bit.cutter_part(0);
  if (part < 0 || part >= static_cast<int>(bit.parts.size()) ||
      bit.parts[static_cast<std::size_t>(part)].mesh.vertices.empty()) {
    throw InputError(std::string("motion.type: '") + to_string(type) +
                     "' moves the bit's first cutter, but bit '" + bit.name +
                     "' has no first cutter with a diamond-table part");
  }
  return bit.parts[static_cast<std::size_t>(part)].mesh;
}

std::vector<Vec3> rotated(const std::vector<Vec3>& points, const Eigen::Quaterniond& rotation) {
  std::vector<Vec3> out;
  out.reserve(points.size());
  for (const Vec3& p : points) out.push_back(rotation * p);
  return out;
}

/// Mean of the points lying at the smallest z (see lowest_tolerance_mm).
Vec3 lowest_point(const std::vector<Vec3>& points) {
  double min_z = std::numeric_limits<double>::infinity();
  for (const Vec3& p : points) min_z = std::min(min_z, p.z());
  Vec3 sum = Vec3::Zero();
  int count = 0;
  for (const Vec3& p : points) {
    if (p.z() <= min_z + lowest_tolerance_mm) {
      sum += p;
      ++count;
    }
  }
  return sum / count;
}

}  // namespace

// ---- linear --------------------------------------------------------------------------------

LinearMotion::LinearMotion(const LinearOptions& options, const Bit& bit) : speed_mm_s_(options.speed_mm_s) {
  const TriangleMesh& table = first_cutter_table(bit, MotionType::linear);
  const Cutter& cutter = bit.cutters.front();
  const Vec3& axis = cutter.axis;
  // The cutter cuts toward where its face looks; only the horizontal part of that is a
  // direction of travel, the rest (back rake) must stay as designed.
  const double horizontal = std::hypot(axis.x(), axis.y());
  if (!(horizontal > 1e-9 * axis.norm())) {
    throw InputError("motion.type: 'linear' needs a first cutter whose axis is not vertical (cutter " +
                     std::to_string(cutter.id) + " of bit '" + bit.name + "' has no forward direction)");
  }
  const Eigen::Quaterniond face_forward = rotation_about_z(-std::atan2(axis.y(), axis.x()));

  const std::vector<Vec3> vertices = rotated(table.vertices, face_forward);
  double min_x = std::numeric_limits<double>::infinity();
  double max_x = -min_x;
  double min_z = min_x;
  for (const Vec3& v : vertices) {
    min_x = std::min(min_x, v.x());
    max_x = std::max(max_x, v.x());
    min_z = std::min(min_z, v.z());
  }
  // Centre the scratch on y = 0 through the face centre, so a finite rock block about the X
  // axis is cut symmetrically.
  const double face_y = (face_forward * cutter.face_centre).y();
  const Vec3 offset(-1.0 - max_x, -face_y, -options.depth_mm - min_z);
  start_ = make_pose(face_forward, offset);
  // From the front 1 mm before X = 0 to the back 1 mm past X = length.
  duration_s_ = (options.length_mm + (max_x - min_x) + 2.0) / speed_mm_s_;
}

Pose LinearMotion::pose(double t_s) const {
  return translation(Vec3(speed_mm_s_ * t_s, 0, 0)) * start_;
}

Twist LinearMotion::twist(double /*t_s*/) const {
  Twist v;
  v.linear_mm_s = Vec3(speed_mm_s_, 0, 0);
  return v;
}

// ---- vtl -----------------------------------------------------------------------------------

VtlMotion::VtlMotion(const VtlOptions& options, const Bit& bit)
    : spin_rad_s_(options.rotation_rate_rad_s),
      rop_mm_s_(options.depth_per_rev_mm * options.rotation_rate_rad_s / two_pi) {
  const TriangleMesh& table = first_cutter_table(bit, MotionType::vtl);
  const Cutter& cutter = bit.cutters.front();
  // Turning the cutter's azimuth to 0 keeps its orientation to the orbit tangent as on the bit.
  const Eigen::Quaterniond to_x_axis = rotation_about_z(-cutter.angular_position_rad);
  const Vec3 lowest = lowest_point(rotated(table.vertices, to_x_axis));
  const double radius = options.radius_mm;
  if (!(radius > std::abs(lowest.y()))) {
    throw InputError("motion.radius: must exceed the lateral offset of the cutter's lowest point, " +
                     format_number(std::abs(lowest.y())) + " mm (got " + format_number(radius) + " mm)");
  }
  // Slide along +X until the lowest point is at exactly the cut radius, then lift it to z = 0.
  const double shift_x = std::sqrt(radius * radius - lowest.y() * lowest.y()) - lowest.x();
  start_ = make_pose(to_x_axis, Vec3(shift_x, 0, -lowest.z()));
}

Pose VtlMotion::pose(double t_s) const {
  return make_pose(rotation_about_z(-spin_rad_s_ * t_s), Vec3(0, 0, -rop_mm_s_ * t_s)) * start_;
}

Twist VtlMotion::twist(double t_s) const {
  const Vec3 spin = -spin_rad_s_ * Vec3::UnitZ();
  const Vec3 origin = pose(t_s).translation;
  Twist v;
  v.linear_mm_s = Vec3(0, 0, -rop_mm_s_) + spin.cross(Vec3(origin.x(), origin.y(), 0));
  v.angular_rad_s = spin;
  return v;
}

}  // namespace bitsim::core
