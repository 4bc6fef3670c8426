#include "core/convex_pieces.hpp"

#include <array>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>

namespace bitsim::core {
namespace {

std::string point_text(const Vec3& p) {
  char text[96];
  std::snprintf(text, sizeof text, "(%.3f, %.3f, %.3f)", p.x(), p.y(), p.z());
  return text;
}

// A convex piece as the half-spaces of its triangles' planes: its height above the highest
// plane is its signed distance where that is a face's, a lower bound of it elsewhere; <= 0 inside.
struct HalfSpaces {
  std::vector<Vec3> normals;
  std::vector<double> offsets;
  explicit HalfSpaces(const TriangleMesh& piece) {
    for (const auto& t : piece.triangles) {
      const Vec3& a = piece.vertices[t[0]];
      const Vec3 normal = (piece.vertices[t[1]] - a).cross(piece.vertices[t[2]] - a);
      if (normal.norm() == 0) continue;
      normals.push_back(normal.normalized());
      offsets.push_back(normals.back().dot(a));
    }
  }
  double height(const Vec3& p) const {
    double h = -1e300;
    for (std::size_t k = 0; k < normals.size(); ++k) h = std::max(h, normals[k].dot(p) - offsets[k]);
    return h;
  }
};

}  // namespace

std::vector<TriangleMesh> connected_shells(const TriangleMesh& mesh) {
  // Union-find over vertices, joined by each triangle's corners.
  std::vector<std::uint32_t> root(mesh.vertices.size());
  std::iota(root.begin(), root.end(), 0u);
  const auto find = [&](std::uint32_t v) {
    while (root[v] != v) v = root[v] = root[root[v]];
    return v;
  };
  for (const auto& t : mesh.triangles)
    for (int k = 1; k < 3; ++k) root[find(t[k])] = find(t[0]);
  std::vector<int> shell_of_root(mesh.vertices.size(), -1);
  std::vector<TriangleMesh> shells;
  std::vector<std::uint32_t> new_index(mesh.vertices.size(), 0);  // a vertex's index in its shell
  std::vector<bool> placed(mesh.vertices.size(), false);
  for (const auto& t : mesh.triangles) {
    const std::uint32_t r = find(t[0]);
    if (shell_of_root[r] < 0) {
      shell_of_root[r] = static_cast<int>(shells.size());
      shells.emplace_back();
    }
    TriangleMesh& shell = shells[shell_of_root[r]];
    std::array<std::uint32_t, 3> corners{};
    for (int k = 0; k < 3; ++k) {
      if (!placed[t[k]]) {
        placed[t[k]] = true;
        new_index[t[k]] = static_cast<std::uint32_t>(shell.vertices.size());
        shell.vertices.push_back(mesh.vertices[t[k]]);
      }
      corners[k] = new_index[t[k]];
    }
    shell.triangles.push_back(corners);
  }
  return shells;
}

bool is_convex(const TriangleMesh& mesh, double tolerance_mm, std::string* why) {
  for (const auto& t : mesh.triangles) {
    const Vec3& a = mesh.vertices[t[0]];
    const Vec3 normal = (mesh.vertices[t[1]] - a).cross(mesh.vertices[t[2]] - a);
    if (normal.norm() == 0) continue;  // degenerate: refused where meshes enter (mesh_check.hpp)
    const Vec3 n = normal.normalized();
    for (const Vec3& v : mesh.vertices) {
      const double height = n.dot(v - a);
      if (height <= tolerance_mm) continue;
      if (why) {
        char amount[32];
        std::snprintf(amount, sizeof amount, "%.4g", height);
        *why = "vertex " + point_text(v) + " lies " + amount + " mm in front of the plane of the triangle at " +
               point_text((a + mesh.vertices[t[1]] + mesh.vertices[t[2]]) / 3);
      }
      return false;
    }
  }
  return true;
}

std::vector<TriangleMesh> convex_shells(const TriangleMesh& mesh, double tolerance_mm, std::string* why) {
  std::vector<TriangleMesh> shells = connected_shells(mesh);
  for (std::size_t i = 0; i < shells.size(); ++i) {
    std::string where;
    if (is_convex(shells[i], tolerance_mm, &where)) continue;
    if (why)
      *why = shells.size() == 1 ? "the mesh is not convex: " + where
                                : "shell " + std::to_string(i + 1) + " of " + std::to_string(shells.size()) +
                                      " is not convex: " + where;
    return {};
  }
  if (const auto abutting = abutting_pieces(shells, tolerance_mm)) {
    if (why) *why = describe(*abutting);
    return {};
  }
  return shells;
}

std::optional<AbuttingPieces> abutting_pieces(const std::vector<TriangleMesh>& pieces, double tolerance_mm) {
  if (pieces.size() < 2) return std::nullopt;
  std::vector<HalfSpaces> solids;
  for (const TriangleMesh& piece : pieces) solids.emplace_back(piece);
  // A point on a face of piece i abuts piece j when it lies on j's surface and a step of twice
  // the tolerance out of i's face is inside j.
  const double step = 2 * tolerance_mm;
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    const TriangleMesh& piece = pieces[i];
    for (const auto& t : piece.triangles) {
      const Vec3 corner[3] = {piece.vertices[t[0]], piece.vertices[t[1]], piece.vertices[t[2]]};
      const Vec3 normal = (corner[1] - corner[0]).cross(corner[2] - corner[0]);
      if (normal.norm() == 0) continue;
      const Vec3 out = step * normal.normalized();
      const Vec3 centroid = (corner[0] + corner[1] + corner[2]) / 3;
      const Vec3 samples[4] = {centroid, 0.5 * (centroid + corner[0]), 0.5 * (centroid + corner[1]),
                               0.5 * (centroid + corner[2])};
      for (std::size_t j = 0; j < pieces.size(); ++j) {
        if (j == i) continue;
        for (const Vec3& p : samples)
          if (std::abs(solids[j].height(p)) <= tolerance_mm && solids[j].height(p + out) < -0.5 * step)
            return AbuttingPieces{std::min(i, j), std::max(i, j), p};
      }
    }
  }
  return std::nullopt;
}

std::string describe(const AbuttingPieces& abutting) {
  return "shells " + std::to_string(abutting.first + 1) + " and " + std::to_string(abutting.second + 1) +
         " abut (a face of one lies on a face of the other, near " + point_text(abutting.where) +
         ") rather than overlap: convex pieces must reach into each other";
}

}  // namespace bitsim::core
