#include "voxel/carve.hpp"

#include <algorithm>
#include <cmath>

namespace bitsim::voxel {
namespace {

constexpr int max_cuts = 40;  // cutting-plane steps per chord; a few suffice, this only guards

struct SweepPoint {
  double phi = 1e300;
  int interval = 0;
  double s = 0;
};

// The table's distance and gradient at one substep pose, table frame.
struct ChordEnd {
  core::Vec3 local;
  double phi = 0;
  core::Vec3 gradient;
};

// Least table distance along the chord a -> b, to within `tolerance` from above, or a lower
// bound >= `stop` once the minimum is proven to be no less (the caller needs only phi < stop),
// or the first value <= `floor` (the caller clamps there). The distance is convex along the
// chord, so every tangent lies below it: two tangents, at the ends of the bracket that holds
// the minimum, meet at a point whose value bounds the minimum from below, and the distance
// there, the next point to try, bounds it from above (Kelley's cutting planes, in one dimension).
double chord_minimum(const CutterSdf& sdf, const ChordEnd& a, const ChordEnd& b, double stop, double floor,
                     double tolerance, double& s_best, std::size_t& evaluations) {
  const core::Vec3 d = b.local - a.local;
  double lo = 0, flo = a.phi, glo = a.gradient.dot(d);
  double hi = 1, fhi = b.phi, ghi = b.gradient.dot(d);
  // Rising from an end (or falling into one): the minimum is at that end.
  if (glo >= 0) { s_best = 0; return flo; }
  if (ghi <= 0) { s_best = 1; return fhi; }
  double best = flo <= fhi ? flo : fhi;
  s_best = flo <= fhi ? 0 : 1;
  for (int k = 0; k < max_cuts && best > floor; ++k) {
    const double s = std::clamp((fhi - flo + glo * lo - ghi * hi) / (glo - ghi), lo, hi);
    const double lower = flo + glo * (s - lo);
    if (lower >= stop) return lower;
    if (best - lower <= tolerance) break;
    const CutterDistance e = sdf.evaluate(a.local + s * d);
    ++evaluations;
    if (e.phi < best) { best = e.phi; s_best = s; }
    const double g = e.gradient.dot(d);
    if (g < 0) { lo = s; flo = e.phi; glo = g; }
    else if (g > 0) { hi = s; fhi = e.phi; ghi = g; }
    else break;  // level: s is the minimum
  }
  return best;
}

// Distance to the swept table over all the step's chords, with the exits of chord_minimum.
// A result >= stop proves only that the distance is no less; below it, the distance is known
// to within `tolerance` from above.
SweepPoint sweep_distance(const TableSweep& sweep, const core::Vec3& world, double stop, double floor,
                          double tolerance, std::vector<ChordEnd>& ends, std::size_t& evaluations) {
  const std::size_t n = sweep.world_to_table.size();
  ends.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    ends[i].local = sweep.world_to_table[i].apply(world);
    const CutterDistance e = sweep.sdf->evaluate(ends[i].local);
    ends[i].phi = e.phi;
    ends[i].gradient = e.gradient;
  }
  evaluations += n;
  SweepPoint best;
  for (std::size_t i = 0; i + 1 < n && best.phi > floor; ++i) {
    double s = 0;
    const double phi = chord_minimum(*sweep.sdf, ends[i], ends[i + 1], std::min(stop, best.phi), floor, tolerance, s,
                                     evaluations);
    if (phi < best.phi) best = {phi, static_cast<int>(i), s};
  }
  return best;
}

}  // namespace

Carving carve(const Grid& rock, const TableSweep& sweep, const VoxelFrame& frame) {
  Carving out;
  const float bg = frame.background;
  const double eps = frame.eps();
  const double voxel_volume = frame.h * frame.h * frame.h;
  const int dim = static_cast<int>(Leaf::DIM);
  // Farthest voxel centre from the centre of a leaf, and of a sub-block of 4^3 voxels.
  const double leaf_reach = 0.5 * std::sqrt(3.0) * (dim - 1) * frame.h;
  constexpr int sub = 4;
  const double sub_reach = 0.5 * std::sqrt(3.0) * (sub - 1) * frame.h;
  const double tolerance = 0.002 * frame.h;
  const core::Vec3 pad = core::Vec3::Constant(bg + frame.h);
  const Coord lo = frame.floor(sweep.world_box.min - pad), hi = frame.ceil(sweep.world_box.max + pad);
  auto acc = rock.getConstAccessor();
  std::vector<ChordEnd> ends;

  core::Vec3 centroid_sum = core::Vec3::Zero(), normal_sum = core::Vec3::Zero();
  double depth_band = 0;
  bool depth_clamped = false;
  std::vector<std::pair<core::Vec3, double>> removed;  // voxel centre, removed volume

  for (int bi = lo.x() & ~(dim - 1); bi <= hi.x(); bi += dim)
    for (int bj = lo.y() & ~(dim - 1); bj <= hi.y(); bj += dim)
      for (int bk = lo.z() & ~(dim - 1); bk <= hi.z(); bk += dim) {
        const Coord origin(bi, bj, bk);
        const Leaf* leaf = acc.probeConstLeaf(origin);
        if (!leaf && acc.getValue(origin) > 0) continue;  // a tile of air
        const core::Vec3 centre = frame.centre(origin) + core::Vec3::Constant(0.5 * (dim - 1) * frame.h);
        const double leaf_stop = leaf_reach + bg;
        if (sweep_distance(sweep, centre, leaf_stop, -bg, tolerance, ends, out.table_evaluations).phi >= leaf_stop)
          continue;
        // Sub-blocks of 4^3 voxels: the distance at a sub-block centre bounds, by the Lipschitz
        // property, the distance at each of its voxels, so most voxels are settled without a
        // search of their own.
        for (int si = 0; si < dim; si += sub)
          for (int sj = 0; sj < dim; sj += sub)
            for (int sk = 0; sk < dim; sk += sub) {
              const core::Vec3 sub_centre =
                  frame.centre(origin.offsetBy(si, sj, sk)) + core::Vec3::Constant(0.5 * (sub - 1) * frame.h);
              const double sub_stop = sub_reach + bg;
              const double phi_sub =
                  sweep_distance(sweep, sub_centre, sub_stop, -bg, tolerance, ends, out.table_evaluations).phi;
              if (phi_sub >= sub_stop) continue;
        for (int i = si; i < si + sub; ++i)
          for (int j = sj; j < sj + sub; ++j)
            for (int k = sk; k < sk + sub; ++k) {
              const Coord ijk(bi + i, bj + j, bk + k);
              const float phi_old = leaf ? leaf->getValue(ijk) : -bg;
              if (phi_old >= bg) continue;  // air beyond the band: nothing to remove
              const core::Vec3 x = frame.centre(ijk);
              // The sub-block's distance bounds this voxel's (1-Lipschitz).
              if (phi_sub - tolerance - (x - sub_centre).norm() >= -phi_old) continue;
              ++out.voxels_tested;
              const SweepPoint sp = sweep_distance(sweep, x, -phi_old, -bg, tolerance, ends, out.table_evaluations);
              if (!(sp.phi < -phi_old)) continue;
              const float phi_new = static_cast<float>(std::min<double>(bg, -sp.phi));
              out.box.extend(x);
              const double dv = (inside_fraction(phi_old, eps) - inside_fraction(phi_new, eps)) * voxel_volume;
              // Region and normal of the table surface nearest this voxel, at the nearest pose.
              const core::Vec3& a = ends[sp.interval].local;
              const core::Vec3& b = ends[std::min<std::size_t>(sp.interval + 1, ends.size() - 1)].local;
              const CutterDistance cd = sweep.sdf->evaluate(a + sp.s * (b - a));
              const core::Vec3 outward = -(sweep.table_to_world[sp.interval].rotation * cd.gradient);
              out.changes.push_back({ijk, phi_old, phi_new, static_cast<std::uint8_t>(cd.region)});
              if (dv > 0) {
                out.cut.removed_volume_mm3 += dv;
                out.cut.region_volume_mm3[static_cast<int>(cd.region)] += dv;
                centroid_sum += dv * x;
                removed.emplace_back(x, dv);
              }
              // The new rock surface is the sweep's: its normal, out of the rock, is minus the
              // sweep's gradient.
              normal_sum += surface_delta(phi_new, eps) * voxel_volume * outward;
              if (std::abs(phi_new) <= frame.h) {
                depth_band = std::max(depth_band, double(phi_new) - double(phi_old));
                if (phi_old <= -bg + 1e-6f) depth_clamped = true;
              }
            }
            }
      }

  core::CutRecord& cut = out.cut;
  if (cut.removed_volume_mm3 <= 0) return out;
  cut.centroid = centroid_sum / cut.removed_volume_mm3;
  if (normal_sum.norm() > 0) cut.rock_normal = normal_sum.normalized();
  // Depth of cut: the old and new surfaces' separation where the band reaches; a chip deeper
  // than the band is measured by its extent along the rock normal instead.
  if (!depth_clamped) {
    cut.depth_mm = depth_band;
  } else {
    double lo_n = 1e300, hi_n = -1e300;
    for (const auto& [x, dv] : removed) {
      if (dv < 0.5 * voxel_volume) continue;
      lo_n = std::min(lo_n, x.dot(cut.rock_normal));
      hi_n = std::max(hi_n, x.dot(cut.rock_normal));
    }
    cut.depth_mm = hi_n >= lo_n ? hi_n - lo_n + frame.h : depth_band;
  }
  return out;
}

void apply(Grid& rock, Carving& carving, const VoxelFrame& frame) {
  auto acc = rock.getAccessor();
  const double eps = frame.eps();
  const double voxel_volume = frame.h * frame.h * frame.h;
  for (const VoxelChange& c : carving.changes) {
    const float current = acc.getValue(c.ijk);
    float phi = c.phi_new;
    if (current != c.phi_old) {
      // Another cutter's sweep of this step already went through this voxel (neighbouring
      // kerfs overlap in the band): the rock is the larger value, and the volume that cutter
      // removed first is not this one's.
      phi = std::max(current, c.phi_new);
      const double credited = inside_fraction(c.phi_old, eps) - inside_fraction(c.phi_new, eps);
      const double removed_here = inside_fraction(current, eps) - inside_fraction(phi, eps);
      const double correction = (std::max(0.0, removed_here) - std::max(0.0, credited)) * voxel_volume;
      carving.cut.removed_volume_mm3 += correction;
      carving.cut.region_volume_mm3[c.region] += correction;
    }
    if (phi >= frame.background) acc.setValueOff(c.ijk, frame.background);
    else acc.setValueOn(c.ijk, phi);
  }
}

}  // namespace bitsim::voxel
