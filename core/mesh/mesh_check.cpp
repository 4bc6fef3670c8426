#include "core/mesh/mesh_check.hpp"

#include <algorithm>
#include <cmath>
#include <locale>
#include <optional>
#include <sstream>
#include <unordered_map>

#include "core/base/error.hpp"

namespace bitsim::core {
namespace {

// How the triangles around one undirected edge use it.
struct EdgeUse {
  std::uint32_t triangles = 0;    // triangles having the edge
  std::uint32_t low_to_high = 0;  // of which run from its smaller to its larger vertex index
  std::size_t first_triangle = 0;
};

std::uint64_t edge_key(std::uint32_t a, std::uint32_t b) {
  return (static_cast<std::uint64_t>(std::min(a, b)) << 32) | std::max(a, b);
}

// The first location found of one defect kind, with the number found.
struct Tally {
  std::size_t count = 0;
  std::optional<Vec3> example;

  void add(const Vec3& where) {
    if (count++ == 0) example = where;
  }
};

std::string count_text(std::size_t count, const char* singular, const char* plural) {
  return std::to_string(count) + " " + (count == 1 ? singular : plural);
}

}  // namespace

bool MeshReport::ok() const {
  return non_finite_vertices == 0 && bad_indices == 0 && degenerate_triangles == 0 && boundary_edges == 0 &&
         non_manifold_edges == 0 && misoriented_edges == 0 && !inside_out && volume_mm3 > 0;
}

// Examples are stored in the order of the counts in MeshReport, one per non-zero count (and one
// for inside_out), so they are consumed in that order here.
std::string MeshReport::describe() const {
  std::vector<std::string> items;
  std::size_t next_example = 0;
  // A non-finite vertex is shown as it is, since which coordinate is broken helps; any other
  // example is shown only when it is a real place.
  auto located = [&](std::string item, const char* preposition) {
    if (next_example < examples.size()) {
      const Vec3& p = examples[next_example++];
      if (p.allFinite() || (non_finite_vertices > 0 && next_example == 1))
        item += std::string(" ") + preposition + " " + point_text(p);
    }
    items.push_back(item);
  };
  if (non_finite_vertices > 0)
    located(count_text(non_finite_vertices, "non-finite vertex", "non-finite vertices"), "at");
  if (bad_indices > 0)
    located(count_text(bad_indices, "vertex index", "vertex indices") + " out of range", "near");
  if (degenerate_triangles > 0)
    located(count_text(degenerate_triangles, "degenerate triangle", "degenerate triangles"), "near");
  if (boundary_edges > 0)
    located("not closed: " + count_text(boundary_edges, "boundary edge", "boundary edges"), "near");
  if (non_manifold_edges > 0)
    located(count_text(non_manifold_edges, "non-manifold edge", "non-manifold edges") +
                " (shared by more than 2 triangles)", "near");
  if (misoriented_edges > 0)
    located(count_text(misoriented_edges, "misoriented edge", "misoriented edges") +
                " (neighbouring triangles disagree on orientation)", "near");
  std::ostringstream volume;
  volume.imbue(std::locale::classic());
  volume << volume_mm3;
  if (inside_out) items.push_back("inside out (signed volume " + volume.str() + " mm^3)");
  if (items.empty() && !(volume_mm3 > 0)) items.push_back("encloses no volume (signed volume " + volume.str() + " mm^3)");
  if (items.empty()) return "closed and outward (volume " + volume.str() + " mm^3)";
  std::string line = items.front();
  for (std::size_t i = 1; i < items.size(); ++i) line += "; " + items[i];
  return line;
}

std::string point_text(const Vec3& p) {
  std::ostringstream out;
  out.imbue(std::locale::classic());
  out << '(' << p.x() << ", " << p.y() << ", " << p.z() << ')';
  return out.str();
}

MeshReport check_mesh(const TriangleMesh& mesh, const MeshCheckOptions& options) {
  const std::size_t vertex_count = mesh.vertices.size();
  Tally non_finite, bad_index, degenerate, boundary, non_manifold, misoriented;

  for (const Vec3& v : mesh.vertices)
    if (!v.allFinite()) non_finite.add(v);

  // Triangles with an index outside the vertex array or a repeated corner have no meaningful
  // edges; they are counted and left out of the edge analysis.
  std::vector<char> has_edges(mesh.triangles.size(), 0);
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto& tri = mesh.triangles[t];
    Vec3 valid_sum = Vec3::Zero();
    int valid = 0;
    for (std::uint32_t corner : tri) {
      if (corner < vertex_count) {
        valid_sum += mesh.vertices[corner];
        ++valid;
      }
    }
    if (valid < 3) {
      for (int k = valid; k < 3; ++k)
        bad_index.add(valid > 0 ? Vec3(valid_sum / valid) : Vec3::Constant(std::nan("")));
      continue;
    }
    const bool repeated = tri[0] == tri[1] || tri[1] == tri[2] || tri[0] == tri[2];
    if (repeated || triangle_normal(mesh, t).norm() / 2.0 < options.degenerate_area_mm2)
      degenerate.add(valid_sum / 3.0);
    has_edges[t] = !repeated;
  }

  std::unordered_map<std::uint64_t, EdgeUse> edges;
  edges.reserve(3 * mesh.triangles.size() / 2 + 1);
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    if (!has_edges[t]) continue;
    const auto& tri = mesh.triangles[t];
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t a = tri[k], b = tri[(k + 1) % 3];
      EdgeUse& use = edges[edge_key(a, b)];
      if (use.triangles++ == 0) use.first_triangle = t;
      use.low_to_high += a < b ? 1 : 0;
    }
  }
  // Classified from each edge's first triangle, in triangle order, so that the example of each
  // kind is the same whatever order the hash map holds its edges in.
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    if (!has_edges[t]) continue;
    const auto& tri = mesh.triangles[t];
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t a = tri[k], b = tri[(k + 1) % 3];
      const EdgeUse& use = edges.at(edge_key(a, b));
      if (use.first_triangle != t) continue;
      const Vec3 midpoint = (mesh.vertices[a] + mesh.vertices[b]) / 2.0;
      if (use.triangles == 1)
        boundary.add(midpoint);
      else if (use.triangles > 2)
        non_manifold.add(midpoint);
      else if (use.low_to_high != 1)
        misoriented.add(midpoint);
    }
  }

  MeshReport report;
  report.non_finite_vertices = non_finite.count;
  report.bad_indices = bad_index.count;
  report.degenerate_triangles = degenerate.count;
  report.boundary_edges = boundary.count;
  report.non_manifold_edges = non_manifold.count;
  report.misoriented_edges = misoriented.count;
  if (bad_index.count == 0) {
    report.volume_mm3 = signed_volume(mesh);
  } else {
    TriangleMesh indexable;
    indexable.vertices = mesh.vertices;
    for (const auto& tri : mesh.triangles)
      if (std::all_of(tri.begin(), tri.end(), [&](std::uint32_t c) { return c < vertex_count; }))
        indexable.triangles.push_back(tri);
    report.volume_mm3 = signed_volume(indexable);
  }
  const bool closed_and_consistent = non_finite.count == 0 && bad_index.count == 0 && boundary.count == 0 &&
                                     non_manifold.count == 0 && misoriented.count == 0;
  report.inside_out = closed_and_consistent && !mesh.triangles.empty() && report.volume_mm3 < 0;
  for (const Tally* tally : {&non_finite, &bad_index, &degenerate, &boundary, &non_manifold, &misoriented})
    if (tally->example) report.examples.push_back(*tally->example);
  if (report.inside_out) report.examples.push_back(volume_centroid(mesh));
  return report;
}

void require_closed_outward(const TriangleMesh& mesh, const std::string& what, const MeshCheckOptions& options) {
  const MeshReport report = check_mesh(mesh, options);
  if (!report.ok()) throw InputError(what + ": " + report.describe());
}

}  // namespace bitsim::core
