#pragma once
/// @file cutter_sdf.hpp
/// @brief Internal to bitsim::voxel: the exact signed distance of a generated cutter's diamond
/// table (a chamfered cylinder, core::Cutter with cylindrical = true), with the region of the
/// nearest surface and the gradient, in the cutter's local frame.
///
/// Local frame (as core/cutter_geometry.hpp builds the meshes): the face in z' = 0 centred at
/// the origin, +z' the axis out of the face, the table in -t <= z' <= 0. The table is a solid of
/// revolution, so its 3D distance is the 2D distance, in the meridian half-plane (rho, z'), to
/// the section polygon: face (0,0)-(rf,0), chamfer (rf,0)-(r,-c), side (r,-c)-(r,-t), back
/// (r,-t)-(0,-t). The smooth cylinder stands for the inscribed facets of the mesh: the two
/// differ by at most r (1 - cos(pi / segments)) radially.

#include <algorithm>
#include <array>
#include <cmath>

#include "core/bit.hpp"

namespace bitsim::voxel {

struct CutterDistance {
  double phi = 0;                  ///< signed distance, mm (negative inside the table)
  core::CutterRegion region = core::CutterRegion::face;  ///< of the nearest surface
  core::Vec3 gradient = core::Vec3::UnitZ();  ///< unit gradient of phi, local frame
};

class CutterSdf {
public:
  explicit CutterSdf(const core::Cutter& c) {
    r_ = 0.5 * c.diameter_mm;
    t_ = c.table_thickness_mm;
    const double radial = c.chamfer_size_mm * std::tan(c.chamfer_angle_rad);
    rf_ = r_ - radial;
    c_ = c.chamfer_size_mm;
    // Section corners, in boundary order; segment i joins corner i and i + 1.
    corners_ = {{{0, 0}, {rf_, 0}, {r_, -c_}, {r_, -t_}, {0, -t_}}};
    for (int i = 0; i < 4; ++i) {
      const double er = corners_[i + 1][0] - corners_[i][0], ez = corners_[i + 1][1] - corners_[i][1];
      const double n = std::hypot(er, ez);
      edges_[i] = {er, ez};
      inverse_length2_[i] = n > 0 ? 1.0 / (n * n) : 0.0;
      // The boundary runs clockwise in (rho, z'), so (-ez, er) points out.
      normals_[i] = n > 0 ? std::array<double, 2>{-ez / n, er / n} : std::array<double, 2>{0.0, 1.0};
    }
  }

  double radius() const { return r_; }
  double thickness() const { return t_; }

  /// Signed distance only.
  double phi(const core::Vec3& p) const {
    const double rho = std::sqrt(p.x() * p.x() + p.y() * p.y());
    double best2 = 1e300;
    for (int i = 0; i < 4; ++i) best2 = std::min(best2, segment_distance2(rho, p.z(), i));
    const double d = std::sqrt(best2);
    return inside(rho, p.z()) ? -d : d;
  }

  /// Signed distance, region of the nearest surface and unit gradient (the hot path of the
  /// sweep: the distance of a convex solid is convex along any line, and the gradient's
  /// tangent lines bound it from below).
  CutterDistance evaluate(const core::Vec3& p) const {
    const double rho = std::sqrt(p.x() * p.x() + p.y() * p.y());
    double best2 = 1e300;
    int best = 0;
    std::array<double, 2> q{};
    for (int i = 0; i < 4; ++i) {
      const std::array<double, 2> qi = closest_point(rho, p.z(), i);
      const double d2 = (rho - qi[0]) * (rho - qi[0]) + (p.z() - qi[1]) * (p.z() - qi[1]);
      if (d2 < best2) { best2 = d2; best = i; q = qi; }
    }
    CutterDistance out;
    const double d = std::sqrt(best2);
    const bool in = inside(rho, p.z());
    out.phi = in ? -d : d;
    out.region = best == 0 ? core::CutterRegion::face
                 : best == 1 ? (c_ > 0 ? core::CutterRegion::chamfer : core::CutterRegion::face)
                             : core::CutterRegion::side;
    // Gradient: from the nearest boundary point toward p, flipped inside; on the boundary
    // itself, the outward normal of the nearest segment.
    double gr = rho - q[0], gz = p.z() - q[1];
    if (d > 1e-12) {
      gr /= d;
      gz /= d;
      if (in) { gr = -gr; gz = -gz; }
    } else {
      gr = normals_[best][0];
      gz = normals_[best][1];
    }
    const double inv_rho = rho > 1e-12 ? 1.0 / rho : 0.0;
    out.gradient = rho > 1e-12 ? core::Vec3(gr * p.x() * inv_rho, gr * p.y() * inv_rho, gz) : core::Vec3(gr, 0, gz);
    return out;
  }

private:
  bool inside(double rho, double z) const {
    if (z > 0 || z < -t_ || rho > r_) return false;
    if (c_ <= 0) return true;
    // Below the chamfer line from (rf, 0) to (r, -c).
    return (rho - rf_) * c_ + (z) * (r_ - rf_) <= 0 || rho <= rf_;
  }

  std::array<double, 2> closest_point(double rho, double z, int i) const {
    const auto& a = corners_[i];
    const auto& e = edges_[i];
    const double u = std::clamp(((rho - a[0]) * e[0] + (z - a[1]) * e[1]) * inverse_length2_[i], 0.0, 1.0);
    return {a[0] + u * e[0], a[1] + u * e[1]};
  }

  double segment_distance2(double rho, double z, int i) const {
    const auto q = closest_point(rho, z, i);
    return (rho - q[0]) * (rho - q[0]) + (z - q[1]) * (z - q[1]);
  }

  double r_ = 8, t_ = 2.5, rf_ = 8, c_ = 0;
  std::array<std::array<double, 2>, 5> corners_{};
  std::array<std::array<double, 2>, 4> edges_{};    ///< corner i + 1 - corner i
  std::array<double, 4> inverse_length2_{};         ///< of each edge; 0 for a zero-size chamfer
  std::array<std::array<double, 2>, 4> normals_{};  ///< outward, of each segment (a zero-size chamfer: the face's)
};

}  // namespace bitsim::voxel
