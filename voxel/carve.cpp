#include "voxel/carve.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "voxel/chord_search.hpp"
#include "voxel/rock_cells.hpp"
#include "voxel/rock_sampler.hpp"

namespace bitsim::voxel {
namespace {

using openvdb::Index;

constexpr int max_cuts = 40;  // cutting-plane steps per chord; a few suffice, this only guards
constexpr std::size_t max_chip_lines = 32;  // thickest lines tried for one that ends in the table's path
// The surface an edge leaves runs along the cutting direction; the rock a face stands against
// faces it. A normal within 30 deg of square to the cutting direction counts as the first.
const double along_cut_sin = std::sin(30 * core::deg);
// How far ahead of the table a chip's thickness is read: past the corner the table's face
// leaves rounded in the interpolated rock, which spans a few voxels (nearer, the inner
// cutters' thin slow chips read thin; much further, the chip the table meets is not this one).
constexpr double depth_look_ahead_voxels = 4;
// Never further than this turn of the table, wherever it travels slowly (near the axis): the chip
// read must stay this blade's, not the rock ahead of the next blade round.
const double depth_look_ahead_most_rad = 15 * core::deg;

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

// Least table distance along the chord a -> b, to within `tolerance` from above, or a lower
// bound >= `stop` once the minimum is proven to be no less (the caller needs only phi < stop),
// or the first value <= `floor` (the caller clamps there): the search of chord_search.hpp, in
// double. `best` gets the least value found with its parameter, gradient and segment.
double chord_minimum(const TableSdf& sdf, const ChordEnd& a, const ChordEnd& b, double stop, double floor,
                     double tolerance, SweepPoint& best, std::size_t& evaluations) {
  const core::Vec3 d = b.local - a.local;
  const double glo = a.gradient.dot(d), ghi = b.gradient.dot(d);
  // Rising from an end (or falling into one), in double: the minimum is at that end.
  if (glo >= 0 || ghi <= 0) {
    const bool at_start = glo >= 0;
    const ChordEnd& end = at_start ? a : b;
    best.phi = end.phi;
    best.s = at_start ? 0 : 1;
    best.gradient = end.gradient;
    best.segment = end.segment;
    return end.phi;
  }
  ChordBracket<double> l = start_chord(a.phi, glo, b.phi, ghi);
  double lower = -std::numeric_limits<double>::infinity();
  for (int k = 0; k < max_cuts && l.active; ++k) {
    double s = 0;
    if (!next_point(l, stop, floor, tolerance, s)) {
      lower = tangent_below(s, l.lo, l.flo, l.glo);
      break;
    }
    const CutterDistance e = sdf.evaluate(a.local + s * d);
    ++evaluations;
    take_point(l, 1, s, e.phi, e.gradient.x(), e.gradient.y(), e.gradient.z(), e.segment, e.gradient.dot(d), stop);
  }
  const ChordEnd* end = l.where == best_at_start ? &a : l.where == best_at_end ? &b : nullptr;
  best.phi = l.best;
  best.s = l.best_s;
  best.gradient = end ? end->gradient : core::Vec3(l.best_gx, l.best_gy, l.best_gz);
  best.segment = end ? end->segment : l.segment;
  // Proven no less than the stop: the bound, which the caller takes for "unchanged".
  return l.state == search_unchanged && lower >= stop ? lower : l.best;
}

// Where one chord a -> b per voxel (one substep interval) settles the voxel from its ends
// alone, for a whole batch at once: the minimum at an end (rising from a, or falling into b),
// or the search's first lower bound already >= stop.
// Written without branches so that it vectorises (AVX-512 or AVX2 where the CPU has it; same
// bits either way); single precision, as the ends are.
enum ChordVerdict : int { unchanged = 0, minimum_at_start = 1, minimum_at_end = 2, to_search = 3 };

__attribute__((target_clones("avx512f", "avx2", "default")))
void screen_chords(std::size_t count, const float* __restrict stop, const float* __restrict ax,
                   const float* __restrict ay, const float* __restrict az, const float* __restrict aphi,
                   const float* __restrict agx, const float* __restrict agy, const float* __restrict agz,
                   const float* __restrict bx, const float* __restrict by, const float* __restrict bz,
                   const float* __restrict bphi, const float* __restrict bgx, const float* __restrict bgy,
                   const float* __restrict bgz, int* __restrict verdict, float* __restrict glo_out,
                   float* __restrict ghi_out) {
  for (std::size_t n = 0; n < count; ++n) {
    const float dx = bx[n] - ax[n], dy = by[n] - ay[n], dz = bz[n] - az[n];
    const float glo = agx[n] * dx + agy[n] * dy + agz[n] * dz;
    const float ghi = bgx[n] * dx + bgy[n] * dy + bgz[n] * dz;
    glo_out[n] = glo;  // the slopes at the ends, which the search starts from
    ghi_out[n] = ghi;
    const bool at_start = glo >= 0;
    const bool at_end = !at_start & (ghi <= 0);
    // The search's first point and bound (chord_search.hpp), which decide the chord where the
    // minimum is inside it; at an end, what they come to is not used.
    const float s = tangents_meet(0.0f, aphi[n], glo, 1.0f, bphi[n], ghi);
    const float lower = tangent_below(s, 0.0f, aphi[n], glo);
    const int settled = at_start ? (aphi[n] < stop[n] ? minimum_at_start : unchanged)
                                 : (bphi[n] < stop[n] ? minimum_at_end : unchanged);
    verdict[n] = at_start | at_end ? settled : (lower >= stop[n] ? unchanged : to_search);
  }
}

// The buffers one carve() call works in, kept per thread from call to call so that the sweep
// of every cutter and step does not allocate them afresh.
struct Workspace {
  // What the batch of one cube size holds: each point's world offset from the batch's centre
  // and the distance below which the sweep matters there. The arrays only grow, the first
  // `count` entries the batch's: one test of room per point, not one per array.
  struct Points {
    std::vector<float> dx, dy, dz, stop;
    std::size_t count = 0;
    void clear() { count = 0; }
    void add(const core::Vec3& offset, float below) {
      if (count == stop.size())
        for (auto* v : {&dx, &dy, &dz, &stop}) v->resize(std::max<std::size_t>(64, 2 * count));
      dx[count] = static_cast<float>(offset.x());
      dy[count] = static_cast<float>(offset.y());
      dz[count] = static_cast<float>(offset.z());
      stop[count] = below;
      ++count;
    }
    std::size_t size() const { return count; }
  };

  Points points[3];                  // per cube size: leaf-sized cubes, 4-voxel cubes, voxels
  std::vector<std::size_t> near;      // the leaf-sized cubes the sweep comes near
  std::vector<double> cube_phi;       // the sweep distance of each 4-voxel cube of those (or +inf: far)
  std::vector<const Leaf*> leaves;    // of the leaf-sized cubes in points[0]
  std::vector<Coord> origins;
  std::vector<Coord> open_ijk;        // the voxels in points[2]
  std::vector<TableBatch> batches;    // one per substep pose
  std::vector<int> verdicts;          // ChordVerdict of each point of a batch
  std::vector<float> slope_start, slope_end;  // of its chord at each end (screen_chords)
  ChordSearch searches;               // of the points screen_chords left open
  std::vector<SweepPoint> least;      // of each point over a step's substep intervals
  std::vector<float> interval_stop;   // each point's stop for the next interval
  // Points of the surface the sweep leaves, each with that surface's normal out of the rock
  // (finish() measures the chip's thickness from them).
  std::vector<std::pair<core::Vec3, core::Vec3>> new_surface;
  std::vector<std::pair<double, core::Vec3>> chip_lines;  // finish()'s thickness measures
};

// One carve() call. The sweep's box is walked in cubes of three sizes: every leaf-sized cube
// (8 voxels a side) that is not a tile of air, then the 4-voxel cubes of those the sweep comes
// near, then the voxels of those. The sweep distances come in batches, the larger the better
// vectorised: every leaf-sized cube's centre in one, every 4-voxel cube's of those in one, the
// voxels one leaf at a time (the changes stay leaf by leaf). A cube far enough from the sweep
// settles all its voxels at once (the distance is 1-Lipschitz). Each voxel the sweep changes is
// recorded with what it adds to the chip's measures.
class Carver {
public:
  Carver(const Grid& rock, const TableSweep& sweep, const VoxelFrame& frame, Workspace& work, Carving& out)
      : sweep_(sweep), frame_(frame), accessor_(rock.getConstAccessor()), rock_before_(rock, frame), bg_(frame.background),
        eps_(frame.eps()), voxel_volume_(frame.h * frame.h * frame.h), tolerance_(0.002 * frame.h),
        cube_voxels_(make_cube_voxels(frame.h)), work_(work), out_(out) {
    out_.changes.clear();  // keeps its capacity for the next step's changes
    out_.leaves.clear();
    out_.cut = core::CutRecord{};
    out_.centroid_weight = out_.normal_weight = 0;
    out_.giveback_moment = core::Vec3::Zero();
    out_.box = core::Box{};
    out_.voxels_tested = out_.table_evaluations = 0;
    work_.new_surface.clear();
  }

  void run() {
    const int dim = static_cast<int>(Leaf::DIM);
    const core::Vec3 pad = core::Vec3::Constant(bg_ + frame_.h);
    const Coord lo = frame_.floor(sweep_.world_box.min - pad), hi = frame_.ceil(sweep_.world_box.max + pad);
    const core::Vec3 box_centre = 0.5 * (sweep_.world_box.min + sweep_.world_box.max);
    // No voxel of a cube is within the band of the sweep (so none changes: phi_old > -bg)
    // when its centre is farther from the sweep than its half-diagonal plus the band.
    const float leaf_stop = static_cast<float>(half_diagonal(dim) + bg_);
    std::vector<const Leaf*>& leaves = work_.leaves;
    std::vector<Coord>& origins = work_.origins;
    leaves.clear();
    origins.clear();
    Workspace::Points& cubes = work_.points[0];
    cubes.clear();
    visit_leaf_cells(openvdb::CoordBBox(lo, hi), [&](const Coord& origin) {
      const Leaf* leaf = accessor_.probeConstLeaf(origin);
      if (!leaf && accessor_.getValue(origin) > 0) return false;  // a tile of air
      leaves.push_back(leaf);
      origins.push_back(origin);
      cubes.add(cube_centre(origin, dim) - box_centre, leaf_stop);
      return false;
    });
    std::vector<std::size_t>& near = work_.near;
    near.clear();
    sweep_batch(box_centre, cubes, [&](std::size_t n, const SweepPoint&) { near.push_back(n); });
    // The eight 4-voxel cubes of each of those, all in one batch.
    const float cube_stop = static_cast<float>(half_diagonal(smallest_cube) + bg_);
    Workspace::Points& quarters = work_.points[1];
    quarters.clear();
    for (const std::size_t f : near)
      for (int c = 0; c < 8; ++c)
        quarters.add(cube_centre(quarter(origins[f], c), smallest_cube) - box_centre, cube_stop);
    std::vector<double>& cube_phi = work_.cube_phi;
    cube_phi.assign(quarters.size(), std::numeric_limits<double>::infinity());
    sweep_batch(box_centre, quarters, [&](std::size_t n, const SweepPoint& sp) { cube_phi[n] = sp.phi; });
    // Each leaf's values are asked for one leaf ahead, to arrive while the previous leaf's
    // voxels are swept.
    for (std::size_t f = 0; f < near.size(); ++f) {
      if (f + 1 < near.size() && leaves[near[f + 1]]) prefetch_values(leaf_values(*leaves[near[f + 1]]));
      visit_leaf(leaves[near[f]], origins[near[f]], &cube_phi[8 * f]);
    }
    finish();
  }

private:
  static constexpr int smallest_cube = 4;  // voxels a side; 2 tests fewer voxels but evaluates more (measured)
  static constexpr int cube_voxel_count = smallest_cube * smallest_cube * smallest_cube;


  double half_diagonal(int size) const { return 0.5 * std::sqrt(3.0) * (size - 1) * frame_.h; }
  core::Vec3 cube_centre(const Coord& origin, int size) const {
    return frame_.centre(origin) + core::Vec3::Constant(0.5 * (size - 1) * frame_.h);
  }

  // The 4-voxel cube `c` (0 - 7, x-major) of the leaf-sized cube at `origin`.
  static Coord quarter(const Coord& origin, int c) {
    return origin.offsetBy((c >> 2) * smallest_cube, ((c >> 1) & 1) * smallest_cube, (c & 1) * smallest_cube);
  }

  // A leaf-sized cube the sweep comes near, whose 4-voxel cubes are `cube_phi` (8) from the
  // sweep: the voxels of those that may change, swept in one batch.
  void visit_leaf(const Leaf* leaf, const Coord& origin, const double* cube_phi) {
    static_assert(static_cast<int>(Leaf::DIM) == 2 * smallest_cube);
    const core::Vec3 centre = cube_centre(origin, static_cast<int>(Leaf::DIM));
    // Read straight from the leaf's buffer; no leaf: a tile of rock (run() skips air tiles).
    const float* buffer = leaf ? leaf_values(*leaf) : nullptr;
    Workspace::Points& open = work_.points[2];
    open.clear();
    work_.open_ijk.clear();
    for (int c = 0; c < 8; ++c)
      if (cube_phi[c] < std::numeric_limits<double>::infinity()) {
        const Coord cube = quarter(origin, c);
        add_open_voxels(buffer, cube, cube_phi[c], cube_centre(cube, smallest_cube) - centre);
      }
    if (open.size() == 0) return;
    out_.voxels_tested += open.size();
    const auto first_change = static_cast<std::uint32_t>(out_.changes.size());
    sweep_batch(centre, open, [&](std::size_t n, const SweepPoint& sp) {
      record(work_.open_ijk[n], -open.stop[n], sp);
    });
    const auto end_change = static_cast<std::uint32_t>(out_.changes.size());
    if (end_change > first_change) out_.leaves.push_back({origin, first_change, end_change});
  }

  // The voxels that may change of the smallest cube at `origin`, whose centre is `phi_cube`
  // from the sweep and `shift` from the batch's centre, in the leaf whose values are `buffer`
  // (null: in a tile of rock): to the batch of voxels, with their stops (minus the rock's value).
  void add_open_voxels(const float* buffer, const Coord& origin, double phi_cube, const core::Vec3& shift) {
    const Index cube_offset = buffer ? Leaf::coordToOffset(origin) : 0;
    // The cube's distance bounds each voxel's (1-Lipschitz): the voxel needs testing only if
    // phi_cube - tolerance - |offset| < -phi_old, and only if it is not air beyond the band.
    // Which voxels are open is close to random: their bits are set first, without a branch or a
    // dependence from one voxel to the next, then the open ones are listed.
    static_assert(cube_voxel_count == 64, "one bit per voxel of a cube");
    const double open_below = tolerance_ - phi_cube;
    std::uint64_t open_bits = 0;
    const auto open_bit = [&](float phi_old, int n) {
      const bool is_open = (phi_old < bg_) & (phi_old < cube_voxels_[n].distance + open_below);
      return static_cast<std::uint64_t>(is_open) << n;
    };
    if (buffer) {
      // Voxel n = 16 x + 4 y + z of the cube, in rows of 4 along z in the leaf's buffer.
      const float* first = buffer + cube_offset;
      constexpr int dx = 1 << (2 * Leaf::LOG2DIM), dy = 1 << Leaf::LOG2DIM;
      for (int x = 0; x < smallest_cube; ++x)
        for (int y = 0; y < smallest_cube; ++y)
          for (int z = 0; z < smallest_cube; ++z)
            open_bits |= open_bit(first[x * dx + y * dy + z], (x * smallest_cube + y) * smallest_cube + z);
    } else {
      for (int n = 0; n < cube_voxel_count; ++n) open_bits |= open_bit(-bg_, n);
    }
    Workspace::Points& open = work_.points[2];
    for (; open_bits != 0; open_bits &= open_bits - 1) {
      const CubeVoxel& v = cube_voxels_[__builtin_ctzll(open_bits)];
      open.add(v.offset + shift, buffer ? -buffer[cube_offset + v.buffer_offset] : bg_);
      work_.open_ijk.push_back(origin.offsetBy(v.di, v.dj, v.dk));
    }
  }

  // The sweep distance at every point of `points` (offsets from `centre`) that is below the
  // point's stop, to found(point, distance). The table's distances at the substep poses come in
  // one vectorised batch per pose, then the chords between them interval by interval.
  template <class Found>
  void sweep_batch(const core::Vec3& centre, const Workspace::Points& points, const Found& found) {
    const std::size_t count = points.size(), poses = sweep_.world_to_table.size();
    if (count == 0) return;
    std::vector<TableBatch>& batches = work_.batches;
    batches.resize(poses);
    for (std::size_t i = 0; i < poses; ++i) {
      const core::RigidMap& to_table = sweep_.world_to_table[i];
      sweep_.sdf->evaluate_batch(to_table.rotation, to_table.apply(centre), count, points.dx.data(),
                                 points.dy.data(), points.dz.data(), batches[i]);
    }
    out_.table_evaluations += poses * count;
    if (poses == 2) {
      sweep_interval(0, count, points.stop.data(), found);
      return;
    }
    // Several substeps: each interval's chords in turn, each point's stop lowered to the least
    // distance found so far (or below everything once that is at the floor the caller clamps
    // at), and the least reported once all are done.
    std::vector<SweepPoint>& least = work_.least;
    std::vector<float>& stop = work_.interval_stop;
    least.assign(count, SweepPoint{});
    stop.resize(count);
    for (std::size_t i = 0; i + 1 < poses; ++i) {
      for (std::size_t n = 0; n < count; ++n)
        stop[n] = least[n].phi <= -bg_ ? -std::numeric_limits<float>::max()
                                       : static_cast<float>(std::min<double>(points.stop[n], least[n].phi));
      sweep_interval(i, count, stop.data(), [&](std::size_t n, const SweepPoint& sp) {
        if (sp.phi < least[n].phi) least[n] = sp;
      });
    }
    for (std::size_t n = 0; n < count; ++n)
      if (least[n].phi < points.stop[n]) found(n, least[n]);
  }

  // The chords of substep interval i (poses i and i + 1) of the batch's points: to found(point,
  // distance) where the least distance along the chord is below the point's stop. The ends
  // settle most chords (screen_chords); the rest are searched together (TableSdf::search_chords),
  // and those still open after its rounds one by one.
  template <class Found>
  void sweep_interval(std::size_t i, std::size_t count, const float* stop, const Found& found) {
    const TableBatch& a = work_.batches[i];
    const TableBatch& b = work_.batches[i + 1];
    const int interval = static_cast<int>(i);
    std::vector<int>& verdicts = work_.verdicts;
    verdicts.resize(count);
    work_.slope_start.resize(count);
    work_.slope_end.resize(count);
    screen_chords(count, stop, a.x.data(), a.y.data(), a.z.data(), a.phi.data(), a.gx.data(), a.gy.data(),
                  a.gz.data(), b.x.data(), b.y.data(), b.z.data(), b.phi.data(), b.gx.data(), b.gy.data(),
                  b.gz.data(), verdicts.data(), work_.slope_start.data(), work_.slope_end.data());
    ChordSearch& c = work_.searches;
    c.lanes.clear();
    for (std::size_t n = 0; n < count; ++n) {
      if (verdicts[n] == unchanged) continue;
      if (verdicts[n] == to_search) {
        c.lanes.push_back(static_cast<std::uint32_t>(n));
        continue;
      }
      const bool start = verdicts[n] == minimum_at_start;
      const TableBatch& end = start ? a : b;
      found(n, SweepPoint{end.phi[n], interval, start ? 0.0 : 1.0, core::Vec3(end.gx[n], end.gy[n], end.gz[n]),
                          end.segment[n]});
    }
    if (c.lanes.empty()) return;
    // The open chords, packed for the vectorised search.
    c.resize(c.lanes.size());
    for (std::size_t l = 0; l < c.lanes.size(); ++l) {
      const std::size_t n = c.lanes[l];
      c.ax[l] = a.x[n];
      c.ay[l] = a.y[n];
      c.az[l] = a.z[n];
      c.dx[l] = b.x[n] - a.x[n];
      c.dy[l] = b.y[n] - a.y[n];
      c.dz[l] = b.z[n] - a.z[n];
      c.flo[l] = a.phi[n];
      c.glo[l] = work_.slope_start[n];
      c.fhi[l] = b.phi[n];
      c.ghi[l] = work_.slope_end[n];
      c.stop[l] = stop[n];
    }
    sweep_.sdf->search_chords(-bg_, static_cast<float>(tolerance_), c);
    for (std::size_t l = 0; l < c.lanes.size(); ++l) {
      const std::size_t n = c.lanes[l];
      out_.table_evaluations += c.evaluations[l];
      if (c.state[l] == search_unfinished) {
        const auto end_of = [&](const TableBatch& e) {
          return ChordEnd{core::Vec3(e.x[n], e.y[n], e.z[n]), e.phi[n], core::Vec3(e.gx[n], e.gy[n], e.gz[n]),
                          e.segment[n]};
        };
        SweepPoint sp;
        sp.interval = interval;
        sp.phi = chord_minimum(*sweep_.sdf, end_of(a), end_of(b), stop[n], -bg_, tolerance_, sp,
                               out_.table_evaluations);
        if (sp.phi < stop[n]) found(n, sp);
      } else if (c.state[l] == search_found) {
        const TableBatch* end = c.where[l] == best_at_start ? &a : c.where[l] == best_at_end ? &b : nullptr;
        found(n, end ? SweepPoint{c.phi[l], interval, c.s[l], core::Vec3(end->gx[n], end->gy[n], end->gz[n]),
                                  end->segment[n]}
                     : SweepPoint{c.phi[l], interval, c.s[l], core::Vec3(c.gx[l], c.gy[l], c.gz[l]), c.segment[l]});
      }
    }
  }

  // A voxel the sweep changes: its new value and what it adds to the chip's measures.
  void record(const Coord& ijk, float phi_old, const SweepPoint& sp) {
    const float phi_new = static_cast<float>(std::min<double>(bg_, -sp.phi));
    // The changes' buffer was last written a step ago and is out of the cache by now: its lines
    // are asked for a few ahead of the writes, which would otherwise wait for each in turn. The
    // fields are written in place: a change built aside and copied in is read back before its
    // parts reach the cache, and waits for them.
    constexpr std::size_t write_ahead = 32;
    __builtin_prefetch(out_.changes.data() + out_.changes.size() + write_ahead, 1);
    VoxelChange& change = out_.changes.emplace_back();
    change.ijk = ijk;
    change.phi_old = phi_old;
    change.phi_new = phi_new;
    if (!sweep_.measure_chip) return;
    const core::Vec3 x = frame_.centre(ijk);
    out_.box.extend(x);
    // Region and normal of the table surface nearest this voxel, at the nearest pose.
    const core::CutterRegion region = sweep_.sdf->region(sp.segment);
    change.region = static_cast<std::uint8_t>(region);
    // The gradient is in the table's frame at parameter s of the chord: turned into the world
    // by the nearer of the chord's two poses (at s = 1, the one it was taken at).
    const std::size_t pose = static_cast<std::size_t>(sp.interval) + (sp.s >= 0.5 ? 1 : 0);
    const core::Vec3 outward = -(sweep_.table_to_world[pose].rotation * sp.gradient);
    const SmoothedIndicator after = smoothed_indicator(phi_new, eps_);
    const double dv = (inside_fraction(phi_old, eps_) - after.inside) * voxel_volume_;
    if (dv > 0) {
      out_.cut.removed_volume_mm3 += dv;
      out_.cut.region_volume_mm3[static_cast<int>(region)] += dv;
      centroid_sum_ += dv * x;
    }
    // The new rock surface is the sweep's: its normal, out of the rock, is minus the sweep's
    // gradient.
    normal_sum_ += after.delta * voxel_volume_ * outward;
    if (std::abs(phi_new) <= 0.5 * frame_.h) work_.new_surface.emplace_back(x - double(phi_new) * outward, outward);
  }

  // A voxel of a smallest cube: its index offsets from the cube's first voxel, the matching
  // offset in a leaf's buffer (x-major), and its world offset from the cube's centre.
  struct CubeVoxel {
    int di = 0, dj = 0, dk = 0;
    Index buffer_offset = 0;
    core::Vec3 offset = core::Vec3::Zero();
    double distance = 0;  ///< |offset|
  };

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

  void finish() {
    core::CutRecord& cut = out_.cut;
    if (cut.removed_volume_mm3 <= 0) return;
    cut.centroid = centroid_sum_ / cut.removed_volume_mm3;
    out_.centroid_weight = cut.removed_volume_mm3;
    out_.normal_weight = normal_sum_.norm();
    if (normal_sum_.norm() > 0) cut.rock_normal = normal_sum_.normalized();
    // Depth of cut (core::CutRecord): the chip's largest thickness along the normal of the
    // surface the table's edge leaves. A step's chip is a slice the table's travel long, at the
    // centre of a bit less than a voxel, which the rock's interpolated distance cannot see
    // across: each point of the new surface is carried ahead with the table, over as many
    // steps as make depth_look_ahead_voxels, into rock the step began with uncut, and the
    // thickness is measured there, in the chip the table is coming to. A line that meets the
    // old surface outside the table's path (one from a flank, across the groove) has left the
    // chip through the side of the sweep: the deepest lines are taken in turn until one ends in
    // the path.
    const core::RigidMap& start_to_table = sweep_.world_to_table.front();
    const core::RigidMap& table_to_end = sweep_.table_to_world.back();
    const core::Mat3 turn = table_to_end.rotation * start_to_table.rotation;  // the step's motion
    const core::Vec3 shift = table_to_end.apply(start_to_table.translation);
    const core::Vec3 table_centre = sweep_.table_to_world.front().translation;
    const double travel_mm = (turn * table_centre + shift - table_centre).norm();
    const double step_turn_rad = std::acos(std::clamp(0.5 * (turn.trace() - 1), -1.0, 1.0));
    const int most_steps = step_turn_rad > 0 ? std::max(1, static_cast<int>(depth_look_ahead_most_rad / step_turn_rad)) : 64;
    const int steps_ahead = travel_mm > 0 ? std::clamp(static_cast<int>(std::ceil(depth_look_ahead_voxels * frame_.h / travel_mm)),
                                                       1, std::min(most_steps, 64))
                                          : 0;
    // The motion of steps_ahead steps, composed once.
    core::Mat3 turn_ahead = core::Mat3::Identity();
    core::Vec3 shift_ahead = core::Vec3::Zero();
    for (int k = 0; k < steps_ahead; ++k) {
      turn_ahead = turn * turn_ahead;
      shift_ahead = turn * shift_ahead + shift;
    }
    const core::Box table = sweep_.sdf->local_box();
    const double longest_mm = (table.max - table.min).norm();
    std::vector<std::pair<double, core::Vec3>>& lines = work_.chip_lines;  // thickness, where it ends
    lines.clear();
    for (auto [point, normal] : work_.new_surface) {
      // Only where the surface runs along the cutting direction, as the table's edge leaves it
      // (not where the table's face stands against the rock it is about to cut), and along its
      // normal made square to that direction.
      const core::Vec3 cutting = (turn * point + shift - point).normalized();
      if (!(std::abs(normal.dot(cutting)) <= along_cut_sin)) continue;
      normal = turn_ahead * (normal - normal.dot(cutting) * cutting).normalized();
      point = turn_ahead * point + shift_ahead;
      const double thickness_mm = thickness_before(point, normal, longest_mm);
      if (thickness_mm > 0) lines.emplace_back(thickness_mm, point + thickness_mm * normal);
    }
    // No line ending in the path (a chip the table enters or leaves the rock with, seen from
    // beside it) leaves the depth 0: the chip is then flagged thin_chip.
    const std::size_t tried = std::min(lines.size(), max_chip_lines);
    std::partial_sort(lines.begin(), lines.begin() + static_cast<std::ptrdiff_t>(tried), lines.end(),
                      [](const auto& a, const auto& b) { return a.first > b.first; });
    for (std::size_t i = 0; i < tried; ++i) {
      const core::Vec3 end = turn_ahead.transpose() * (lines[i].second - shift_ahead);  // carried back to the step
      if (in_sweep(end)) {
        cut.depth_mm = lines[i].first;
        break;
      }
    }
  }

  // Whether `point` lies in the sweep, to within half a voxel: the least table distance along
  // its chords, as the carving finds it (its table evaluations are the depth's, not counted as
  // the carving's).
  bool in_sweep(const core::Vec3& point) {
    const double within_mm = 0.5 * frame_.h;
    std::size_t evaluations = 0;
    const auto end_at = [&](std::size_t i) {
      const core::Vec3 local = sweep_.world_to_table[i].apply(point);
      const CutterDistance d = sweep_.sdf->evaluate(local);
      return ChordEnd{local, d.phi, d.gradient, d.segment};
    };
    ChordEnd a = end_at(0);
    for (std::size_t i = 1; i < sweep_.world_to_table.size(); ++i) {
      const ChordEnd b = end_at(i);
      SweepPoint best;
      if (chord_minimum(*sweep_.sdf, a, b, within_mm, -bg_, tolerance_, best, evaluations) < within_mm) return true;
      a = b;
    }
    return false;
  }

  // How far the rock the step started from goes on from `point` along `direction`: stepping
  // through its distance field, each step as long as the distance read (no surface is nearer;
  // beyond the band it reads the band's width, still a bound), until it is left, the crossing
  // then interpolated. 0 where it goes on past `longest_mm` (the line runs out of the sweep
  // through its ends, not through the rock surface the chip was cut from).
  double thickness_before(const core::Vec3& point, const core::Vec3& direction, double longest_mm) {
    const double least_step_mm = 0.25 * frame_.h;
    double s = 0, s_before = 0, phi_before = 0;
    for (;;) {
      const double phi = rock_before_(point + s * direction);
      if (phi >= 0) return s == 0 ? 0.0 : s_before + (s - s_before) * -phi_before / (phi - phi_before);
      s_before = s;
      phi_before = phi;
      s += std::max(-phi, least_step_mm);
      if (s > longest_mm) return 0;
    }
  }

  const TableSweep& sweep_;
  const VoxelFrame& frame_;
  Grid::ConstAccessor accessor_;
  RockSampler rock_before_;  ///< the rock at the step's start, which carve() does not change
  const float bg_;
  const double eps_, voxel_volume_, tolerance_;
  const std::array<CubeVoxel, cube_voxel_count> cube_voxels_;
  Workspace& work_;
  Carving& out_;
  core::Vec3 centroid_sum_ = core::Vec3::Zero(), normal_sum_ = core::Vec3::Zero();
};

}  // namespace

void carve(const Grid& rock, const TableSweep& sweep, const VoxelFrame& frame, Carving& out) {
  thread_local Workspace work;
  Carver(rock, sweep, frame, work, out).run();
}

}  // namespace bitsim::voxel
