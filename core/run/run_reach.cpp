#include "core/run/run_reach.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace bitsim::core {
namespace {

constexpr double margin_mm = 3.0;  // rock beyond the farthest reach of the bit

}  // namespace

RunReach run_reach(const Bit& bit, const Motion& motion, double end_time_s) {
  // Sample the run densely enough that no part moves more than a few millimetres between
  // samples: the box is then padded by that much.
  const int samples = 720;
  // Each pose as a matrix: every vertex of the bit is moved by each, twice.
  std::vector<RigidMap> poses;
  for (int i = 0; i <= samples; ++i) poses.emplace_back(motion.pose(end_time_s * i / samples));
  const auto radius = [](const Vec3& w) { return std::sqrt(w.x() * w.x() + w.y() * w.y()); };
  RunReach reach;
  double max_step = 0;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    if (i > 0) max_step = std::max(max_step, (poses[i].translation - poses[i - 1].translation).norm());
    for (const Part& part : bit.parts)
      for (const Vec3& v : part.mesh.vertices) {
        const Vec3 w = poses[i].apply(v);
        reach.box.extend(w);
        reach.max_radius_mm = std::max(reach.max_radius_mm, radius(w));
      }
  }
  const double pad = margin_mm + max_step + 0.5 * end_time_s / samples * motion.spin_rate_rad_s() *
                                                 reach.max_radius_mm;
  // The highest point of any part that comes within the pad of the outermost radius: above it
  // nothing reaches the hole wall.
  reach.wall_top_z = reach.box.min.z();
  for (const RigidMap& pose : poses)
    for (const Part& part : bit.parts)
      for (const Vec3& v : part.mesh.vertices) {
        const Vec3 w = pose.apply(v);
        if (radius(w) >= reach.max_radius_mm - pad) reach.wall_top_z = std::max(reach.wall_top_z, w.z());
      }
  reach.wall_top_z += pad;
  reach.box.min -= Vec3::Constant(pad);
  reach.box.max += Vec3::Constant(pad);
  reach.max_radius_mm += pad;
  return reach;
}

double rock_surface_estimate_mm2(const RunReach& reach) {
  const Vec3 size = reach.box.max - reach.box.min;
  const double wall = std::max(0.0, reach.wall_top_z - reach.box.min.z());
  return 2 * size.x() * size.y() + 2 * pi * reach.max_radius_mm * wall;
}

Box flat_rock_block(const Bit& bit, const Motion& motion, const RunReach& reach) {
  Box block = reach.box;
  if (motion.type() != MotionType::linear) {
    // The top the bit just touches at t = 0: its lowest cutting point.
    const Pose start = motion.pose(0);
    block.max.z() = std::numeric_limits<double>::infinity();
    for (const Part& part : bit.parts)
      if (removes_rock(part.role))
        for (const Vec3& v : part.mesh.vertices) block.max.z() = std::min(block.max.z(), start.apply(v).z());
  } else {
    // A scratch test's depth is measured from the surface Z = 0.
    block.max.z() = 0;
    const Pose end = motion.pose(motion.duration_s());
    double back = 1e300;
    for (const Vec3& v : bit.parts.at(bit.cutter_part(0)).mesh.vertices) back = std::min(back, end.apply(v).x());
    block.min.x() = 0;
    block.max.x() = back - 1.0;
  }
  return block;
}

}  // namespace bitsim::core
