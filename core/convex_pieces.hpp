#pragma once
/// @file convex_pieces.hpp
/// @brief A cutting part as a union of convex pieces, for an engine that sweeps only convex
/// solids (the voxel engine): the part's closed shells, each checked convex. A shaped cutter
/// whose table is not convex (a ridge, a groove) is given as overlapping convex shells in one
/// mesh; their union is the table.

#include <string>
#include <vector>

#include "core/mesh.hpp"

namespace bitsim::core {

/// The connected components of a mesh (triangles joined through shared vertices), each with
/// its own vertices, in the order of their first triangle.
std::vector<TriangleMesh> connected_shells(const TriangleMesh& mesh);

/// Whether a closed outward mesh is convex: no vertex more than `tolerance_mm` in front of the
/// plane of any of its triangles. When not, `why` (if not null) gets a sentence naming the
/// vertex and how far in front of which triangle's plane it lies.
bool is_convex(const TriangleMesh& mesh, double tolerance_mm, std::string* why = nullptr);

/// The shells of `mesh` when every one is convex; otherwise none, and `why` (if not null) says
/// which shell is not, and where.
std::vector<TriangleMesh> convex_shells(const TriangleMesh& mesh, double tolerance_mm, std::string* why = nullptr);

}  // namespace bitsim::core
