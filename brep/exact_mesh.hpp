#pragma once
/// @file exact_mesh.hpp
/// @brief Internal to bitsim::brep: the CGAL types behind ExactSolid, for the few translation
/// units that build or read exact meshes.

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Bbox_3.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/Surface_mesh.h>

#include "brep/exact_solid.hpp"

namespace bitsim::brep {

using Kernel = CGAL::Exact_predicates_exact_constructions_kernel;
using ExactPoint = Kernel::Point_3;
using ExactMesh = CGAL::Surface_mesh<ExactPoint>;

using FaceLabels = ExactMesh::Property_map<ExactMesh::Face_index, int>;

struct ExactSolid::Impl {
  ExactMesh mesh;
  bool kept_exact = false;
};

/// The box of a face's corners (their intervals, which hold the exact points).
inline CGAL::Bbox_3 face_box(const ExactMesh& mesh, ExactMesh::Face_index f) {
  CGAL::Bbox_3 b;
  for (const auto v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) b += mesh.point(v).bbox();
  return b;
}

/// The labels of `mesh`'s faces (brep/face_labels.hpp), added (all 0) when it has none.
FaceLabels face_labels(ExactMesh& mesh);

/// An ExactSolid of `mesh` (labels added if missing), after the checks of
/// ExactSolid::from_mesh (exact_solid.cpp).
ExactSolid solid_of(ExactMesh mesh, const std::string& what);

}  // namespace bitsim::brep
