#include "voxel/rock_builder.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <openvdb/tools/ChangeBackground.h>
#include <openvdb/tools/MeshToVolume.h>
#include <openvdb/tools/Prune.h>
#include <tbb/parallel_for.h>

#include "core/base/error.hpp"
#include "core/mesh/mesh_check.hpp"
#include "core/mesh/mesh_io.hpp"
#include "core/run/steady_hole.hpp"
#include "voxel/rock_cells.hpp"

namespace bitsim::voxel {
namespace {

// The rock inside the voxel box `box`, whose signed distance (world, mm; 1-Lipschitz) is `sdf`:
// the narrow band is filled a leaf (8^3 voxels) at a time in parallel, and every leaf-sized
// block without band voxels becomes a tile, of rock (-background) or of air (the background).
// Within a leaf the band is looked for in its eight 4^3 cubes: a cube whose centre is farther
// from the surface than its half-diagonal plus the band holds no band voxel, and its voxels get
// the clamped value without a distance each.
// Only the surfaces `sdf` describes get a band; where the box cuts the rock off, the rock simply
// stops, without a band: the box lies beyond anything the bit reaches, and a band over those
// cut faces (the outside of the rock block) would double the voxels to keep for nothing.
template <class Sdf>
Grid::Ptr fill_rock(const VoxelFrame& frame, const openvdb::CoordBBox& box, const Sdf& sdf) {
  const int dim = static_cast<int>(Leaf::DIM);
  std::vector<Coord> origins;
  visit_leaf_cells(box, [&](const Coord& origin) {
    origins.push_back(origin);
    return false;
  });

  const int half = dim / 2;
  const double half_diagonal = 0.5 * std::sqrt(3.0) * dim * frame.h;
  const double cube_reach = 0.5 * std::sqrt(3.0) * (half - 1) * frame.h + frame.background;
  const float bg = frame.background;
  std::vector<Leaf*> leaves(origins.size(), nullptr);
  std::vector<char> rock_tile(origins.size(), 0);
  tbb::parallel_for(std::size_t(0), origins.size(), [&](std::size_t n) {
    const Coord& o = origins[n];
    const core::Vec3 centre = frame.centre(o) + core::Vec3::Constant(0.5 * (dim - 1) * frame.h);
    const double phi_centre = sdf(centre);
    if (std::abs(phi_centre) > half_diagonal + bg) {
      rock_tile[n] = phi_centre < 0;
      return;
    }
    auto leaf = std::make_unique<Leaf>(o, bg, false);
    bool any = false;
    for (int cube = 0; cube < 8; ++cube) {
      const Coord first = o.offsetBy((cube >> 2) * half, ((cube >> 1) & 1) * half, (cube & 1) * half);
      const double phi_cube = sdf(frame.centre(first) + core::Vec3::Constant(0.5 * (half - 1) * frame.h));
      const bool clamped = std::abs(phi_cube) > cube_reach;
      for (int i = 0; i < half; ++i)
        for (int j = 0; j < half; ++j)
          for (int k = 0; k < half; ++k) {
            const Coord ijk = first.offsetBy(i, j, k);
            const double phi = clamped ? phi_cube : sdf(frame.centre(ijk));
            if (std::abs(phi) < bg) {
              leaf->setValueOn(ijk, static_cast<float>(phi));
              any = true;
            } else {
              leaf->setValueOnly(ijk, phi < 0 ? -bg : bg);
            }
          }
    }
    if (any) leaves[n] = leaf.release();
    else rock_tile[n] = phi_centre < 0;
  });

  Grid::Ptr grid = Grid::create(bg);
  grid->setTransform(openvdb::math::Transform::createLinearTransform(frame.h));
  grid->setGridClass(openvdb::GRID_LEVEL_SET);
  grid->setName("rock");
  auto& tree = grid->tree();
  for (std::size_t n = 0; n < origins.size(); ++n) {
    if (leaves[n]) tree.addLeaf(leaves[n]);
    else if (rock_tile[n]) tree.addTile(1, origins[n], -bg, false);
  }
  // Merges uniform nodes (the leaf-sized tiles of rock, in the main) into larger tiles. Not
  // pruneLevelSet: it gives a node without active voxels the sign of its first value, which
  // is wrong for a node the cut-off faces cross (rock and air there meet without a band).
  openvdb::tools::prune(tree);
  return grid;
}

openvdb::CoordBBox voxel_box(const VoxelFrame& frame, const core::Box& box) {
  const core::Vec3 pad = core::Vec3::Constant(frame.background + 2 * frame.h);
  return openvdb::CoordBBox(frame.floor(box.min - pad), frame.ceil(box.max + pad));
}

Grid::Ptr rock_from_mesh(const core::TriangleMesh& rock, const std::string& path, const VoxelFrame& frame) {
  core::require_closed_outward(rock, path + ": rock mesh");
  std::vector<openvdb::Vec3s> points;
  std::vector<openvdb::Vec3I> triangles;
  for (const core::Vec3& v : rock.vertices)
    points.emplace_back(static_cast<float>(v.x()), static_cast<float>(v.y()), static_cast<float>(v.z()));
  for (const auto& t : rock.triangles) triangles.emplace_back(t[0], t[1], t[2]);
  const auto transform = openvdb::math::Transform::createLinearTransform(frame.h);
  Grid::Ptr grid = openvdb::tools::meshToLevelSet<Grid>(*transform, points, triangles,
                                                        static_cast<float>(frame.background / frame.h));
  // Its background comes from the half-width in voxels times the voxel size, in single
  // precision, which can miss the frame's by a unit in the last place: the contact measures
  // take a value below the frame's background for one in the band.
  openvdb::tools::changeLevelSetBackground(grid->tree(), frame.background);
  grid->setName("rock");
  return grid;
}

}  // namespace

InitialRock build_rock(const core::Bit& bit, const core::RockOptions& rock, const core::Motion& motion,
                       const core::RunReach& reach, const VoxelFrame& frame) {
  const core::Box& b = reach.box;
  switch (rock.initial) {
    case core::InitialRock::mesh:
      return {rock_from_mesh(rock.mesh, rock.mesh_file, frame), {}};
    case core::InitialRock::flat: {
      const core::Box block = core::flat_rock_block(bit, motion, reach);
      // The top face, and for a linear pass the faces the cutter enters and leaves by; the
      // block's other faces are beyond the bit's reach.
      const bool linear = motion.type() == core::MotionType::linear;
      const auto sdf = [&](const core::Vec3& p) {
        const double top = p.z() - block.max.z();
        return linear ? std::max({top, block.min.x() - p.x(), p.x() - block.max.x()}) : top;
      };
      const openvdb::CoordBBox extent = voxel_box(frame, block);
      return {fill_rock(frame, extent, sdf), extent};
    }
    case core::InitialRock::steady: {
      const double half_diagonal = 0.5 * std::sqrt(3.0) * Leaf::DIM * frame.h;
      const core::SteadyHole hole = core::steady_hole_of(bit, motion, {frame.h / 5, reach.wall_top_z,
                                                                       frame.background + half_diagonal + frame.h});
      const core::Pose world_to_hole = hole.frame_to_world().inverse();
      const double outer = reach.max_radius_mm;
      const double bottom = b.min.z();
      const double top = hole.wall_top_mm();
      const auto sdf = [&](const core::Vec3& p) { return hole.signed_distance(world_to_hole.apply(p)); };
      core::Box block;
      block.min = core::Vec3(-outer, -outer, bottom);
      block.max = core::Vec3(outer, outer, top);
      const openvdb::CoordBBox extent = voxel_box(frame, block);
      return {fill_rock(frame, extent, sdf), extent};
    }
  }
  throw core::RunError("unknown initial rock");
}

Grid::Ptr closed_copy(const Grid& rock, const openvdb::CoordBBox& extent, const VoxelFrame& frame) {
  Grid::Ptr copy = rock.deepCopy();
  if (extent.empty()) return copy;
  // Distance (voxels, negative inside) to the box of voxel centres that the rock fills.
  const auto box_phi = [&](const Coord& c) {
    int inside = std::numeric_limits<int>::max();
    for (int axis = 0; axis < 3; ++axis)
      inside = std::min({inside, c[axis] - extent.min()[axis], extent.max()[axis] - c[axis]});
    return -static_cast<double>(inside) * frame.h;
  };
  // Only voxels within a band of the box's faces change.
  const int band = static_cast<int>(std::ceil(frame.background / frame.h)) + 1;
  const float bg = frame.background;
  auto acc = copy->getAccessor();
  // The rock's leaves and tiles are leaf-aligned, so they may stick out of `extent` by up to a
  // leaf: the loop covers the aligned box, and what sticks out becomes air.
  const int last = static_cast<int>(Leaf::DIM) - 1;
  const Coord& e0 = extent.min();
  const Coord& e1 = extent.max();
  const Coord lo(e0.x() & ~last, e0.y() & ~last, e0.z() & ~last);
  const Coord hi(e1.x() | last, e1.y() | last, e1.z() | last);
  for (int x = lo.x(); x <= hi.x(); ++x)
    for (int y = lo.y(); y <= hi.y(); ++y) {
      const bool side = x - e0.x() < band || e1.x() - x < band || y - e0.y() < band || e1.y() - y < band;
      for (int z = lo.z(); z <= hi.z(); ++z) {
        if (!side && z - e0.z() == band && e1.z() - band > z) z = e1.z() - band;  // skip the interior
        const Coord ijk(x, y, z);
        const float phi = acc.getValue(ijk);
        if (phi >= bg) continue;  // air stays air
        const float closed = std::max(phi, static_cast<float>(box_phi(ijk) + frame.h));
        if (closed < bg) acc.setValueOn(ijk, closed);
        else acc.setValueOff(ijk, bg);
      }
    }
  return copy;
}

}  // namespace bitsim::voxel
