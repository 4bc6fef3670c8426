#pragma once
/// @file solid_check.hpp
/// @brief What core's mesh check (closed, outward, 2-manifold edges) cannot see of a part, found
/// with exact predicates: a shell whose triangles cross, shells that overlap, a shell inside
/// another. On a contact part each makes its surface in the rock count twice.

#include <string>

#include "core/mesh/mesh.hpp"

namespace bitsim::brep {

/// How a part's shells may lie to one another.
enum class Shells {
  apart,    ///< a contact part: shells neither overlap, touch nor nest
  overlap,  ///< a cutter's table: convex shells swept as their union (docs/bits.md)
};

/// Empty for a closed outward mesh (core::check_mesh ok) whose shells are each free of
/// crossings and lie as `shells` allows; otherwise one phrase naming the defect and where, e.g.
/// "triangles cross near (1, 2, 3)", "shells 1 and 2 of 2 overlap near (4, 5, 6)" or "shell 2 of
/// 2 lies inside shell 1 near (3, 3, 3)". Shells meeting in a single vertex are refused always.
std::string solid_defect(const core::TriangleMesh& mesh, Shells shells);

}  // namespace bitsim::brep
