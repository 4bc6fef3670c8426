#include "core/run/steady_hole.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/base/error.hpp"
#include "core/base/units.hpp"
#include "core/mesh/radial_bottom.hpp"

namespace bitsim::core {
namespace {

constexpr double unreached = std::numeric_limits<double>::infinity();

// Distance from p to the segment a -> b, or to the ray from a through b when `ray`.
double segment_distance(const Vec2& p, const Vec2& a, const Vec2& b, bool ray = false) {
  const Vec2 ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, ray ? unreached : 1.0) : 0.0;
  return (p - (a + t * ab)).norm();
}

// Marks in `keep` the points of line[first..last] the polyline needs to pass within `tolerance`
// of every point it drops (Douglas-Peucker).
void keep_points(const std::vector<Vec2>& line, std::size_t first, std::size_t last, double tolerance,
                 std::vector<bool>& keep) {
  double worst = 0;
  std::size_t at = first;
  for (std::size_t i = first + 1; i < last; ++i)
    if (const double d = segment_distance(line[i], line[first], line[last]); d > worst) {
      worst = d;
      at = i;
    }
  if (worst <= tolerance) return;
  keep[at] = true;
  keep_points(line, first, at, tolerance, keep);
  keep_points(line, at, last, tolerance, keep);
}


// The cutting parts' (r, z) profile about B's axis, found from their triangles' edges sampled a
// bin apart: in each band of heights a bin high, the point of largest radius (radius is convex
// along any line across a triangle, so that point lies on an edge).
struct OuterSide {
  double z0 = 0;              ///< bottom of the first band
  std::vector<Vec2> points;   ///< (r, z) per band; r < 0 where no part reaches that height
};

OuterSide outer_side(const Bit& bit, double bin) {
  double z_lo = unreached, z_hi = -unreached;
  for (const Part& part : bit.parts)
    if (removes_rock(part.role))
      for (const Vec3& v : part.mesh.vertices) {
        z_lo = std::min(z_lo, v.z());
        z_hi = std::max(z_hi, v.z());
      }
  OuterSide side{z_lo, std::vector<Vec2>(static_cast<std::size_t>(std::ceil((z_hi - z_lo) / bin)) + 1, Vec2(-1, 0))};
  for (const Part& part : bit.parts)
    if (removes_rock(part.role))
      for_each_edge_point(part.mesh, bin, [&](const Vec3& p) {
        const double r = std::hypot(p.x(), p.y());
        Vec2& band = side.points[std::min(side.points.size() - 1, static_cast<std::size_t>((p.z() - z_lo) / bin))];
        if (r > band.x()) band = Vec2(r, p.z());
      });
  return side;
}

// The bottom about H's axis of the cutting parts placed in H by `placed`, not turning on their
// own axis.
std::vector<double> carried_bottom(const Bit& bit, const Pose& placed, double bin, double& reach) {
  std::vector<TriangleMesh> cutting;
  for (const Part& part : bit.parts) {
    if (!removes_rock(part.role)) continue;
    cutting.push_back(transformed(part.mesh, placed));
    for (const Vec3& v : cutting.back().vertices) reach = std::max(reach, std::hypot(v.x(), v.y()));
  }
  RadialBottom bottom(bin, reach);
  for (const TriangleMesh& mesh : cutting) bottom.add_mesh(mesh);
  return bottom.lowest_z();
}

// The bottom about H's axis of the body the cutting parts sweep turning about B's axis with B
// placed in H by `placed`. That body is the surface of revolution about B's axis of the parts'
// (r, z) profile, so its lowest points in H lie on the circles of the profile's bottom (the
// lowest z at each radius) and of its outer side. Each circle is taken in chords, mapped to H
// and lowered into H's annuli as (rho, z) segments: chords short enough that neither the
// circle's sagitta nor rho's departure from a straight line in (rho, z) exceeds an eighth of a
// bin, each split where it passes nearest H's axis (where rho turns). Any point of the body
// lowers the bottom rightly; these are the ones it needs.
std::vector<double> revolved_bottom(const Bit& bit, const Pose& placed, double bin, double& reach) {
  const double reach_b = bit.reach_radius_mm();
  const std::vector<double> lowest = bit.cutting_bottom(bin).lowest_z();
  std::vector<Vec2> circles;  // (r, z) in B
  for (std::size_t k = 0; k < lowest.size(); ++k)
    if (std::isfinite(lowest[k])) circles.emplace_back(std::min(reach_b, (k + 0.5) * bin), lowest[k]);
  for (const Vec2& p : outer_side(bit, bin).points)
    if (p.x() >= 0) circles.push_back(p);

  const double deviation = bin / 8;
  std::vector<std::pair<Vec2, Vec2>> segments;  // (rho, z) in H
  const auto rho_z = [](const Vec3& h) { return Vec2(std::hypot(h.x(), h.y()), h.z()); };
  reach = 0;
  for (const Vec2& c : circles) {
    const double r = c.x();
    const Vec3 centre = placed.apply(Vec3(0, 0, c.y()));
    const double nearest = std::max(0.0, std::abs(std::hypot(centre.x(), centre.y()) - r));  // of the circle to H's axis
    const double chord = std::max(bin / 2, std::sqrt(8 * deviation * std::min(r, nearest)));
    const int chords = std::max(4, static_cast<int>(std::ceil(2 * pi * r / chord)));
    Vec3 previous = placed.apply(Vec3(r, 0, c.y()));
    for (int i = 1; i <= chords; ++i) {
      const double phi = 2 * pi * i / chords;
      const Vec3 next = placed.apply(Vec3(r * std::cos(phi), r * std::sin(phi), c.y()));
      const Vec3 step = next - previous;
      const double across = step.x() * step.x() + step.y() * step.y();
      const double at = across > 0 ? -(previous.x() * step.x() + previous.y() * step.y()) / across : 0.0;
      if (at > 0 && at < 1) {
        const Vec3 turn = previous + at * step;
        segments.emplace_back(rho_z(previous), rho_z(turn));
        segments.emplace_back(rho_z(turn), rho_z(next));
      } else {
        segments.emplace_back(rho_z(previous), rho_z(next));
      }
      reach = std::max(reach, segments.back().second.x());
      previous = next;
    }
  }
  RadialBottom bottom(bin, reach);
  for (const auto& [a, b] : segments) bottom.add_segment(a, b);
  return bottom.lowest_z();
}

bool is_identity(const Eigen::Quaterniond& q) { return q.coeffs() == Eigen::Quaterniond::Identity().coeffs(); }

}  // namespace

SteadyHole::SteadyHole(const Bit& bit, const SteadyState& state, const SteadyHoleOptions& options)
    : bin_(options.resolution_mm), lean_from_z_(unreached) {
  using Turning = SteadyState::Turning;
  bool any = false;
  for (const Part& part : bit.parts) any = any || removes_rock(part.role);
  if (!any) throw InputError("rock.initial = steady: the bit has no cutting part to shape the hole");

  // A bit turning about its own axis alone is drawn in its own frame; else in H.
  const Pose& placed = state.bit_in_hole;
  const bool centred = is_identity(placed.rotation) && placed.translation.isZero(0);
  const bool own_axis = state.turning == Turning::own_axis || (state.turning == Turning::both && centred);
  frame_to_world_ = own_axis ? state.hole_to_world * placed : state.hole_to_world;
  const Pose to_frame = own_axis ? Pose{} : placed;  // B -> the profile's frame
  const bool revolved_twice = state.turning == Turning::both && !centred;

  // The highest z any part reaches, for the wall to stand above every part, so that gauge pads
  // rub a wall rather than its rim. A point at radius r turning about B's axis reaches
  // r |(R_zx, R_zy)| above its centre's height in H.
  const Mat3 rotation = to_frame.matrix();
  const double tilt = revolved_twice ? std::hypot(rotation(2, 0), rotation(2, 1)) : 0.0;
  double top = -unreached;
  for (const Part& part : bit.parts)
    for (const Vec3& v : part.mesh.vertices) {
      const Vec3 centre = revolved_twice ? Vec3(0, 0, v.z()) : v;  // of the circle v turns on
      top = std::max(top, to_frame.apply(centre).z() + tilt * std::hypot(v.x(), v.y()));
    }
  wall_top_ = options.wall_top_mm != 0 ? options.wall_top_mm : top + 10.0;

  if (own_axis) {
    reach_ = bit.reach_radius_mm();
    bottom_ = bit.cutting_bottom(bin_).lowest_z();
  } else if (revolved_twice) {
    bottom_ = revolved_bottom(bit, placed, bin_, reach_);
  } else {
    bottom_ = carried_bottom(bit, placed, bin_, reach_);
  }

  // A bit tilted from the hole and turning on its own axis alone: the wall its gauge cuts rises
  // along the hole's axis, leaning in B, from the highest point where the cutting parts reach
  // the reach radius.
  if (own_axis && !is_identity(placed.rotation)) {
    const Vec3 up = placed.rotation.conjugate() * Vec3::UnitZ();
    lean_ = Vec2(up.x() / up.z(), up.y() / up.z());
    double from = -unreached;
    for (const Vec2& p : outer_side(bit, bin_).points)
      if (p.x() >= reach_ - bin_) from = std::max(from, p.y());
    lean_from_z_ = from;
  }

  const std::size_t bins = bottom_.size();
  // Polyline through the bin centres' bottoms; an unreached bin inside is a core of rock,
  // drawn as a wall up to the top. Bins past the last reached one are the wall itself, which
  // rises straight at the reach radius from the last bottom.
  std::size_t last = bins;
  while (last > 0 && !std::isfinite(bottom_[last - 1])) --last;
  for (std::size_t k = 0; k < last; ++k) {
    const double r = std::min(reach_, (k + 0.5) * bin_);
    const double z = std::isfinite(bottom_[k]) ? bottom_[k] : wall_top_;
    if (k == 0) polyline_.emplace_back(0.0, z);
    polyline_.emplace_back(r, z);
  }
  polyline_.emplace_back(reach_, polyline_.back().y());
  if (lean_from_z_ > polyline_.back().y() && lean_from_z_ < wall_top_) {
    lean_point_ = polyline_.size();
    polyline_.emplace_back(reach_, lean_from_z_);
  }
  polyline_.emplace_back(reach_, wall_top_);
  if (options.cap_mm > 0) build_table(options.cap_mm);
}

void SteadyHole::build_table(double cap_mm) {
  // Each segment writes its distance into the cells within cap of it, keeping the least: the
  // cost is the band's area, not the whole half-plane's.
  cap_ = cap_mm;
  double z_lo = wall_top_;
  for (const Vec2& p : polyline_) z_lo = std::min(z_lo, p.y());
  table_z0_ = z_lo - cap_mm - bin_;
  table_nr_ = static_cast<int>(std::ceil((reach_ + cap_mm) / bin_)) + 2;
  table_nz_ = static_cast<int>(std::ceil((wall_top_ + cap_mm + bin_ - table_z0_) / bin_)) + 2;
  table_.assign(static_cast<std::size_t>(table_nr_) * table_nz_, static_cast<float>(cap_mm));
  for (std::size_t i = 0; i + 1 < polyline_.size(); ++i) {
    const Vec2 &a = polyline_[i], &b = polyline_[i + 1];
    const bool wall = i + 2 == polyline_.size();
    const int r0 = std::max(0, static_cast<int>(std::floor((std::min(a.x(), b.x()) - cap_mm) / bin_)));
    const int r1 = std::min(table_nr_ - 1, static_cast<int>(std::ceil((std::max(a.x(), b.x()) + cap_mm) / bin_)));
    const int z0 = std::max(0, static_cast<int>(std::floor((std::min(a.y(), b.y()) - cap_mm - table_z0_) / bin_)));
    const int z1 = wall ? table_nz_ - 1
                        : std::min(table_nz_ - 1, static_cast<int>(std::ceil((std::max(a.y(), b.y()) + cap_mm - table_z0_) / bin_)));
    for (int ir = r0; ir <= r1; ++ir)
      for (int iz = z0; iz <= z1; ++iz) {
        float& cell = table_[static_cast<std::size_t>(ir) * table_nz_ + iz];
        const double d = segment_distance(Vec2(ir * bin_, table_z0_ + iz * bin_), a, b, wall);
        cell = std::min(cell, static_cast<float>(d));
      }
  }
  // Signs column by column, as in_hole decides them: below the column's bottom is rock.
  for (int ir = 0; ir < table_nr_; ++ir) {
    const double r = ir * bin_;
    const double bottom = r < reach_ ? polyline_bottom(r) : unreached;
    for (int iz = 0; iz < table_nz_; ++iz) {
      const double z = table_z0_ + iz * bin_;
      const bool hole = r < reach_ && (z >= wall_top_ || z > bottom);
      if (!hole) table_[static_cast<std::size_t>(ir) * table_nz_ + iz] *= -1;
    }
  }
}

double SteadyHole::bottom_z(double r_mm) const {
  if (r_mm < 0 || r_mm > reach_) return unreached;
  const auto k = std::min(bottom_.size() - 1, static_cast<std::size_t>(r_mm / bin_));
  return bottom_[k];
}

double SteadyHole::polyline_bottom(double r) const {
  // Between bin centres the bottom follows the polyline, so interpolate as it does.
  const double u = r / bin_ - 0.5;
  const auto k0 = static_cast<std::size_t>(std::clamp(std::floor(u), 0.0, double(bottom_.size() - 1)));
  const std::size_t k1 = std::min(k0 + 1, bottom_.size() - 1);
  const double z0 = std::isfinite(bottom_[k0]) ? bottom_[k0] : wall_top_;
  const double z1 = std::isfinite(bottom_[k1]) ? bottom_[k1] : wall_top_;
  const double w = std::clamp(u - static_cast<double>(k0), 0.0, 1.0);
  return z0 + (z1 - z0) * w;
}

bool SteadyHole::in_hole(double r, double z) const {
  if (r >= reach_ || z >= wall_top_) return z >= wall_top_ && r < reach_;
  return z > polyline_bottom(r);
}

double SteadyHole::signed_distance(double r_mm, double z_mm) const {
  if (table_.empty()) return exact_signed_distance(r_mm, z_mm);
  const double u = r_mm / bin_, v = (z_mm - table_z0_) / bin_;
  if (u < 0 || v < 0 || u >= table_nr_ - 1 || v >= table_nz_ - 1) {
    // Outside the table everything is farther than the cap from the surface.
    return in_hole(r_mm, z_mm) ? cap_ : -cap_;
  }
  const int ir = static_cast<int>(u), iz = static_cast<int>(v);
  const double fu = u - ir, fv = v - iz;
  const auto at = [&](int i, int j) { return double(table_[static_cast<std::size_t>(i) * table_nz_ + j]); };
  return (1 - fu) * ((1 - fv) * at(ir, iz) + fv * at(ir, iz + 1)) + fu * ((1 - fv) * at(ir + 1, iz) + fv * at(ir + 1, iz + 1));
}

double SteadyHole::exact_signed_distance(double r_mm, double z_mm) const {
  const Vec2 p(r_mm, z_mm);
  // The polyline's r never decreases, so only segments within the current best distance in r
  // can be closer: scan outward from the point's own bin.
  double best = unreached;
  const auto n = polyline_.size();
  const auto start = static_cast<std::size_t>(std::clamp(r_mm / bin_, 0.0, double(n - 2)));
  const auto piece = [&](std::size_t i) { return segment_distance(p, polyline_[i], polyline_[i + 1], i + 2 == n); };
  for (std::size_t i = start; i + 1 < n; ++i) {
    if (polyline_[i].x() - r_mm > best) break;
    best = std::min(best, piece(i));
  }
  for (std::size_t i = std::min(start, n - 2) + 1; i-- > 0;) {
    if (r_mm - polyline_[i + 1].x() > best) break;
    best = std::min(best, piece(i));
  }
  return in_hole(r_mm, z_mm) ? best : -best;
}

Vec3 SteadyHole::leaned(const Vec3& point) const {
  const double above = std::max(0.0, point.z() - lean_from_z_);
  return {point.x() + above * lean_.x(), point.y() + above * lean_.y(), point.z()};
}

double SteadyHole::signed_distance(const Vec3& point) const {
  const double above = std::max(0.0, point.z() - lean_from_z_);
  const double x = point.x() - above * lean_.x(), y = point.y() - above * lean_.y();
  return signed_distance(std::sqrt(x * x + y * y), point.z());
}

SteadyHole steady_hole_of(const Bit& bit, const Motion& motion, const SteadyHoleOptions& options) {
  const std::optional<SteadyState> state = motion.steady_state();
  if (!state) throw RunError(std::string("rock.initial = steady: a ") + to_string(motion.type()) + " motion has no steady state");
  return SteadyHole(bit, *state, options);
}

std::vector<Vec2> SteadyHole::simplified_polyline(double tolerance_mm) const {
  std::vector<bool> keep(polyline_.size(), false);
  keep.front() = keep.back() = true;
  if (lean_point_ > 0) keep[lean_point_] = true;
  keep_points(polyline_, 0, polyline_.size() - 1, tolerance_mm, keep);
  std::vector<Vec2> out;
  for (std::size_t i = 0; i < polyline_.size(); ++i)
    if (keep[i]) out.push_back(polyline_[i]);
  return out;
}

}  // namespace bitsim::core
