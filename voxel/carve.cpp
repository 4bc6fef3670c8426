#include "voxel/carve.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace bitsim::voxel {
namespace {

using openvdb::Index;

constexpr int max_cuts = 40;  // cutting-plane steps per chord; a few suffice, this only guards

// The least distance to the swept table at one point: its value, and where it is reached
// (chord, parameter along it, table gradient and nearest segment there).
struct SweepPoint {
  double phi = 1e300;
  int interval = 0;
  double s = 0;
  core::Vec3 gradient = core::Vec3::UnitZ();  ///< table frame
  int segment = 0;
};

// The table's distance, gradient and nearest segment at one substep pose, table frame.
struct ChordEnd {
  core::Vec3 local;
  double phi = 0;
  core::Vec3 gradient;
  int segment = 0;
};

ChordEnd chord_end(const CutterSdf& sdf, const core::Vec3& local) {
  const CutterDistance e = sdf.evaluate(local);
  return {local, e.phi, e.gradient, e.segment};
}

// Least table distance along the chord a -> b, to within `tolerance` from above, or a lower
// bound >= `stop` once the minimum is proven to be no less (the caller needs only phi < stop),
// or the first value <= `floor` (the caller clamps there). The distance is convex along the
// chord, so every tangent lies below it: two tangents, at the ends of the bracket that holds
// the minimum, meet at a point whose value bounds the minimum from below, and the distance
// there, the next point to try, bounds it from above (Kelley's cutting planes, in one dimension).
// `best` gets the least value found with its parameter, gradient and segment.
double chord_minimum(const CutterSdf& sdf, const ChordEnd& a, const ChordEnd& b, double stop, double floor,
                     double tolerance, SweepPoint& best, std::size_t& evaluations) {
  const core::Vec3 d = b.local - a.local;
  double lo = 0, flo = a.phi, glo = a.gradient.dot(d);
  double hi = 1, fhi = b.phi, ghi = b.gradient.dot(d);
  const auto take_end = [&](const ChordEnd& e, double s) {
    best.phi = e.phi;
    best.s = s;
    best.gradient = e.gradient;
    best.segment = e.segment;
    return e.phi;
  };
  // Rising from an end (or falling into one): the minimum is at that end.
  if (glo >= 0) return take_end(a, 0);
  if (ghi <= 0) return take_end(b, 1);
  if (flo <= fhi) take_end(a, 0);
  else take_end(b, 1);
  for (int k = 0; k < max_cuts && best.phi > floor; ++k) {
    const double s = std::clamp((fhi - flo + glo * lo - ghi * hi) / (glo - ghi), lo, hi);
    const double lower = flo + glo * (s - lo);
    if (lower >= stop) return lower;
    if (best.phi - lower <= tolerance) break;
    const CutterDistance e = sdf.evaluate(a.local + s * d);
    ++evaluations;
    if (e.phi < best.phi) best = {e.phi, best.interval, s, e.gradient, e.segment};
    const double g = e.gradient.dot(d);
    if (g < 0) { lo = s; flo = e.phi; glo = g; }
    else if (g > 0) { hi = s; fhi = e.phi; ghi = g; }
    else break;  // level: s is the minimum
  }
  return best.phi;
}

// Distance to the swept table over all the step's chords, from the table's distances at the
// substep poses, with the exits of chord_minimum. A result >= stop proves only that the
// distance is no less; below it, the distance is known to within `tolerance` from above.
SweepPoint sweep_distance(const CutterSdf& sdf, const std::vector<ChordEnd>& ends, double stop, double floor,
                          double tolerance, std::size_t& evaluations) {
  SweepPoint best;
  for (std::size_t i = 0; i + 1 < ends.size() && best.phi > floor; ++i) {
    SweepPoint chord;
    chord.interval = static_cast<int>(i);
    const double phi = chord_minimum(sdf, ends[i], ends[i + 1], std::min(stop, best.phi), floor, tolerance, chord,
                                     evaluations);
    if (phi < best.phi) {
      best = chord;
      best.phi = phi;
    }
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
        eps_(frame.eps()), voxel_volume_(frame.h * frame.h * frame.h), tolerance_(0.002 * frame.h),
        cube_voxels_(make_cube_voxels(frame.h)) {}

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
  // Cubes of `size` voxels a side: test the centre, then the 8 halves, down to the smallest
  // cubes, whose voxels are tested against the cube's bound.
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
    visit_voxels(leaf, origin, phi, centre);
  }

  // The voxels of a smallest cube: those the cube's bound leaves open are tested together, the
  // table's distances at every substep pose in one vectorised batch per pose, then each one's
  // chords.
  void visit_voxels(const Leaf* leaf, const Coord& origin, double phi_cube, const core::Vec3& cube_centre) {
    open_.clear();
    // Read straight from the leaf's buffer; no leaf: a tile of rock (run() skips air tiles).
    const float* buffer = leaf ? leaf->buffer().data() : nullptr;
    const Index cube_offset = leaf ? Leaf::coordToOffset(origin) : 0;
    // The cube's distance bounds each voxel's (1-Lipschitz): the voxel needs testing only if
    // phi_cube - tolerance - |offset| < -phi_old.
    const double open_below = tolerance_ - phi_cube;
    for (const CubeVoxel& v : cube_voxels_) {
      const float phi_old = buffer ? buffer[cube_offset + v.buffer_offset] : -bg_;
      if (phi_old >= bg_) continue;  // air beyond the band: nothing to remove
      if (phi_old >= v.distance + open_below) continue;
      open_.add(origin.offsetBy(v.di, v.dj, v.dk), phi_old, v.offset);
    }
    if (open_.size() == 0) return;
    const std::size_t poses = sweep_.world_to_table.size();
    batches_.resize(poses);
    for (std::size_t i = 0; i < poses; ++i) {
      const RigidMap& to_table = sweep_.world_to_table[i];
      sweep_.sdf->evaluate_batch(to_table.rotation, to_table.apply(cube_centre), open_.size(), open_.dx.data(),
                                 open_.dy.data(), open_.dz.data(), batches_[i]);
    }
    out_.table_evaluations += poses * open_.size();
    out_.voxels_tested += open_.size();
    ends_.resize(poses);
    for (std::size_t v = 0; v < open_.size(); ++v) {
      for (std::size_t i = 0; i < poses; ++i) {
        const TableBatch& batch = batches_[i];
        ends_[i] = {core::Vec3(batch.x[v], batch.y[v], batch.z[v]), batch.phi[v],
                    core::Vec3(batch.gx[v], batch.gy[v], batch.gz[v]), batch.segment[v]};
      }
      const float phi_old = open_.phi_old[v];
      const SweepPoint sp = sweep_distance(*sweep_.sdf, ends_, -phi_old, -bg_, tolerance_, out_.table_evaluations);
      if (sp.phi < -phi_old) record(open_.ijk[v], phi_old, sp);
    }
  }

  // A voxel the sweep changes: its new value and what it adds to the chip's measures.
  void record(const Coord& ijk, float phi_old, const SweepPoint& sp) {
    const core::Vec3 x = frame_.centre(ijk);
    const float phi_new = static_cast<float>(std::min<double>(bg_, -sp.phi));
    out_.box.extend(x);
    // Region and normal of the table surface nearest this voxel, at the nearest pose.
    const core::CutterRegion region = sweep_.sdf->region(sp.segment);
    const core::Vec3 outward = -(sweep_.table_to_world[sp.interval].rotation * sp.gradient);
    out_.changes.push_back({ijk, phi_old, phi_new, static_cast<std::uint8_t>(region)});
    const double dv = (inside_fraction(phi_old, eps_) - inside_fraction(phi_new, eps_)) * voxel_volume_;
    if (dv > 0) {
      out_.cut.removed_volume_mm3 += dv;
      out_.cut.region_volume_mm3[static_cast<int>(region)] += dv;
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

  // A voxel of a smallest cube: its index offsets from the cube's first voxel, the matching
  // offset in a leaf's buffer (x-major), and its world offset from the cube's centre.
  struct CubeVoxel {
    int di = 0, dj = 0, dk = 0;
    Index buffer_offset = 0;
    core::Vec3 offset = core::Vec3::Zero();
    double distance = 0;  ///< |offset|
  };

  static constexpr int smallest_cube = 4;  // voxels a side; 2 tests fewer voxels but evaluates more (measured)
  static constexpr int cube_voxel_count = smallest_cube * smallest_cube * smallest_cube;

  static std::array<CubeVoxel, cube_voxel_count> make_cube_voxels(double h) {
    std::array<CubeVoxel, cube_voxel_count> voxels;
    const double middle = 0.5 * (smallest_cube - 1);
    for (int n = 0; n < cube_voxel_count; ++n) {
      CubeVoxel& v = voxels[n];
      v.di = n / (smallest_cube * smallest_cube);
      v.dj = (n / smallest_cube) % smallest_cube;
      v.dk = n % smallest_cube;
      v.buffer_offset = (Index(v.di) << (2 * Leaf::LOG2DIM)) + (Index(v.dj) << Leaf::LOG2DIM) + Index(v.dk);
      v.offset = core::Vec3(v.di - middle, v.dj - middle, v.dk - middle) * h;
      v.distance = v.offset.norm();
    }
    return voxels;
  }

  // Sweep distance at a cube's centre, in double precision.
  double distance(const core::Vec3& world, double stop) {
    const std::size_t poses = sweep_.world_to_table.size();
    ends_.resize(poses);
    for (std::size_t i = 0; i < poses; ++i) ends_[i] = chord_end(*sweep_.sdf, sweep_.world_to_table[i].apply(world));
    out_.table_evaluations += poses;
    return sweep_distance(*sweep_.sdf, ends_, stop, -bg_, tolerance_, out_.table_evaluations).phi;
  }

  // The voxels of a cube left to test, with their offsets from its centre (world, mm).
  struct OpenVoxels {
    std::vector<Coord> ijk;
    std::vector<float> phi_old, dx, dy, dz;
    void clear() {
      ijk.clear();
      for (auto* v : {&phi_old, &dx, &dy, &dz}) v->clear();
    }
    void add(const Coord& c, float phi, const core::Vec3& offset) {
      ijk.push_back(c);
      phi_old.push_back(phi);
      dx.push_back(static_cast<float>(offset.x()));
      dy.push_back(static_cast<float>(offset.y()));
      dz.push_back(static_cast<float>(offset.z()));
    }
    std::size_t size() const { return ijk.size(); }
  };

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

  const TableSweep& sweep_;
  const VoxelFrame& frame_;
  Grid::ConstAccessor accessor_;
  const float bg_;
  const double eps_, voxel_volume_, tolerance_;
  std::vector<ChordEnd> ends_;
  const std::array<CubeVoxel, cube_voxel_count> cube_voxels_;
  OpenVoxels open_;
  std::vector<TableBatch> batches_;  // one per substep pose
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
