#pragma once
/// @file convex_pieces.hpp
/// @brief A cutting part as a union of convex pieces, for an engine that sweeps only convex
/// solids (the voxel engine): the part's closed shells, each checked convex. A shaped cutter
/// whose table is not convex (a ridge, a groove) is given as overlapping convex shells in one
/// mesh; their union is the table.

#include <optional>
#include <string>
#include <vector>

#include "core/mesh.hpp"

namespace bitsim::core {

/// A shell counts as convex when no vertex lies farther than this in front of one of its
/// triangles' planes: far below any voxel, above float32 (binary STL) rounding.
inline constexpr double convexity_tolerance_mm = 0.005;

/// The connected components of a mesh (triangles joined through shared vertices), each with
/// its own vertices, in the order of their first triangle.
std::vector<TriangleMesh> connected_shells(const TriangleMesh& mesh);

/// Whether a closed outward mesh is convex: no vertex more than `tolerance_mm` in front of the
/// plane of any of its triangles. When not, `why` (if not null) gets a sentence naming the
/// vertex and how far in front of which triangle's plane it lies.
bool is_convex(const TriangleMesh& mesh, double tolerance_mm, std::string* why = nullptr);

/// The shells of `mesh` when every one is convex and no two abut (below); otherwise none, and
/// `why` (if not null) says which shell is not convex, or which two abut, and where.
std::vector<TriangleMesh> convex_shells(const TriangleMesh& mesh, double tolerance_mm, std::string* why = nullptr);

/// Two convex pieces that meet face to face, neither reaching into the other.
struct AbuttingPieces {
  std::size_t first = 0, second = 0;  ///< indices into the pieces
  Vec3 where = Vec3::Zero();          ///< a point of the face they share
};

/// Whether two of `pieces` (closed, outward, convex) abut: a point of a face of one lies on a
/// face of another (within `tolerance_mm`), with the other just beyond it. An engine that takes
/// a union of pieces as the least of their distances (the voxel engine) is right inside the
/// union only where one piece holds all the solid around a point, so pieces must overlap, not
/// abut. Checked at each triangle's centroid and halfway from it to each corner.
std::optional<AbuttingPieces> abutting_pieces(const std::vector<TriangleMesh>& pieces, double tolerance_mm);

/// A sentence naming two abutting pieces and where, for an error message.
std::string describe(const AbuttingPieces& abutting);

}  // namespace bitsim::core
