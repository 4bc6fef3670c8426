// ExactSolid: the checks, the booleans and the rounding between them (exact_solid.hpp). The one
// translation unit with CGAL's corefinement.
#include "brep/exact_solid.hpp"

#include <string>
#include <vector>

#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/Polygon_mesh_processing/corefinement.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>

#include "brep/exact_mesh.hpp"
#include "core/error.hpp"

namespace bitsim::brep {
namespace {

namespace PMP = CGAL::Polygon_mesh_processing;

// What keeps a surface from bounding a solid, or nothing. An empty surface bounds the empty
// solid (what is left when a boolean removes everything).
std::string defect(const ExactMesh& mesh) {
  if (mesh.is_empty()) return "";
  if (!CGAL::is_closed(mesh)) return "is not closed";
  if (PMP::does_self_intersect(mesh)) return "intersects itself";
  if (!PMP::does_bound_a_volume(mesh)) return "does not bound a volume";
  if (!PMP::is_outward_oriented(mesh)) return "is inside out";
  return "";
}

// Whether every face around `v` lies in one plane and faces one way: `v` is inside a flat
// region, not on its rim.
bool inside_flat_region(const ExactMesh& mesh, ExactMesh::Vertex_index v) {
  Kernel::Vector_3 first(0, 0, 0);
  for (const auto f : CGAL::faces_around_target(mesh.halfedge(v), mesh)) {
    if (f == ExactMesh::null_face()) return false;
    const auto h = mesh.halfedge(f);
    const ExactPoint &a = mesh.point(mesh.source(h)), &b = mesh.point(mesh.target(h)),
                     &c = mesh.point(mesh.target(mesh.next(h)));
    const Kernel::Vector_3 normal = CGAL::cross_product(b - a, c - a);
    if (first == CGAL::NULL_VECTOR) {
      first = normal;
      continue;
    }
    if (CGAL::cross_product(first, normal) != CGAL::NULL_VECTOR || first * normal <= 0) return false;
  }
  return true;
}

// The same solid, exactly, without the vertices inside its flat regions: each removed, the
// polygon it leaves triangulated again in its plane. Corefinement splits both operands' faces
// where they cross; on the flat walls that a chain of windows cuts again and again, those splits
// would otherwise pile up. Left as it was when any step fails or the result is not a valid solid.
void merge_flat_regions(ExactMesh& mesh) {
  ExactMesh merged = mesh;
  std::vector<ExactMesh::Vertex_index> flat;
  for (const auto v : merged.vertices())
    if (inside_flat_region(merged, v)) flat.push_back(v);
  if (flat.empty()) return;
  for (const auto v : flat) {
    // A neighbour's removal leaves the faces around v in the same plane, but check again.
    if (merged.is_removed(v) || !inside_flat_region(merged, v)) continue;
    const auto h = CGAL::Euler::remove_center_vertex(merged.halfedge(v), merged);
    if (!PMP::triangulate_face(merged.face(h), merged)) return;
  }
  merged.collect_garbage();
  if (defect(merged).empty()) mesh = std::move(merged);
}

// Rounds the coordinates to double where that leaves a valid solid; says whether it did.
bool round_coordinates(ExactMesh& mesh) {
  ExactMesh rounded = mesh;
  for (const auto v : rounded.vertices()) {
    const ExactPoint& p = rounded.point(v);
    rounded.point(v) = ExactPoint(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
  }
  if (!defect(rounded).empty()) return false;
  mesh = std::move(rounded);
  return true;
}

enum class Boolean { difference, intersection };

// The boolean of copies of `a` and `b` (corefinement changes its inputs), checked.
ExactMesh boolean(const ExactMesh& a, const ExactMesh& b, Boolean operation, const std::string& what) {
  ExactMesh first = a, second = b, out;
  bool manifold = false;
  try {
    manifold = operation == Boolean::difference ? PMP::corefine_and_compute_difference(first, second, out)
                                                : PMP::corefine_and_compute_intersection(first, second, out);
  } catch (const std::exception& e) {
    throw core::RunError(what + ": the boolean failed: " + e.what());
  }
  if (!manifold) throw core::RunError(what + ": the boolean's result is not a 2-manifold solid");
  if (const std::string d = defect(out); !d.empty()) throw core::RunError(what + ": the boolean's result " + d);
  return out;
}

Kernel::FT exact_volume(const ExactMesh& mesh) { return mesh.is_empty() ? Kernel::FT(0) : PMP::volume(mesh); }

}  // namespace

ExactSolid solid_of(ExactMesh mesh, const std::string& what) {
  if (const std::string d = defect(mesh); !d.empty()) throw core::InputError(what + ": the surface " + d);
  auto impl = std::make_unique<ExactSolid::Impl>();
  impl->mesh = std::move(mesh);
  return ExactSolid(std::move(impl));
}

ExactSolid ExactSolid::from_mesh(const core::TriangleMesh& mesh, const std::string& what) {
  ExactMesh exact;
  std::vector<ExactMesh::Vertex_index> vertex;
  vertex.reserve(mesh.vertices.size());
  for (const core::Vec3& v : mesh.vertices) vertex.push_back(exact.add_vertex(ExactPoint(v.x(), v.y(), v.z())));
  for (const auto& t : mesh.triangles)
    if (exact.add_face(vertex.at(t[0]), vertex.at(t[1]), vertex.at(t[2])) == ExactMesh::null_face())
      throw core::InputError(what + ": the surface is not a 2-manifold");
  return solid_of(std::move(exact), what);
}

ExactSolid::ExactSolid(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
ExactSolid::ExactSolid(ExactSolid&&) noexcept = default;
ExactSolid& ExactSolid::operator=(ExactSolid&&) noexcept = default;
ExactSolid::ExactSolid(const ExactSolid& other)
    : impl_(other.impl_ ? std::make_unique<Impl>(*other.impl_) : nullptr) {}
ExactSolid::~ExactSolid() = default;

double ExactSolid::subtract(const ExactSolid& tool, const std::string& what) {
  ExactMesh out = boolean(impl_->mesh, tool.impl_->mesh, Boolean::difference, what);
  // Measured before the rounding: exact.
  const double removed = CGAL::to_double(exact_volume(impl_->mesh) - exact_volume(out));
  merge_flat_regions(out);
  impl_->kept_exact = !round_coordinates(out);
  impl_->mesh = std::move(out);
  return removed;
}

ExactSolid ExactSolid::intersection(const ExactSolid& other, const std::string& what) const {
  // A fresh solid, to be measured: its coordinates stay exact.
  auto impl = std::make_unique<Impl>();
  impl->mesh = boolean(impl_->mesh, other.impl_->mesh, Boolean::intersection, what);
  impl->kept_exact = true;
  return ExactSolid(std::move(impl));
}

double ExactSolid::volume() const { return CGAL::to_double(exact_volume(impl_->mesh)); }
std::size_t ExactSolid::face_count() const { return impl_->mesh.number_of_faces(); }
bool ExactSolid::kept_exact() const { return impl_->kept_exact; }

core::TriangleMesh ExactSolid::mesh() const {
  core::TriangleMesh out;
  const ExactMesh& m = impl_->mesh;
  std::vector<std::uint32_t> index(m.number_of_vertices() + m.number_of_removed_vertices());
  for (const auto v : m.vertices()) {
    index[v.idx()] = static_cast<std::uint32_t>(out.vertices.size());
    const ExactPoint& p = m.point(v);
    out.vertices.emplace_back(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
  }
  // Every face is a triangle: corefinement and the hulls make only those.
  for (const auto f : m.faces()) {
    std::vector<std::uint32_t> corners;
    for (const auto v : CGAL::vertices_around_face(m.halfedge(f), m)) corners.push_back(index[v.idx()]);
    if (corners.size() != 3)
      throw core::RunError("exact solid: a face with " + std::to_string(corners.size()) + " corners");
    out.triangles.push_back({corners[0], corners[1], corners[2]});
  }
  return out;
}

}  // namespace bitsim::brep
