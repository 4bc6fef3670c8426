#include "brep/swept_hull.hpp"

#include <CGAL/convex_hull_3.h>

#include "brep/exact_mesh.hpp"
#include "brep/face_labels.hpp"
#include "core/error.hpp"

namespace bitsim::brep {

ExactSolid hull_at_poses(const core::TriangleMesh& part, const std::vector<core::Pose>& poses,
                         const std::string& what) {
  std::vector<ExactPoint> points;
  points.reserve(part.vertices.size() * poses.size());
  for (const core::Pose& pose : poses)
    for (const core::Vec3& v : part.vertices) {
      const core::Vec3 w = pose.apply(v);
      points.emplace_back(w.x(), w.y(), w.z());
    }
  ExactMesh hull;
  if (points.size() >= 4) CGAL::convex_hull_3(points.begin(), points.end(), hull);
  // Points all in one plane give a flat hull (a polygon): no solid.
  if (hull.number_of_faces() < 4 || !CGAL::is_closed(hull))
    throw core::InputError(what + ": the part is flat, it sweeps no volume");
  // No face of a hull is told to be the part's front: all of it is the sweep's side.
  FaceLabels labels = face_labels(hull);
  for (const auto f : hull.faces()) labels[f] = face_label::sweep_wall;
  return solid_of(std::move(hull), what);
}

}  // namespace bitsim::brep
