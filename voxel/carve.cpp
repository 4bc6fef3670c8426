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

// One carve() call: walks the sweep's box a leaf at a time, and each leaf by halving cubes, so
// that a cube whose centre is far enough from the sweep settles all its voxels at once (the
// distance is 1-Lipschitz), and records each voxel the sweep changes with its measures.
class Carver {
public:
  Carver(const Grid& rock, const TableSweep& sweep, const VoxelFrame& frame)
      : sweep_(sweep), frame_(frame), accessor_(rock.getConstAccessor()), bg_(frame.background),
        eps_(frame.eps()), voxel_volume_(frame.h * frame.h * frame.h), tolerance_(0.002 * frame.h) {}

  Carving run() {
    const int dim = static_cast<int>(Leaf::DIM);
    const core::Vec3 pad = core::Vec3::Constant(bg_ + frame_.h);
    const Coord lo = frame_.floor(sweep_.world_box.min - pad), hi = frame_.ceil(sweep_.world_box.max + pad);
    for (int i = lo.x() & ~(dim - 1); i <= hi.x(); i += dim)
      for (int j = lo.y() & ~(dim - 1); j <= hi.y(); j += dim)
        for (int k = lo.z() & ~(dim - 1); k <= hi.z(); k += dim) {
          const Coord origin(i, j, k);
          const Leaf* leaf = accessor_.probeConstLeaf(origin);
          if (!leaf && accessor_.getValue(origin) > 0) continue;  // a tile of air
          visit_cube(leaf, origin, dim);
        }
    finish();
    return std::move(out_);
  }

private:
  // Cubes of `size` voxels a side: test the centre, then the 8 halves, down to pairs of
  // voxels, whose voxels are tested one by one against the pair-cube's bound.
  void visit_cube(const Leaf* leaf, const Coord& origin, int size) {
    const core::Vec3 centre = frame_.centre(origin) + core::Vec3::Constant(0.5 * (size - 1) * frame_.h);
    // No voxel of the cube is within the band of the sweep: nothing to change (phi_old > -bg).
    const double stop = 0.5 * std::sqrt(3.0) * (size - 1) * frame_.h + bg_;
    const double phi = distance(centre, stop);
    if (phi >= stop) return;
    const int half = size / 2;
    if (size > smallest_cube) {
      for (int n = 0; n < 8; ++n) visit_cube(leaf, origin.offsetBy((n >> 2) * half, ((n >> 1) & 1) * half, (n & 1) * half), half);
      return;
    }
    for (int n = 0; n < size * size * size; ++n) {
      const Coord ijk = origin.offsetBy(n / (size * size), (n / size) % size, n % size);
      visit_voxel(leaf, ijk, phi, centre);
    }
  }

  void visit_voxel(const Leaf* leaf, const Coord& ijk, double phi_cube, const core::Vec3& cube_centre) {
    const float phi_old = leaf ? leaf->getValue(ijk) : -bg_;
    if (phi_old >= bg_) return;  // air beyond the band: nothing to remove
    const core::Vec3 x = frame_.centre(ijk);
    // The cube's distance bounds this voxel's (1-Lipschitz).
    if (phi_cube - tolerance_ - (x - cube_centre).norm() >= -phi_old) return;
    ++out_.voxels_tested;
    const SweepPoint sp = sweep_distance(sweep_, x, -phi_old, -bg_, tolerance_, ends_, out_.table_evaluations);
    if (!(sp.phi < -phi_old)) return;
    const float phi_new = static_cast<float>(std::min<double>(bg_, -sp.phi));
    out_.box.extend(x);
    // Region and normal of the table surface nearest this voxel, at the nearest pose.
    const core::Vec3& a = ends_[sp.interval].local;
    const core::Vec3& b = ends_[std::min<std::size_t>(sp.interval + 1, ends_.size() - 1)].local;
    const CutterDistance cd = sweep_.sdf->evaluate(a + sp.s * (b - a));
    const core::Vec3 outward = -(sweep_.table_to_world[sp.interval].rotation * cd.gradient);
    out_.changes.push_back({ijk, phi_old, phi_new, static_cast<std::uint8_t>(cd.region)});
    const double dv = (inside_fraction(phi_old, eps_) - inside_fraction(phi_new, eps_)) * voxel_volume_;
    if (dv > 0) {
      out_.cut.removed_volume_mm3 += dv;
      out_.cut.region_volume_mm3[static_cast<int>(cd.region)] += dv;
      centroid_sum_ += dv * x;
      removed_.emplace_back(x, dv);
    }
    // The new rock surface is the sweep's: its normal, out of the rock, is minus the sweep's
    // gradient.
    normal_sum_ += surface_delta(phi_new, eps_) * voxel_volume_ * outward;
    if (std::abs(phi_new) <= frame_.h) {
      depth_band_ = std::max(depth_band_, double(phi_new) - double(phi_old));
      if (phi_old <= -bg_ + 1e-6f) depth_clamped_ = true;
    }
  }

  double distance(const core::Vec3& world, double stop) {
    return sweep_distance(sweep_, world, stop, -bg_, tolerance_, ends_, out_.table_evaluations).phi;
  }

  void finish() {
    core::CutRecord& cut = out_.cut;
    if (cut.removed_volume_mm3 <= 0) return;
    cut.centroid = centroid_sum_ / cut.removed_volume_mm3;
    if (normal_sum_.norm() > 0) cut.rock_normal = normal_sum_.normalized();
    // Depth of cut: the old and new surfaces' separation where the band reaches; a chip deeper
    // than the band is measured by its extent along the rock normal instead.
    if (!depth_clamped_) {
      cut.depth_mm = depth_band_;
      return;
    }
    double lo_n = 1e300, hi_n = -1e300;
    for (const auto& [x, dv] : removed_) {
      if (dv < 0.5 * voxel_volume_) continue;
      lo_n = std::min(lo_n, x.dot(cut.rock_normal));
      hi_n = std::max(hi_n, x.dot(cut.rock_normal));
    }
    cut.depth_mm = hi_n >= lo_n ? hi_n - lo_n + frame_.h : depth_band_;
  }

  static constexpr int smallest_cube = 4;  // voxels a side; 2 tests fewer voxels but evaluates more (measured)

  const TableSweep& sweep_;
  const VoxelFrame& frame_;
  Grid::ConstAccessor accessor_;
  const float bg_;
  const double eps_, voxel_volume_, tolerance_;
  std::vector<ChordEnd> ends_;
  Carving out_;
  core::Vec3 centroid_sum_ = core::Vec3::Zero(), normal_sum_ = core::Vec3::Zero();
  double depth_band_ = 0;
  bool depth_clamped_ = false;
  std::vector<std::pair<core::Vec3, double>> removed_;  // voxel centre, removed volume
};

}  // namespace

Carving carve(const Grid& rock, const TableSweep& sweep, const VoxelFrame& frame) {
  return Carver(rock, sweep, frame).run();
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
