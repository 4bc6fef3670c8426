#include "voxel/voxel_engine.hpp"

#include <limits>
#include <mutex>

#include <openvdb/tools/Prune.h>
#include <openvdb/tools/VolumeToMesh.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_invoke.h>

#include "core/mesh/convex_pieces.hpp"
#include "core/bit/cutter_geometry.hpp"
#include "core/base/error.hpp"
#include "core/base/text.hpp"
#include "core/base/wall_clock.hpp"
#include "core/mesh/mesh.hpp"
#include "core/run/run_reach.hpp"
#include "voxel/carve.hpp"
#include "voxel/contact.hpp"
#include "voxel/cylinder_sdf.hpp"
#include "voxel/polytope_sdf.hpp"
#include "voxel/rock_builder.hpp"
#include "voxel/sliver.hpp"

namespace bitsim::voxel {
namespace {

using Clock = core::WallClock;
using core::seconds_since;

constexpr int prune_every_steps = 32;  // collapses band leaves the cutters pushed into air

// A cutter's diamond table is swept as one or more convex pieces, each carved on its own
// against the rock of the step's start; apply() counts the rock two pieces both reach once.
struct CutterState {
  int part = -1;
  core::Pose table_in_b;            ///< local cutter frame -> B
  std::size_t first_piece = 0, end_piece = 0;  ///< its pieces in Impl::pieces
};

struct PieceState {
  std::unique_ptr<TableSdf> sdf;
  std::size_t cutter = 0;           ///< in Impl::cutters
  std::vector<core::Vec3> corners;  ///< of the piece's local bounding box
};

// The table's pieces in its local frame: the analytic chamfered cylinder, or the convex
// pieces of an imported mesh.
std::vector<std::unique_ptr<TableSdf>> table_pieces(const core::Part& part, const core::Cutter& c,
                                                    const core::Pose& table_in_b, double band_mm) {
  std::vector<std::unique_ptr<TableSdf>> pieces;
  if (c.cylindrical) {
    pieces.push_back(std::make_unique<CylinderSdf>(c));
    return pieces;
  }
  if (part.convex_pieces.empty())
    throw core::InputError("voxel engine: cutting part '" + part.name + "' is not a chamfered cylinder (" +
                           c.shape_note + "); the voxel engine sweeps only convex pieces");
  // The union is swept as the least of the pieces' distances, which is right inside it only
  // where one piece holds all the table around a point, as deep as the band: pieces that abut,
  // or overlap less deep, would leave rock along their common part uncounted.
  if (const auto contact = core::shallow_contact(part.convex_pieces, core::convexity_tolerance_mm, band_mm))
    throw core::InputError("voxel engine: cutting part '" + part.name + "': its convex " + core::describe(*contact));
  const core::Pose b_to_local = table_in_b.inverse();
  for (const core::TriangleMesh& piece : part.convex_pieces) {
    core::TriangleMesh local = piece;
    for (core::Vec3& v : local.vertices) v = b_to_local.apply(v);
    pieces.push_back(std::make_unique<PolytopeSdf>(local));
  }
  return pieces;
}

// The record of a cutter whose table is several pieces, from theirs: volumes added (apply()
// already took from a later piece what an earlier one removed first), the centroid of what the
// pieces removed less what they gave back (the rock two pieces both reach counted once), the
// normal weighted as within one carving (where pieces overlap, both count: a lean toward the
// overlap), the depth the largest. One piece: its record as it is.
core::CutRecord cutter_cut(const std::vector<Carving>& carvings, std::size_t first, std::size_t end) {
  if (end - first == 1) return carvings[first].cut;
  core::CutRecord cut;
  core::Vec3 moment = core::Vec3::Zero(), normal_sum = core::Vec3::Zero();
  for (std::size_t i = first; i < end; ++i) {
    const Carving& c = carvings[i];
    cut.removed_volume_mm3 += c.cut.removed_volume_mm3;
    for (int r = 0; r < core::cutter_region_count; ++r) cut.region_volume_mm3[r] += c.cut.region_volume_mm3[r];
    cut.depth_mm = std::max(cut.depth_mm, c.cut.depth_mm);
    moment += c.centroid_weight * c.cut.centroid + c.giveback_moment;
    normal_sum += c.normal_weight * c.cut.rock_normal;
  }
  if (cut.removed_volume_mm3 > 0) cut.centroid = moment / cut.removed_volume_mm3;
  if (normal_sum.norm() > 0) cut.rock_normal = normal_sum.normalized();
  return cut;
}

struct ContactState {
  int part = -1;
  PartSurface surface;
  ClearanceMemory memory;
};

// Contact surfaces are sampled about as finely as the rock is resolved, in blocks of a leaf's
// size (8 voxels), which one rock sample or a few leaf probes clear when away from the rock, and
// those in 3^3 sub-blocks, small enough that a distance read beyond the band clears them.
// Measured on the default case: smaller blocks cost more in tests than they save in samples.
constexpr double sample_spacing_voxels = 1.5;
// A voxel coarser than this fraction of the smallest cutter's diameter is refused: the removed
// volume of the default case falls 0.5 % short at 1/16, 3 % at 1/13 and 14 % at 1/8.
constexpr double coarsest_voxels_per_cutter = 16;
constexpr double sample_sub_block_voxels = 8.0 / 3;
constexpr int sub_blocks_per_side = 3;

void add_flag(core::StepInteractions& out, int part, const char* reason, const core::StepSpan& span,
              const core::Box& box, double value) {
  core::Flag f;
  f.part = part;
  f.reason = reason;
  f.t0_s = span.t0_s;
  f.t1_s = span.t1_s;
  f.box = box;
  f.value = value;
  out.flags.push_back(f);
}

}  // namespace

struct VoxelEngine::Impl {
  core::VoxelOptions options;
  VoxelFrame frame;
  const core::Bit* bit = nullptr;
  Grid::Ptr rock;
  openvdb::CoordBBox rock_extent;  ///< where the initial rock was cut off (rock_builder.hpp)
  AirClearance air;                ///< from the initial rock: holds for every later one
  LeafMap leaves;                  ///< of `rock`, kept in step with it
  std::vector<CutterState> cutters;
  std::vector<PieceState> pieces;  ///< of all cutters, cutter by cutter
  std::vector<ContactState> contacts;
  std::vector<Carving> carvings;   ///< one per piece, its buffers reused from step to step
  std::size_t steps_done = 0;
  core::EngineWork work;
};

VoxelEngine::VoxelEngine(const core::VoxelOptions& options) : impl_(std::make_unique<Impl>()) {
  static std::once_flag initialised;
  std::call_once(initialised, [] { openvdb::initialize(); });
  impl_->options = options;
  impl_->frame.h = options.size_mm;
  impl_->frame.background = static_cast<float>(options.band_voxels * options.size_mm);
}

VoxelEngine::~VoxelEngine() = default;

double VoxelEngine::sagitta_tolerance_mm() const { return 0.1 * impl_->frame.h; }

// The rock's band, a leaf at a time (about 60 % of a band leaf's voxels are band), and the
// contact parts' samples. With the results and the process itself (run_guard.cpp), it comes
// within 16 % below the default case's peak memory at 0.1 mm voxels and 8 % at 0.25 mm
// (bench/README.md); the carving's buffers, which grow with the voxels a step changes, are left out.
double VoxelEngine::estimated_memory_bytes(const core::Bit& bit, const core::RunReach& reach) const {
  const double h = impl_->frame.h;
  double smallest = std::numeric_limits<double>::infinity();  // a CAD table's is its width about its axis
  for (const core::Cutter& c : bit.cutters) smallest = std::min(smallest, c.design.diameter_mm);
  if (h > smallest / coarsest_voxels_per_cutter)
    throw core::InputError("voxel.size = " + core::format_number(h) + " mm is coarser than 1/" +
                           core::format_number(coarsest_voxels_per_cutter) + " of the smallest cutter (" +
                           core::format_number(smallest) + " mm, so at most " +
                           core::format_number(smallest / coarsest_voxels_per_cutter) +
                           " mm): its chips would be read short");
  constexpr double band_fill = 0.6;
  const double band_voxels = core::rock_surface_estimate_mm2(reach) / (h * h) * 2 * impl_->options.band_voxels;
  double contact_area = 0;
  for (const core::Part& part : bit.parts)
    if (!core::removes_rock(part.role)) contact_area += core::surface_area(part.mesh);
  const double spacing = sample_spacing_voxels * h;
  return band_voxels * sizeof(float) / band_fill + contact_area / (spacing * spacing) * sizeof(SurfaceSample);
}

void VoxelEngine::start(const core::Bit& bit, const core::RockOptions& rock, const core::Motion& motion,
                        const core::RunReach& reach) {
  Impl& m = *impl_;
  m.bit = &bit;
  for (std::size_t p = 0; p < bit.parts.size(); ++p) {
    const core::Part& part = bit.parts[p];
    if (core::removes_rock(part.role)) {
      const core::Cutter& c = bit.cutters.at(part.cutter);
      CutterState s{static_cast<int>(p), core::revolution_frame(c.face_centre, c.axis), m.pieces.size(), 0};
      for (std::unique_ptr<TableSdf>& sdf : table_pieces(part, c, s.table_in_b, m.frame.background)) {
        const core::Box box = sdf->local_box();
        PieceState piece{std::move(sdf), m.cutters.size(), {}};
        for (int corner = 0; corner < 8; ++corner)
          piece.corners.emplace_back(corner & 1 ? box.max.x() : box.min.x(), corner & 2 ? box.max.y() : box.min.y(),
                                     corner & 4 ? box.max.z() : box.min.z());
        m.pieces.push_back(std::move(piece));
      }
      s.end_piece = m.pieces.size();
      m.cutters.push_back(s);
    } else {
      m.contacts.push_back({static_cast<int>(p), {}, {}});
    }
  }
  // The contact surfaces and the rock at once: neither needs the other, and the biggest
  // surface (the body's) alone takes about as long as the rock.
  InitialRock initial;
  tbb::parallel_invoke(
      [&] {
        tbb::parallel_for(std::size_t(0), m.contacts.size(), [&](std::size_t i) {
          m.contacts[i].surface = make_part_surface(bit.parts[m.contacts[i].part].mesh,
                                                    sample_spacing_voxels * m.frame.h,
                                                    sample_sub_block_voxels * m.frame.h, sub_blocks_per_side);
        });
      },
      [&] { initial = build_rock(bit, rock, motion, reach, m.frame); });
  m.rock = initial.grid;
  m.rock_extent = initial.extent;
  m.air = AirClearance(*m.rock, m.frame);
  m.leaves = LeafMap(*m.rock);
}

core::StepInteractions VoxelEngine::advance(const core::StepSpan& span) {
  Impl& m = *impl_;
  core::StepInteractions out;
  out.parts.resize(m.bit->parts.size());
  Clock::time_point phase = Clock::now();

  // A warm-up step only takes its rock out (voxel.warmup): it builds the hole the measured steps
  // cut, and no result reads its records; neither its chips, its slivers nor the contact parts
  // are measured.
  const bool only_carve = !span.measured && !m.options.measure_warmup;
  // Cutters' pieces: carve in parallel against the rock of the step's start, then write the
  // carvings as if in part order.
  std::vector<Carving>& carvings = m.carvings;
  carvings.resize(m.pieces.size());
  tbb::parallel_for(std::size_t(0), m.pieces.size(), [&](std::size_t i) {
    const PieceState& piece = m.pieces[i];
    TableSweep sweep;
    sweep.sdf = piece.sdf.get();
    sweep.measure_chip = !only_carve;
    for (const core::Pose& pose : span.poses) {
      const core::Pose to_world = pose * m.cutters[piece.cutter].table_in_b;
      sweep.table_to_world.emplace_back(to_world);
      sweep.world_to_table.emplace_back(to_world.inverse());
      for (const core::Vec3& corner : piece.corners) sweep.world_box.extend(to_world.apply(corner));
    }
    carve(*m.rock, sweep, m.frame, carvings[i]);
  });
  const Clock::time_point write_start = Clock::now();
  apply(*m.rock, carvings, m.frame);
  for (const Carving& carving : carvings)
    for (const LeafRun& run : carving.leaves) m.leaves.add(run.origin);
  m.work.write_s += seconds_since(write_start);
  for (const Carving& carving : carvings) {
    m.work.cells_changed += carving.changes.size();
    m.work.cells_tested += carving.voxels_tested;
    m.work.distance_evaluations += carving.table_evaluations;
  }
  if (!only_carve) {
    for (const CutterState& c : m.cutters) {
      const core::CutRecord cut = cutter_cut(carvings, c.first_piece, c.end_piece);
      out.parts[c.part].cut = cut;
      if (cut.removed_volume_mm3 > 0 && cut.depth_mm < 2 * m.frame.h) {
        core::Box box;
        for (std::size_t i = c.first_piece; i < c.end_piece; ++i) box.extend(carvings[i].box);
        add_flag(out, c.part, "thin_chip", span, box, cut.depth_mm);
      }
    }
  }
  // Exact pruning (uniform nodes only), not pruneLevelSet: see fill_rock in rock_builder.cpp.
  if (++m.steps_done % prune_every_steps == 0) {
    openvdb::tools::prune(m.rock->tree());
    m.leaves.rebuild(*m.rock);
  }
  m.work.sweep_s += seconds_since(phase);
  if (only_carve) {
    out.recorded = false;
    return out;
  }

  // Then the rock is only read: the slivers the carvings left and the contact parts against
  // the rock at the end of the step, all in one parallel loop (one wait for the slowest task
  // rather than two).
  phase = Clock::now();
  std::vector<SliverReport> slivers(m.pieces.size());
  std::vector<ContactMeasure> measures(m.contacts.size());
  tbb::parallel_for(std::size_t(0), m.contacts.size() + m.pieces.size(), [&](std::size_t n) {
    if (n < m.contacts.size()) {
      measures[n] = measure_contact({*m.rock, m.air, m.leaves}, m.contacts[n].surface, span.poses.back(), m.frame,
                                    m.contacts[n].memory);
    } else {
      const std::size_t i = n - m.contacts.size();
      slivers[i] = find_slivers(*m.rock, carvings[i], m.frame, 2 * m.frame.h);
    }
  });
  // One sliver flag per cutter: the box of its pieces' slivers, the thinnest.
  for (const CutterState& c : m.cutters) {
    SliverReport cutter;
    for (std::size_t i = c.first_piece; i < c.end_piece; ++i) {
      if (!slivers[i].found) continue;
      cutter.found = true;
      cutter.box.extend(slivers[i].box);
      cutter.thickness_mm = std::min(cutter.thickness_mm, slivers[i].thickness_mm);
    }
    if (cutter.found) add_flag(out, c.part, "rock_sliver", span, cutter.box, cutter.thickness_mm);
  }
  for (std::size_t i = 0; i < m.contacts.size(); ++i) {
    const int part = m.contacts[i].part;
    const ContactMeasure& c = measures[i];
    out.parts[part].contact = c.record;
    m.work.contact_samples += c.samples_evaluated;
    m.work.contact_sub_blocks += c.sub_blocks_tested;
    if (c.record.area_mm2 > 0) {
      if (c.record.max_penetration_mm < 2 * m.frame.h)
        add_flag(out, part, "thin_contact", span, c.box, c.record.max_penetration_mm);
      if (c.deeper_than_band)
        add_flag(out, part, "deep_contact", span, c.box, c.record.max_penetration_mm);
    } else if (c.contact_possible) {
      add_flag(out, part, "near_miss", span, c.near_box, c.gap_mm);
    }
  }

  m.work.measures_s += seconds_since(phase);
  return out;
}

core::EngineWork VoxelEngine::work() const { return impl_->work; }

core::TriangleMesh VoxelEngine::rock_surface() const {
  std::vector<openvdb::Vec3s> points;
  std::vector<openvdb::Vec3I> triangles;
  std::vector<openvdb::Vec4I> quads;
  openvdb::tools::volumeToMesh(*closed_copy(*impl_->rock, impl_->rock_extent, impl_->frame), points, triangles,
                               quads, 0.0);
  core::TriangleMesh mesh;
  mesh.vertices.reserve(points.size());
  for (const auto& p : points) mesh.vertices.emplace_back(p.x(), p.y(), p.z());
  // volumeToMesh winds its polygons clockwise seen from outside the solid; core meshes are
  // counter-clockwise.
  for (const auto& t : triangles) mesh.triangles.push_back({t[0], t[2], t[1]});
  for (const auto& q : quads) {
    mesh.triangles.push_back({q[0], q[2], q[1]});
    mesh.triangles.push_back({q[0], q[3], q[2]});
  }
  return mesh;
}

void VoxelEngine::write_rock_file(const std::string& path) const {
  try {
    openvdb::io::File file(path);
    file.write({closed_copy(*impl_->rock, impl_->rock_extent, impl_->frame)});
    file.close();
  } catch (const openvdb::Exception& e) {
    throw core::RunError(path + ": cannot write VDB file: " + e.what());
  }
}

}  // namespace bitsim::voxel
