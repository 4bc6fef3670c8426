#include "voxel/sliver.hpp"

#include <algorithm>
#include <cmath>

namespace bitsim::voxel {

SliverReport find_slivers(const Grid& rock, const Carving& carving, const VoxelFrame& frame,
                          double max_thickness_mm) {
  // |grad phi| of a well-resolved surface is 1; where two faces meet head-on it drops toward 0.
  // Half way (faces within about 60 degrees of opposite) separates slivers from ridges.
  constexpr double cancelled_gradient = 0.5;
  SliverReport report;
  auto acc = rock.getConstAccessor();
  for (const LeafRun& run : carving.leaves) {
    // The carving's changes come leaf by leaf: the values of the run's leaf are read straight,
    // a neighbour in another leaf (or a leaf pruned away) through the tree.
    const Leaf* leaf = acc.probeConstLeaf(run.origin);
    const float* values = leaf ? leaf_values(*leaf) : nullptr;
    const openvdb::CoordBBox in_leaf(run.origin, run.origin.offsetBy(Leaf::DIM - 1));
    const auto value = [&](const Coord& ijk) -> double {
      return values && in_leaf.isInside(ijk) ? values[Leaf::coordToOffset(ijk)] : acc.getValue(ijk);
    };
    for (std::uint32_t k = run.begin; k < run.end; ++k) {
      const VoxelChange& change = carving.changes[k];
      // The rock there is now at least this carving's value (other carvings only raise it): a
      // voxel it turned to air is no sliver, and needs no read.
      if (change.phi_new >= 0) continue;
      const Coord& c = change.ijk;
      const double phi = value(c);
      if (!(phi < 0 && -2 * phi < max_thickness_mm)) continue;
      const double gx = value(c.offsetBy(1, 0, 0)) - value(c.offsetBy(-1, 0, 0));
      const double gy = value(c.offsetBy(0, 1, 0)) - value(c.offsetBy(0, -1, 0));
      const double gz = value(c.offsetBy(0, 0, 1)) - value(c.offsetBy(0, 0, -1));
      const double gradient = std::sqrt(gx * gx + gy * gy + gz * gz) / (2 * frame.h);
      if (gradient >= cancelled_gradient) continue;
      report.found = true;
      report.box.extend(frame.centre(c));
      report.thickness_mm = std::min(report.thickness_mm, -2 * phi);
    }
  }
  return report;
}

}  // namespace bitsim::voxel
