// The cutter table (cutter_table.hpp).
#include "tools/cutter_table.hpp"

#include <cmath>

#include "core/base/units.hpp"

namespace bitsim::tools {
namespace {

// Rounding residue such as -1e-17 would print as "-0.0".
double tidy(double v) { return std::abs(v) < 5e-7 ? 0.0 : v; }

std::string table_shape(const core::Bit& bit, std::size_t cutter) {
  if (bit.cutters[cutter].cylindrical) return "cylinder";
  const int part = bit.cutter_part(static_cast<int>(cutter));
  const std::size_t pieces = part < 0 ? 0 : bit.parts[part].convex_pieces.size();
  if (pieces == 0) return "unsweepable";
  return "mesh, " + std::to_string(pieces) + (pieces == 1 ? " piece" : " pieces");
}

}  // namespace

std::vector<CutterRow> cutter_table(const core::Bit& bit) {
  std::vector<CutterRow> rows;
  for (std::size_t i = 0; i < bit.cutters.size(); ++i) {
    const core::Cutter& c = bit.cutters[i];
    rows.push_back({c.id, c.blade, c.row, c.radius_mm, c.height_mm, tidy(c.profile_angle_rad / core::deg),
                    tidy(c.design.back_rake_rad / core::deg), tidy(c.design.side_rake_rad / core::deg),
                    c.design.diameter_mm, c.design.exposure_mm, c.reach_min_mm, c.reach_max_mm, table_shape(bit, i)});
  }
  return rows;
}

}  // namespace bitsim::tools
