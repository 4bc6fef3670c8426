#include "brep/swept_hull.hpp"

#include <array>
#include <map>

#include <CGAL/convex_hull_3.h>

#include "brep/exact_mesh.hpp"
#include "brep/face_labels.hpp"
#include "core/error.hpp"

namespace bitsim::brep {
namespace {

using Key = std::array<double, 3>;

Key key(const core::Vec3& v) { return {v.x(), v.y(), v.z()}; }

// Distance from `p` to the triangle's plane, or infinity for a flat triangle.
double plane_distance(const core::Vec3& p, const core::Vec3& a, const core::Vec3& b, const core::Vec3& c) {
  const core::Vec3 n = (b - a).cross(c - a);
  return n.norm() > 0 ? std::abs((p - a).dot(n)) / n.norm() : 1e300;
}

}  // namespace

ExactSolid hull_at_poses(const core::TriangleMesh& part, const std::vector<core::CutterRegion>& regions,
                         const std::vector<core::Pose>& poses, int front_base, const std::string& what) {
  // Which pose each point of the hull is the part's vertex at: the first, the last or another.
  enum Origin { first = 1, last = 2 };
  std::map<Key, int> origin;
  std::vector<ExactPoint> points;
  points.reserve(part.vertices.size() * poses.size());
  for (std::size_t i = 0; i < poses.size(); ++i)
    for (const core::Vec3& v : part.vertices) {
      const core::Vec3 w = poses[i].apply(v);
      points.emplace_back(w.x(), w.y(), w.z());
      origin[key(w)] |= (i == 0 ? first : 0) | (i + 1 == poses.size() ? last : 0);
    }
  ExactMesh hull;
  if (points.size() >= 4) CGAL::convex_hull_3(points.begin(), points.end(), hull);
  // Points all in one plane give a flat hull (a polygon): no solid.
  if (hull.number_of_faces() < 4 || !CGAL::is_closed(hull))
    throw core::InputError(what + ": the part is flat, it sweeps no volume");
  // A face whose corners are all the part's at the last pose is a face of the part there, its
  // front (labelled with the region of the part's face it lies in); all at the first, its back;
  // the rest is the sweep's side.
  const core::TriangleMesh at_last = core::transformed(part, poses.back());
  FaceLabels labels = face_labels(hull);
  for (const auto f : hull.faces()) {
    int all = first | last;
    core::Vec3 centre = core::Vec3::Zero();
    for (const auto v : CGAL::vertices_around_face(hull.halfedge(f), hull)) {
      const ExactPoint& p = hull.point(v);
      const core::Vec3 w(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
      const auto found = origin.find(key(w));
      all &= found == origin.end() ? 0 : found->second;
      centre += w / 3;
    }
    labels[f] = face_label::sweep_wall;
    if (all == first) labels[f] = face_label::sweep_back;
    if (all != last) continue;
    std::size_t nearest = 0;
    double least = 1e300;
    for (std::size_t t = 0; t < at_last.triangles.size(); ++t) {
      const auto& c = at_last.triangles[t];
      const double d = plane_distance(centre, at_last.vertices[c[0]], at_last.vertices[c[1]], at_last.vertices[c[2]]);
      if (d < least) {
        least = d;
        nearest = t;
      }
    }
    labels[f] = face_label::front(regions.empty() ? core::CutterRegion::face : regions[nearest], front_base);
  }
  return solid_of(std::move(hull), what);
}

}  // namespace bitsim::brep
