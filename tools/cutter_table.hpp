#pragma once
/// @file cutter_table.hpp
/// @brief What the cutter table of `bitsim bit` (and the Python module's bitsim.bit) says about a
/// cutter beyond its design.

#include <cstddef>
#include <string>

#include "core/bit/bit.hpp"

namespace bitsim::tools {

/// How the voxel engine takes cutter `cutter` (index into Bit::cutters)'s diamond table:
/// "cylinder" (the analytic chamfered cylinder), "mesh, N pieces" (the convex pieces of its
/// mesh) or "unsweepable" (the engine refuses the bit, saying why).
std::string table_shape(const core::Bit& bit, std::size_t cutter);

}  // namespace bitsim::tools
