#include "brep/solid_check.hpp"

#include <iterator>
#include <optional>
#include <utility>
#include <vector>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Side_of_triangle_mesh.h>
#include <CGAL/Surface_mesh.h>

#include "core/mesh/mesh_check.hpp"

namespace bitsim::brep {
namespace {

// Predicates are all this needs, and the inexact-constructions kernel decides them exactly.
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Surface = CGAL::Surface_mesh<Point>;
using Face = Surface::Face_index;
namespace PMP = CGAL::Polygon_mesh_processing;

// The search stops at the first crossing pair: one is enough to refuse the part.
struct Crossing {
  std::pair<Face, Face> faces;
};

struct ThrowFirst {
  using iterator_category = std::output_iterator_tag;
  using value_type = void;
  using difference_type = void;
  using pointer = void;
  using reference = void;
  ThrowFirst& operator*() { return *this; }
  ThrowFirst& operator++() { return *this; }
  ThrowFirst operator++(int) { return *this; }
  ThrowFirst& operator=(const std::pair<Face, Face>& faces) { throw Crossing{faces}; }
};

std::optional<std::pair<Face, Face>> first_crossing(const Surface& surface) {
  try {
    PMP::self_intersections(surface, ThrowFirst{});
  } catch (const Crossing& found) {
    return found.faces;
  }
  return std::nullopt;
}

core::Vec3 face_centre(const Surface& surface, Face face) {
  core::Vec3 sum = core::Vec3::Zero();
  for (const auto v : CGAL::vertices_around_face(surface.halfedge(face), surface)) {
    const Point& p = surface.point(v);
    sum += core::Vec3(p.x(), p.y(), p.z());
  }
  return sum / 3;
}

// `mesh` as a Surface_mesh; false at a triangle it cannot take: a vertex where shells meet in a
// point, which core's edge checks pass.
bool to_surface(const core::TriangleMesh& mesh, Surface& surface) {
  std::vector<Surface::Vertex_index> vertices;
  vertices.reserve(mesh.vertices.size());
  for (const core::Vec3& v : mesh.vertices) vertices.push_back(surface.add_vertex(Point(v.x(), v.y(), v.z())));
  for (const auto& t : mesh.triangles)
    if (surface.add_face(vertices[t[0]], vertices[t[1]], vertices[t[2]]) == Surface::null_face()) return false;
  return true;
}

std::string shell_name(std::size_t shell, std::size_t count) {
  return "shell " + std::to_string(shell + 1) + " of " + std::to_string(count);
}

}  // namespace

std::string solid_defect(const core::TriangleMesh& mesh, Shells shells) {
  Surface whole;
  if (!to_surface(mesh, whole)) return "shells meet in a single vertex (each shell must be apart)";
  auto component = whole.add_property_map<Face, std::size_t>("f:shell", 0).first;
  const std::size_t count = PMP::connected_components(whole, component);

  if (count == 1 || shells == Shells::apart) {
    const auto crossing = first_crossing(whole);
    if (!crossing) {
      if (count == 1) return {};
    } else {
      const std::size_t a = component[crossing->first], b = component[crossing->second];
      const std::string where = " near " + core::point_text(face_centre(whole, crossing->first));
      if (count == 1) return "triangles cross" + where;
      if (a == b) return shell_name(a, count) + " crosses itself" + where;
      return "shells " + std::to_string(std::min(a, b) + 1) + " and " + std::to_string(std::max(a, b) + 1) +
             " of " + std::to_string(count) + " overlap or touch" + where;
    }
  }

  std::vector<Surface> parts(count);
  {
    std::vector<Surface::Vertex_index> none(mesh.vertices.size());
    std::vector<std::vector<Surface::Vertex_index>> local(count, none);
    std::vector<std::vector<bool>> placed(count, std::vector<bool>(mesh.vertices.size(), false));
    for (const Face f : whole.faces()) {
      const std::size_t c = component[f];
      std::array<Surface::Vertex_index, 3> corners;
      std::size_t k = 0;
      for (const auto v : CGAL::vertices_around_face(whole.halfedge(f), whole)) {
        if (!placed[c][v.idx()]) {
          local[c][v.idx()] = parts[c].add_vertex(whole.point(v));
          placed[c][v.idx()] = true;
        }
        corners[k++] = local[c][v.idx()];
      }
      parts[c].add_face(corners[0], corners[1], corners[2]);
    }
  }
  if (shells == Shells::overlap) {
    for (std::size_t c = 0; c < count; ++c)
      if (const auto crossing = first_crossing(parts[c]))
        return shell_name(c, count) + " crosses itself near " + core::point_text(face_centre(parts[c], crossing->first));
    return {};
  }
  // Shells that neither cross nor touch are nested or apart as any one vertex of each is.
  for (std::size_t outer = 0; outer < count; ++outer) {
    const CGAL::Side_of_triangle_mesh<Surface, Kernel> side(parts[outer]);
    for (std::size_t inner = 0; inner < count; ++inner) {
      if (inner == outer) continue;
      const Point& p = parts[inner].point(*parts[inner].vertices().begin());
      if (side(p) != CGAL::ON_UNBOUNDED_SIDE)
        return shell_name(inner, count) + " lies inside shell " + std::to_string(outer + 1) + " near " +
               core::point_text(core::Vec3(p.x(), p.y(), p.z()));
    }
  }
  return {};
}

}  // namespace bitsim::brep
