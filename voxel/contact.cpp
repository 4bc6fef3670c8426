#include "voxel/contact.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <utility>

#include "voxel/rock_sampler.hpp"

namespace bitsim::voxel {
namespace {

constexpr double resolution_floor = core::contact_resolution_voxels;
constexpr double deepest_march_mm = 50;    // a buried surface point deeper than this is reported at this depth
constexpr int patch_splits = 2;  // how many times over the near-miss test splits a patch it cannot clear whole

// A surface sample in contact: its facet, area and point (B).
struct FacetSample {
  std::uint32_t facet;
  double area_mm2;
  core::Vec3 point_b;
};

// The samples summed facet by facet: one entry per facet, ascending, its centre the samples'
// area-weighted mean.
std::vector<core::FacetContact> by_facet(std::vector<FacetSample>& samples) {
  std::sort(samples.begin(), samples.end(), [](const FacetSample& a, const FacetSample& b) { return a.facet < b.facet; });
  std::vector<core::FacetContact> out;
  for (std::size_t i = 0; i < samples.size();) {
    double area = 0;
    core::Vec3 moment = core::Vec3::Zero();
    std::size_t j = i;
    for (; j < samples.size() && samples[j].facet == samples[i].facet; ++j) {
      area += samples[j].area_mm2;
      moment += samples[j].area_mm2 * samples[j].point_b;
    }
    const core::Vec3 centre = moment / area;
    out.push_back({samples[i].facet, static_cast<float>(area),
                   {static_cast<float>(centre.x()), static_cast<float>(centre.y()), static_cast<float>(centre.z())}});
    i = j;
  }
  return out;
}

// One measure_contact() call: the part's blocks, then sub-blocks, are tested against the rock
// and the samples of those that may touch are measured one by one.
class ContactMeter {
public:
  ContactMeter(const ContactRock& rock, const PartSurface& surface, const core::Pose& pose, const VoxelFrame& frame,
               ClearanceMemory& memory)
      : surface_(surface), frame_(frame), air_(rock.air), leaves_(rock.leaves), memory_(memory),
        rock_phi_(rock.grid, frame), rotation_(pose.matrix()), rotation_abs_(rotation_.cwiseAbs()),
        translation_(pose.translation), h_(frame.h), bg_(frame.background), floor_mm_(resolution_floor * frame.h),
        clamped_reach_(bg_ - 0.5 * std::sqrt(3.0) * h_ - floor_mm_), edge_overread_mm_(std::sqrt(0.5) * h_) {}

  ContactMeasure run() {
    const std::size_t blocks = surface_.blocks.size();
    if (memory_.clearance_mm.size() != blocks) {
      memory_.clearance_mm.assign(blocks, std::numeric_limits<float>::quiet_NaN());
      memory_.centre.assign(blocks, core::Vec3::Zero());
    }
    for (std::size_t k = 0; k < blocks; ++k) {
      const SampleBlock& block = surface_.blocks[k];
      const core::Vec3 centre = world(block.centre);
      // Still beyond the band since the clearance was last established: nothing to measure.
      const double moved = (centre - memory_.centre[k]).norm();
      if (memory_.clearance_mm[k] - moved >= bg_) continue;
      // A new bound, unless it cannot reach the band's width yet (the part is near the rock).
      if (std::isnan(memory_.clearance_mm[k]) || memory_.clearance_mm[k] + moved + air_.slack_mm() >= bg_) {
        const double air = air_(centre) - block.radius_mm;
        memory_.clearance_mm[k] = static_cast<float>(air);
        memory_.centre[k] = centre;
        if (air >= bg_) continue;
      }
      if (!may_touch(block, centre, false, block.begin, block.end)) continue;
      out_.sub_blocks_tested += block.end - block.begin;
      for (std::uint32_t b = block.begin; b < block.end; ++b) {
        const SampleBlock& sub = surface_.sub_blocks[b];
        if (!may_touch(sub, world(sub.centre), true, b, b + 1)) continue;
        out_.samples_evaluated += sub.end - sub.begin;
        for (std::uint32_t i = sub.begin; i < sub.end; ++i) measure(surface_.samples[i]);
      }
    }
    finish();
    return std::move(out_);
  }

private:
  // Sub-blocks [first_sub, last_sub) cleared of contact within the band, their samples no nearer
  // the rock than lower_bound.
  struct NearGroup {
    double lower_bound;
    std::uint32_t first_sub, last_sub;
  };

  core::Vec3 world(const core::Vec3& point_b) const { return rotation_ * point_b + translation_; }
  bool clamped_inside(double phi) const { return phi <= -bg_ + 1e-6; }

  // False when no point of `group` (centred at `centre`, world) can be in contact: within the
  // band the distance is known and 1-Lipschitz, so a group whose nearest possible point is still
  // clear holds no contact.
  // Beyond the band (the distance reads +background, all eight voxels around at least that far
  // from the rock) a `small` group is clear too; a larger one by the band's voxels about it
  // (rock_surface_near). A group cleared within the band is a near miss, kept with its
  // bound (sub-blocks [first_sub, last_sub)) for the clearance, settled at the end if needed, or
  // read at once (read_early).
  bool may_touch(const SampleBlock& group, const core::Vec3& centre, bool small, std::uint32_t first_sub,
                 std::uint32_t last_sub) {
    const double phi = rock_phi_(centre);
    if (phi < bg_ - 1e-6) {
      const double clearance = phi - group.radius_mm;
      if (clearance <= floor_mm_) return true;
      if (clearance < bg_) {
        // finish() would read it first, as every group below the surface's reach while no
        // sample is in doubt: read now, while the rock about it is in the sampler's cache.
        const NearGroup group{clearance, first_sub, last_sub};
        out_.near_box.extend(centre);
        if (!doubt_ && !early_doubt_ && clearance < surface_reach_mm()) read_early(group);
        else near_groups_.push_back(group);
      }
      return false;
    }
    if (small && group.radius_mm < clamped_reach_) return false;
    return rock_surface_near(group, centre);
  }

  // Beyond its band the rock reads +-background, which bounds nothing; air there is ruled out by
  // the band's voxels instead. A voxel reads below the band's top only in the band (where it is
  // active) or in the rock beyond it, and no voxel of air beyond the band is next to one of rock
  // beyond it (carving keeps the larger of two distances, neither of which jumps across the
  // band between neighbours), except where the rock is cut off, on the outermost cells of its
  // box. So away from those, where no voxel within a voxel of the group's box in the world is
  // active, every voxel there reads the band's top, as its centre does: the group's centres and
  // samples would all read +background. Near them, or without a map, any leaf within the
  // group's sphere and a voxel keeps it, and a group with no leaf near is all air, or (where
  // rock is cut off) all rock.
  bool rock_surface_near(const SampleBlock& group, const core::Vec3& centre) {
    const Grid::ConstAccessor& acc = rock_phi_.accessor();
    // The box of its box in B turned, or of its sphere, the smaller: what its centres and
    // samples read lies within a voxel of that.
    const core::Vec3 reach =
        (rotation_abs_ * group.half_extent_mm).cwiseMin(group.radius_mm) + core::Vec3::Constant(h_);
    const openvdb::CoordBBox box(frame_.floor(centre - reach), frame_.ceil(centre + reach));
    if (leaves_.covers() && !leaves_.reaches_edge(box))
      return visit_leaf_cells(box, [&](const Coord& origin) {
        if (!leaves_.has_leaf(origin)) return false;
        const Leaf* leaf = acc.probeConstLeaf(origin);  // there, as the map answers for the tree
        return !leaf || any_active_within(*leaf, box);
      });
    const core::Vec3 sphere = core::Vec3::Constant(group.radius_mm + h_);
    const openvdb::CoordBBox near(frame_.floor(centre - sphere), frame_.ceil(centre + sphere));
    if (visit_leaf_cells(near, [&](const Coord& origin) {
          return leaves_.covers() ? leaves_.has_leaf(origin) : acc.probeConstLeaf(origin) != nullptr;
        }))
      return true;
    return acc.getValue(frame_.floor(centre)) < 0;
  }

  void measure(const SurfaceSample& sample) {
    const core::Vec3 x = world(sample.point);
    // The gradient only while the near-miss test still needs it (clear_about).
    core::Vec3 gradient = core::Vec3::Zero();
    const double phi = doubt_ ? rock_phi_(x) : rock_phi_(x, gradient);
    if (phi > 0) {
      note_clearance(x, phi);
      if (!doubt_) doubt_ = !clear_about(x, phi, gradient, sample);
      return;
    }
    doubt_ = true;  // at or in the rock: a contact, or too shallow to tell from one
    // Interference = how deep the surface point is in the rock: zero for surfaces that merely
    // touch, as it must be. A part flush with the rock (a gauge pad on the wall it rides) reads
    // a few hundredths of a voxel either way from interpolation alone; below that floor the
    // voxels cannot tell contact from clearance, and the near-miss flag sends it to the exact
    // engine instead.
    const core::Vec3 n = rotation_ * sample.normal;
    double interference = -phi;
    core::Vec3 rock_outward = core::Vec3::Zero();
    if (clamped_inside(phi)) {
      interference = buried_depth(x, n, rock_outward);
      out_.deeper_than_band = true;
    }
    core::ContactRecord& rec = out_.record;
    rec.max_penetration_mm = std::max(rec.max_penetration_mm, interference);
    if (interference <= floor_mm_) {  // too shallow to tell from touching: no clearance either
      noted_near(x, 0);
      return;
    }
    if (!clamped_inside(phi)) rock_outward = rock_normal(x);
    const double a = sample.area_mm2;
    // Overlap volume of part and rock, by the divergence theorem applied to the field -phi m (m
    // the rock's outward normal, phi linear across the overlap): the integral over the part's
    // surface inside the rock of the interference times -m . n. Exact where the rock is locally
    // plane; a face along the rock normal (a pad's side) adds area but no volume.
    const double facing = rock_outward.norm() > 0 ? -rock_outward.dot(n) : 1.0;
    rec.overlap_volume_mm3 += a * interference * facing;
    rec.area_mm2 += a;
    normal_sum_ += a * n;
    centroid_sum_ += a * x;
    out_.box.extend(x);
    facet_samples_.push_back({sample.facet, a, sample.point});
    const double cell = surface_.spacing_mm;
    contact_cells_.emplace_back(static_cast<int>(std::floor(sample.point.x() / cell)),
                                static_cast<int>(std::floor(sample.point.y() / cell)),
                                static_cast<int>(std::floor(sample.point.z() / cell)));
  }

  // Whether the surface about a sample (at x, world; the rock's distance read there phi) is
  // clear of the rock. Two things can bring it nearer the rock than phi says:
  // - the interpolation itself, exact where the rock is plane on the scale of a few voxels and
  //   over by up to half a cell's face diagonal at a sharp edge of it through the middle of a
  //   cell (the ridges left between kerfs are such edges). The voxels about x bound it: it is
  //   at most how far they stray from their best plane. Or the interpolation is set aside for
  //   the distance the voxels prove, which does not read over at an edge (both
  //   RockSampler::Block, read only where the cheaper test before it leaves the answer open);
  // - the surface between samples, which nears the rock at the rate the distance falls along
  //   it: to first order, down to the lowest corner of the part of the triangle nearer this
  //   sample than its neighbours (nearest_region), and never further than a spacing or than
  //   where the triangle ends that way (a pad's side face nears the wall only as far as its
  //   edge).
  // The surface is clear where phi less both is positive, if need be piece by piece
  // (pieces_clear). Where it is not, the reading counts as the part's clearance (the near miss's
  // value and box), wherever in the band it lies. `gradient` is the distance's, read with phi.
  bool clear_about(const core::Vec3& x, double phi, const core::Vec3& gradient, const SurfaceSample& sample) {
    if (phi <= 0) return noted_near(x, phi);
    const core::Vec3 n = rotation_ * sample.normal;
    const core::Vec3 along = gradient - gradient.dot(n) * n;
    const double rate = along.norm();
    // Clear even if the fall ran a whole spacing: the triangle need not be walked.
    if (phi - rate * surface_.spacing_mm > edge_overread_mm_) return true;
    double fall = 0;
    if (rate > 0) {
      const core::Vec3 toward_b = rotation_.transpose() * (-along / rate);  // down the distance, frame B
      fall = rate * std::min(surface_.spacing_mm, run_within(surface_.triangles[sample.facet], sample, toward_b));
    }
    if (phi - fall > edge_overread_mm_) return true;
    const RockSampler::Block voxels = rock_phi_.block(x);
    if (clears(phi, fall, voxels)) return true;
    Outline corners;
    const int count = nearest_region(surface_, sample, corners);
    if (count >= 3) {
      if (rate > 0 && clears(phi, std::min(fall, lowest_corner(sample.point, gradient, n, corners, count)), voxels))
        return true;
      if (pieces_clear(sample.point, n, corners, count, patch_splits)) return true;
    }
    return noted_near(x, phi);
  }

  // Whether the rock's distance phi, less how much it falls along the surface, is clear of
  // what the voxels about the point leave open.
  bool clears(double phi, double fall, const RockSampler::Block& voxels) const {
    const double left = phi - fall;
    return left > edge_overread_mm_ || voxels.fits_plane_within(left) || voxels.proves_more_than(fall);
  }

  // How far the distance, read at `centre` with `gradient`, falls to first order along the surface
  // (normal n, world) to the lowest of `corners` [0, count) (frame B).
  double lowest_corner(const core::Vec3& centre, const core::Vec3& gradient, const core::Vec3& n,
                       const Outline& corners, int count) const {
    const core::Vec3 down_b = rotation_.transpose() * (gradient.dot(n) * n - gradient);
    double fall = 0;
    for (int k = 0; k < count; ++k) fall = std::max(fall, down_b.dot(corners[k] - centre));
    return fall;
  }

  // Whether every triangle fanning from `centre` to the edges of the convex patch `corners`
  // [0, count) (frame B, normal n) is clear, each read about its centroid, and where one is not,
  // its own three triangles, `splits` times over.
  bool pieces_clear(const core::Vec3& centre, const core::Vec3& n, const Outline& corners, int count, int splits) {
    for (int k = 0; k < count; ++k) {
      const Outline piece = {centre, corners[k], corners[(k + 1) % count]};
      const core::Vec3 middle = (piece[0] + piece[1] + piece[2]) / 3;
      const core::Vec3 x = world(middle);
      core::Vec3 gradient;
      const double phi = rock_phi_(x, gradient);
      if (phi <= 0) return false;
      if (clears(phi, lowest_corner(middle, gradient, n, piece, 3), rock_phi_.block(x))) continue;
      if (splits <= 1 || !pieces_clear(middle, n, piece, 3, splits - 1)) return false;
    }
    return true;
  }

  bool noted_near(const core::Vec3& x, double phi) {
    double& gap = reading_early_ ? early_gap_mm_ : out_.gap_mm;
    core::Box& box = reading_early_ ? early_near_box_ : out_.near_box;
    gap = std::min(gap, phi);
    box.extend(x);
    return false;
  }

  // How clear a sample must read to be clear about it too: the distance falls along the surface
  // no faster than its own rate, 1.
  double surface_reach_mm() const { return edge_overread_mm_ + surface_.spacing_mm; }

  // Every sample of `group`: its clearance noted, and whether the surface about it is clear
  // while none so far is in `doubt`.
  void read_group(const NearGroup& group, bool& doubt) {
    for (std::uint32_t b = group.first_sub; b < group.last_sub; ++b)
      for (std::uint32_t i = surface_.sub_blocks[b].begin; i < surface_.sub_blocks[b].end; ++i) {
        const SurfaceSample& sample = surface_.samples[i];
        const core::Vec3 x = world(sample.point);
        core::Vec3 gradient = core::Vec3::Zero();  // read only while no sample is in doubt
        const double phi = doubt ? rock_phi_(x) : rock_phi_(x, gradient);
        note_clearance(x, phi);
        if (!doubt) doubt = !clear_about(x, phi, gradient, sample);
      }
  }

  // A near group finish() would read first (its bound below the surface's reach, no sample in
  // doubt), read as soon as it is found, on the side: what it notes counts only if, at the end,
  // no sample is in doubt; otherwise finish() reads every group afresh, in order, as if none had
  // been read early.
  void read_early(const NearGroup& group) {
    early_groups_.push_back(group);
    reading_early_ = true;
    read_group(group, early_doubt_);
    reading_early_ = false;
  }

  // How far from `sample` along the in-plane direction `u` its triangle goes on (B).
  static double run_within(const std::array<core::Vec3, 3>& t, const SurfaceSample& sample, const core::Vec3& u) {
    double run = std::numeric_limits<double>::infinity();
    for (int e = 0; e < 3; ++e) {
      const core::Vec3 a = t[e], edge = t[(e + 1) % 3] - a;
      // s + r u = a + q edge, in the triangle's plane: r from the components along its normal.
      const double across = u.cross(edge).dot(sample.normal);
      if (across == 0) continue;
      const double r = (a - sample.point).cross(edge).dot(sample.normal) / across;
      if (r > 0) run = std::min(run, r);
    }
    return run;
  }

  // A clearance read within the band.
  void note_clearance(const core::Vec3& x, double phi) {
    if (phi > 0 && phi < bg_) noted_near(x, phi);
  }

  // Depth in the rock of a surface point the band reads as clamped, and the direction toward
  // the surface (the rock's outward normal there): walk in a few directions (into the part, and
  // both ways along each world axis) until the rock's distance is known; each walk bounds the
  // depth from above by its length plus the distance read at its end, and the least bound is
  // taken (exact along the surface's normal).
  double buried_depth(const core::Vec3& point, const core::Vec3& normal, core::Vec3& outward) {
    const double stride = bg_ - h_;
    const core::Vec3 directions[] = {-normal,           core::Vec3::UnitX(), -core::Vec3::UnitX(), core::Vec3::UnitY(),
                                     -core::Vec3::UnitY(), core::Vec3::UnitZ(), -core::Vec3::UnitZ()};
    double depth = deepest_march_mm;
    outward = -normal;
    for (const core::Vec3& u : directions)
      for (double s = stride; s < depth; s += stride) {
        const double phi = rock_phi_(point + s * u);
        if (clamped_inside(phi)) continue;
        if (s - phi < depth) {
          depth = s - phi;
          outward = u;
        }
        break;
      }
    return depth;
  }

  // Unit outward normal of the rock at a point inside its band, from central differences; zero
  // where they vanish.
  core::Vec3 rock_normal(const core::Vec3& x) {
    const core::Vec3 g(rock_phi_(x + core::Vec3(h_, 0, 0)) - rock_phi_(x - core::Vec3(h_, 0, 0)),
                       rock_phi_(x + core::Vec3(0, h_, 0)) - rock_phi_(x - core::Vec3(0, h_, 0)),
                       rock_phi_(x + core::Vec3(0, 0, h_)) - rock_phi_(x - core::Vec3(0, 0, h_)));
    return g.norm() > 0 ? core::Vec3(g.normalized()) : core::Vec3::Zero();
  }

  void finish() {
    core::ContactRecord& rec = out_.record;
    if (rec.area_mm2 <= 0) {
      // Not in contact: whether a contact is possible (a near miss), and the clearance. The
      // groups cleared within the band are read in the order of their bounds: each sample's
      // patch until one cannot be cleared, then only while a bound is below the least clearance
      // seen. Where no sample is in doubt, the groups read early stand for their turn: they
      // would come first (every group below the surface's reach), and the least clearance and
      // the box of their samples are the same in any order. Where one is, every group is read
      // here.
      if (!doubt_ && !early_doubt_) {
        out_.gap_mm = std::min(out_.gap_mm, early_gap_mm_);
        out_.near_box.extend(early_near_box_);
      } else {
        near_groups_.insert(near_groups_.end(), early_groups_.begin(), early_groups_.end());
      }
      std::sort(near_groups_.begin(), near_groups_.end(), [](const NearGroup& a, const NearGroup& b) {
        return a.lower_bound < b.lower_bound || (a.lower_bound == b.lower_bound && a.first_sub < b.first_sub);
      });
      for (const NearGroup& group : near_groups_) {
        const double clear_from = doubt_ ? out_.gap_mm : surface_reach_mm();
        if (group.lower_bound >= clear_from && group.lower_bound >= out_.gap_mm) break;
        read_group(group, doubt_);
      }
      rec = core::ContactRecord{};
      out_.deeper_than_band = false;
      out_.contact_possible = doubt_;
      return;
    }
    rec.overlap_volume_mm3 = std::max(0.0, rec.overlap_volume_mm3);  // back faces can outweigh on a curved rock
    rec.mean_penetration_mm = rec.overlap_volume_mm3 / rec.area_mm2;
    rec.centroid = centroid_sum_ / rec.area_mm2;
    if (normal_sum_.norm() > 0) rec.normal = normal_sum_.normalized();
    rec.patches = count_patches(contact_cells_);
    rec.facets = by_facet(facet_samples_);
  }

  const PartSurface& surface_;
  const VoxelFrame& frame_;
  const AirClearance& air_;
  const LeafMap& leaves_;
  ClearanceMemory& memory_;
  RockSampler rock_phi_;
  const core::Mat3 rotation_;
  const core::Mat3 rotation_abs_;  ///< its entries' magnitudes: how far a box in B reaches along each world axis
  const core::Vec3 translation_;
  const double h_, bg_, floor_mm_;
  const double clamped_reach_;  ///< a group this small is clear where the rock reads beyond its band
  ContactMeasure out_;
  core::Vec3 normal_sum_ = core::Vec3::Zero(), centroid_sum_ = core::Vec3::Zero();
  std::vector<Coord> contact_cells_;
  std::vector<FacetSample> facet_samples_;  ///< the samples in contact
  std::vector<NearGroup> near_groups_;  ///< those not read early
  bool doubt_ = false;  ///< some sample read lies in or at the rock, or the surface about it may
  // What the near groups read early noted (read_early), kept apart until finish().
  std::vector<NearGroup> early_groups_;
  bool reading_early_ = false;
  bool early_doubt_ = false;
  double early_gap_mm_ = 1e300;
  core::Box early_near_box_;
  const double edge_overread_mm_;  ///< the most interpolation can overstate the distance to a sharp rock edge by
};

}  // namespace

// By union-find. Cells are found by a dense index of their bounding box when that is small (a
// part's patches span few cells), else by binary search in the sorted cells.
int count_patches(const std::vector<Coord>& cells) {
  if (cells.empty()) return 0;
  openvdb::CoordBBox box;
  for (const Coord& c : cells) box.expand(c);
  box.expand(1);  // every neighbour looked up lies in the box
  const Coord dims = box.dim();
  const std::size_t volume = static_cast<std::size_t>(dims.x()) * dims.y() * dims.z();
  const bool dense = volume <= 64 * cells.size() + 4096;
  const auto slot = [&](const Coord& c) {
    return (static_cast<std::size_t>(c.x() - box.min().x()) * dims.y() + (c.y() - box.min().y())) * dims.z() +
           (c.z() - box.min().z());
  };
  std::vector<int> index(dense ? volume : 0, -1);
  std::vector<std::pair<Coord, int>> sorted;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    if (dense) index[slot(cells[i])] = static_cast<int>(i);
    else sorted.emplace_back(cells[i], static_cast<int>(i));
  }
  std::sort(sorted.begin(), sorted.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  const auto lookup = [&](const Coord& c) {
    if (dense) return index[slot(c)];
    const auto it = std::lower_bound(sorted.begin(), sorted.end(), c,
                                     [](const auto& entry, const Coord& key) { return entry.first < key; });
    return it != sorted.end() && it->first == c ? it->second : -1;
  };
  std::vector<int> parent(cells.size());
  std::iota(parent.begin(), parent.end(), 0);
  const auto find = [&](int i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  for (std::size_t i = 0; i < cells.size(); ++i)
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          const int j = lookup(cells[i].offsetBy(dx, dy, dz));
          if (j >= 0) parent[find(static_cast<int>(i))] = find(j);
        }
  int patches = 0;
  for (std::size_t i = 0; i < cells.size(); ++i) patches += find(static_cast<int>(i)) == static_cast<int>(i);
  return patches;
}

ContactMeasure measure_contact(const ContactRock& rock, const PartSurface& surface, const core::Pose& pose,
                               const VoxelFrame& frame, ClearanceMemory& memory) {
  return ContactMeter(rock, surface, pose, frame, memory).run();
}

}  // namespace bitsim::voxel
