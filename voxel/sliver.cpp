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
  for (const VoxelChange& change : carving.changes) {
    // The rock there is now at least this carving's value (other carvings only raise it): a
    // voxel it turned to air is no sliver, and needs no read.
    if (change.phi_new >= 0) continue;
    const Coord& c = change.ijk;
    const double phi = acc.getValue(c);
    if (!(phi < 0 && -2 * phi < max_thickness_mm)) continue;
    const double gx = acc.getValue(c.offsetBy(1, 0, 0)) - acc.getValue(c.offsetBy(-1, 0, 0));
    const double gy = acc.getValue(c.offsetBy(0, 1, 0)) - acc.getValue(c.offsetBy(0, -1, 0));
    const double gz = acc.getValue(c.offsetBy(0, 0, 1)) - acc.getValue(c.offsetBy(0, 0, -1));
    const double gradient = std::sqrt(gx * gx + gy * gy + gz * gz) / (2 * frame.h);
    if (gradient >= cancelled_gradient) continue;
    report.found = true;
    report.box.extend(frame.centre(c));
    report.thickness_mm = std::min(report.thickness_mm, -2 * phi);
  }
  return report;
}

}  // namespace bitsim::voxel
