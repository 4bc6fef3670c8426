#pragma once
/// @file mesh_check.hpp
/// @brief Validation of part and rock meshes where they enter: every defect an engine would
/// trip over later (open edges, inconsistent orientation, inside-out, degenerate or non-finite
/// triangles), found here and reported by name.

#include <string>
#include <vector>

#include "core/mesh/mesh.hpp"

namespace bitsim::core {

/// What is wrong with a mesh; all counts 0 and `ok()` for a closed outward 2-manifold.
struct MeshReport {
  std::size_t non_finite_vertices = 0;   ///< NaN or infinite coordinates
  std::size_t bad_indices = 0;           ///< triangle corners outside the vertex array
  std::size_t degenerate_triangles = 0;  ///< zero area (repeated corner or collinear)
  std::size_t boundary_edges = 0;        ///< edges used by one triangle only (not closed)
  std::size_t non_manifold_edges = 0;    ///< edges used by more than two triangles
  std::size_t misoriented_edges = 0;     ///< edges traversed the same way by both triangles
  bool inside_out = false;               ///< closed and consistent but negative volume
  double volume_mm3 = 0;                 ///< signed volume
  std::vector<Vec3> examples;            ///< a location (mm) of the first defect of each kind found

  bool ok() const;
  /// One line listing every defect, e.g. "not closed: 12 boundary edges near (1, 2, 3)".
  std::string describe() const;
};

/// Options for check_mesh.
struct MeshCheckOptions {
  double degenerate_area_mm2 = 1e-12;  ///< triangles with less area count as degenerate
};

MeshReport check_mesh(const TriangleMesh& mesh, const MeshCheckOptions& options = {});

/// A place as the checks name it: "(x, y, z)" in mm, in the C locale.
std::string point_text(const Vec3& p);

/// Throws InputError "<what>: <defects>" unless the mesh is a closed, consistently and
/// outward oriented surface without degenerate or non-finite triangles. `what` names the
/// file and part, e.g. "bits/my.stl: part 'gauge_1'".
void require_closed_outward(const TriangleMesh& mesh, const std::string& what,
                            const MeshCheckOptions& options = {});

}  // namespace bitsim::core
