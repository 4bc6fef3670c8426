// IndexedSolid: the boxes of a solid's faces, for telling whether another surface meets it, and
// a point-location tree for telling on which side it lies when not (indexed_solid.hpp).
#include "brep/indexed_solid.hpp"

#include <array>
#include <utility>
#include <vector>

#include <CGAL/box_intersection_d.h>
#include <CGAL/Side_of_triangle_mesh.h>

#include "brep/exact_mesh.hpp"

namespace bitsim::brep {

using Face = ExactMesh::Face_index;
using FaceBox = CGAL::Box_intersection_d::Box_with_info_d<double, 3, Face>;

struct IndexedSolid::Index {
  std::vector<FaceBox> faces;
  CGAL::Bbox_3 box;
  // Builds its AABB tree at the first query (CGAL's Side_of_triangle_mesh): not at all in a
  // window where every part's surface meets the rock's or its box keeps clear of it.
  CGAL::Side_of_triangle_mesh<ExactMesh, Kernel> side;
  explicit Index(const ExactMesh& mesh) : side(mesh) {}
};

namespace {

Kernel::Triangle_3 triangle(const ExactMesh& mesh, Face f) {
  const auto h = mesh.halfedge(f);
  return {mesh.point(mesh.source(h)), mesh.point(mesh.target(h)), mesh.point(mesh.target(mesh.next(h)))};
}

using Approximate = CGAL::Simple_cartesian<CGAL::Interval_nt<false>>::Point_3;

std::array<Approximate, 3> approximate_corners(const ExactMesh& mesh, Face f) {
  const auto h = mesh.halfedge(f);
  return {CGAL::approx(mesh.point(mesh.source(h))), CGAL::approx(mesh.point(mesh.target(h))),
          CGAL::approx(mesh.point(mesh.target(mesh.next(h))))};
}

// Whether the corners of `b` lie, surely, strictly on one side of the plane of `a`, told from
// the intervals that hold the exact points. Where it cannot tell (a corner near the plane, or a
// sliver whose plane the intervals leave loose) the exact test decides. (On the default case's
// flagged region a blade's faces and the rock's made up to 800,000 pairs a step; the exact test
// went to exact arithmetic on the 1 in 60 whose rock face was a sliver with exact corners, and
// that was nine tenths of the run.)
bool surely_on_one_side(const std::array<Approximate, 3>& a, const std::array<Approximate, 3>& b) {
  CGAL::Sign first = CGAL::ZERO;
  for (const Approximate& q : b) {
    const auto side = CGAL::orientation(a[0], a[1], a[2], q);
    if (!CGAL::is_certain(side) || side == CGAL::ZERO) return false;
    if (first == CGAL::ZERO) first = side;
    if (side != first) return false;
  }
  return true;
}

bool contains(const CGAL::Bbox_3& outer, const CGAL::Bbox_3& inner) {
  return outer.xmin() <= inner.xmin() && outer.ymin() <= inner.ymin() && outer.zmin() <= inner.zmin() &&
         inner.xmax() <= outer.xmax() && inner.ymax() <= outer.ymax() && inner.zmax() <= outer.zmax();
}

ExactSolid nothing() {
  auto impl = std::make_unique<ExactSolid::Impl>();
  face_labels(impl->mesh);
  return ExactSolid(std::move(impl));
}

}  // namespace

IndexedSolid::IndexedSolid(ExactSolid solid) : solid_(std::move(solid)) {
  const ExactMesh& mesh = solid_.impl().mesh;
  if (mesh.is_empty()) return;
  index_ = std::make_unique<Index>(mesh);
  for (const Face f : mesh.faces()) {
    index_->faces.emplace_back(face_box(mesh, f), f);
    index_->box += index_->faces.back().bbox();
  }
}
IndexedSolid::IndexedSolid(IndexedSolid&&) noexcept = default;
IndexedSolid& IndexedSolid::operator=(IndexedSolid&&) noexcept = default;
IndexedSolid::~IndexedSolid() = default;

IndexedSolid::Relation IndexedSolid::relation(const ExactSolid& part) const {
  const ExactMesh& mesh = solid_.impl().mesh;
  const ExactMesh& other = part.impl().mesh;
  if (!index_ || other.is_empty()) return Relation::apart;
  std::vector<FaceBox> part_faces;
  CGAL::Bbox_3 part_box;
  for (const Face f : other.faces()) {
    part_faces.emplace_back(face_box(other, f), f);
    part_box += part_faces.back().bbox();
  }
  if (!CGAL::do_overlap(part_box, index_->box)) return Relation::apart;
  // The faces near the part, then the pairs whose boxes meet, each asked exactly (the boxes hold
  // the exact points: a pair whose boxes miss does not meet).
  std::vector<FaceBox> near;
  for (const FaceBox& b : index_->faces)
    if (CGAL::do_overlap(b.bbox(), part_box)) near.push_back(b);
  // The first pair that meets ends the search (CGAL's box intersection has no other way out).
  struct Met {};
  try {
    CGAL::box_intersection_d(part_faces.begin(), part_faces.end(), near.begin(), near.end(),
                             [&](const FaceBox& a, const FaceBox& b) {
                               const auto p = approximate_corners(other, a.info());
                               const auto q = approximate_corners(mesh, b.info());
                               if (surely_on_one_side(p, q) || surely_on_one_side(q, p)) return;
                               if (CGAL::do_intersect(triangle(other, a.info()), triangle(mesh, b.info()))) throw Met{};
                             });
  } catch (const Met&) {
    return Relation::crossing;
  }
  // The surfaces do not meet: each solid lies wholly inside the other or outside it.
  if (index_->side(other.point(*other.vertices_begin())) == CGAL::ON_BOUNDED_SIDE) return Relation::inside;
  if (contains(part_box, index_->box)) return Relation::crossing;
  return Relation::apart;
}

ExactSolid IndexedSolid::intersection(const ExactSolid& part, const std::string& what) const {
  switch (relation(part)) {
    case Relation::apart:
      return nothing();
    case Relation::inside:
      return part;
    case Relation::crossing:
      break;
  }
  return solid_.intersection(part, what);
}

}  // namespace bitsim::brep
