// The cutter table's shape column (cutter_table.hpp).
#include "tools/cutter_table.hpp"

namespace bitsim::tools {

std::string table_shape(const core::Bit& bit, std::size_t cutter) {
  if (bit.cutters[cutter].cylindrical) return "cylinder";
  const int part = bit.cutter_part(static_cast<int>(cutter));
  const std::size_t pieces = part < 0 ? 0 : bit.parts[part].convex_pieces.size();
  if (pieces == 0) return "unsweepable";
  return "mesh, " + std::to_string(pieces) + (pieces == 1 ? " piece" : " pieces");
}

}  // namespace bitsim::tools
