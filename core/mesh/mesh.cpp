#include "core/mesh/mesh.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <tuple>

namespace bitsim::core {

Vec3 triangle_normal(const TriangleMesh& mesh, std::size_t t) {
  const auto& tri = mesh.triangles[t];
  const Vec3& a = mesh.vertices[tri[0]];
  return (mesh.vertices[tri[1]] - a).cross(mesh.vertices[tri[2]] - a);
}

double signed_volume(const TriangleMesh& mesh) {
  // Sum of signed tetrahedra against the first vertex rather than the origin: the same value
  // with less cancellation for meshes far from the origin.
  if (mesh.vertices.empty()) return 0.0;
  const Vec3 o = mesh.vertices.front();
  double six_v = 0.0;
  for (const auto& tri : mesh.triangles) {
    const Vec3 a = mesh.vertices[tri[0]] - o;
    const Vec3 b = mesh.vertices[tri[1]] - o;
    const Vec3 c = mesh.vertices[tri[2]] - o;
    six_v += a.dot(b.cross(c));
  }
  return six_v / 6.0;
}

double surface_area(const TriangleMesh& mesh) {
  double twice = 0.0;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) twice += triangle_normal(mesh, t).norm();
  return twice / 2.0;
}

namespace {

// The point of triangle (a, b, c) nearest p, by the Voronoi regions of its corners, edges and
// face (C. Ericson, Real-Time Collision Detection, 2005, section 5.1.5).
Vec3 nearest_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + d1 / (d1 - d3) * ab;
  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + d2 / (d2 - d6) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0) return b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b);
  const double denominator = va + vb + vc;
  if (!(denominator > 0)) return a;  // a degenerate triangle: its corner will do
  return a + ab * (vb / denominator) + ac * (vc / denominator);
}

}  // namespace

Vec3 nearest_surface_point(const TriangleMesh& mesh, const Vec3& point) {
  Vec3 best = Vec3::Constant(std::numeric_limits<double>::infinity());
  double best_distance = std::numeric_limits<double>::infinity();
  for (const auto& t : mesh.triangles) {
    const Vec3 q = nearest_on_triangle(point, mesh.vertices[t[0]], mesh.vertices[t[1]], mesh.vertices[t[2]]);
    const double d = (q - point).squaredNorm();
    if (d < best_distance) {
      best_distance = d;
      best = q;
    }
  }
  return best;
}

Vec3 volume_centroid(const TriangleMesh& mesh) {
  if (mesh.vertices.empty()) return Vec3::Zero();
  const Vec3 o = mesh.vertices.front();
  double six_v = 0.0;
  Vec3 moment = Vec3::Zero();
  for (const auto& tri : mesh.triangles) {
    const Vec3 a = mesh.vertices[tri[0]] - o;
    const Vec3 b = mesh.vertices[tri[1]] - o;
    const Vec3 c = mesh.vertices[tri[2]] - o;
    const double w = a.dot(b.cross(c));
    six_v += w;
    moment += w * (a + b + c) / 4.0;
  }
  if (six_v == 0.0) return o;
  return o + moment / six_v;
}

Box bounding_box(const TriangleMesh& mesh) {
  Box box;
  for (const Vec3& v : mesh.vertices) box.extend(v);
  return box;
}

TriangleMesh box_mesh(const Vec3& min, const Vec3& max) {
  TriangleMesh mesh;
  for (int i = 0; i < 8; ++i)  // vertex i has x from bit 0, y from bit 1, z from bit 2
    mesh.vertices.emplace_back(i & 1 ? max.x() : min.x(), i & 2 ? max.y() : min.y(), i & 4 ? max.z() : min.z());
  mesh.triangles = {{0, 2, 1}, {1, 2, 3}, {4, 5, 7}, {4, 7, 6}, {0, 1, 5}, {0, 5, 4},
                    {2, 6, 7}, {2, 7, 3}, {0, 4, 6}, {0, 6, 2}, {1, 3, 7}, {1, 7, 5}};
  return mesh;
}

TriangleMesh gridded_box_mesh(const Vec3& min, const Vec3& max, double cell_mm) {
  std::array<int, 3> cells{};
  for (int a = 0; a < 3; ++a) cells[a] = std::max(1, static_cast<int>(std::ceil((max[a] - min[a]) / cell_mm)));
  TriangleMesh mesh;
  // A grid point by its integer coordinates (0 .. cells[a] along axis a), each made once: the
  // faces meet along the box's edges in the same vertices.
  std::map<std::array<int, 3>, std::uint32_t> index;
  const auto vertex = [&](const std::array<int, 3>& at) {
    const auto [it, added] = index.emplace(at, static_cast<std::uint32_t>(mesh.vertices.size()));
    if (added) {
      Vec3 p;
      for (int a = 0; a < 3; ++a) p[a] = at[a] == cells[a] ? max[a] : min[a] + (max[a] - min[a]) * at[a] / cells[a];
      mesh.vertices.push_back(p);
    }
    return it->second;
  };
  for (int a = 0; a < 3; ++a) {
    // u x v = the axis a: counter-clockwise in (u, v) faces out of the box's max side.
    const int u = (a + 1) % 3, v = (a + 2) % 3;
    for (const bool at_max : {false, true})
      for (int i = 0; i < cells[u]; ++i)
        for (int j = 0; j < cells[v]; ++j) {
          std::array<std::uint32_t, 4> quad;
          const int corner[4][2] = {{i, j}, {i + 1, j}, {i + 1, j + 1}, {i, j + 1}};
          for (int c = 0; c < 4; ++c) {
            std::array<int, 3> at{};
            at[a] = at_max ? cells[a] : 0;
            at[u] = corner[c][0];
            at[v] = corner[c][1];
            quad[c] = vertex(at);
          }
          if (!at_max) std::swap(quad[1], quad[3]);
          mesh.triangles.push_back({quad[0], quad[1], quad[2]});
          mesh.triangles.push_back({quad[0], quad[2], quad[3]});
        }
  }
  return mesh;
}

TriangleMesh transformed(const TriangleMesh& mesh, const Pose& pose) {
  TriangleMesh out;
  out.triangles = mesh.triangles;
  out.vertices.reserve(mesh.vertices.size());
  const Mat3 r = pose.matrix();
  for (const Vec3& v : mesh.vertices) out.vertices.push_back(r * v + pose.translation);
  return out;
}

void append(TriangleMesh& into, const TriangleMesh& other) {
  const auto offset = static_cast<std::uint32_t>(into.vertices.size());
  into.vertices.insert(into.vertices.end(), other.vertices.begin(), other.vertices.end());
  into.triangles.reserve(into.triangles.size() + other.triangles.size());
  for (const auto& t : other.triangles) into.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
}

TriangleMesh welded(const TriangleMesh& mesh, double tolerance_mm) {
  TriangleMesh out;
  std::vector<std::uint32_t> remap(mesh.vertices.size());
  if (tolerance_mm <= 0) {
    // Exact equality: an ordered map on the coordinates, whatever their scale.
    std::map<std::array<double, 3>, std::uint32_t> index;
    for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
      const Vec3& p = mesh.vertices[i];
      const auto [it, inserted] = index.try_emplace({p.x(), p.y(), p.z()}, static_cast<std::uint32_t>(out.vertices.size()));
      if (inserted) out.vertices.push_back(p);
      remap[i] = it->second;
    }
  } else {
    // Vertices are bucketed on a grid of the tolerance; a vertex joins the first earlier vertex
    // within tolerance in its own or a neighbouring cell.
    using Key = std::tuple<long long, long long, long long>;
    std::map<Key, std::vector<std::uint32_t>> cells;
    auto key_of = [&](const Vec3& p, int dx, int dy, int dz) {
      return Key{static_cast<long long>(std::floor(p.x() / tolerance_mm)) + dx,
                 static_cast<long long>(std::floor(p.y() / tolerance_mm)) + dy,
                 static_cast<long long>(std::floor(p.z() / tolerance_mm)) + dz};
    };
    for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
      const Vec3& p = mesh.vertices[i];
      long found = -1;
      for (int dx = -1; dx <= 1 && found < 0; ++dx)
        for (int dy = -1; dy <= 1 && found < 0; ++dy)
          for (int dz = -1; dz <= 1 && found < 0; ++dz) {
            auto it = cells.find(key_of(p, dx, dy, dz));
            if (it == cells.end()) continue;
            for (std::uint32_t j : it->second)
              if ((out.vertices[j] - p).norm() <= tolerance_mm) { found = j; break; }
          }
      if (found < 0) {
        found = static_cast<long>(out.vertices.size());
        out.vertices.push_back(p);
        cells[key_of(p, 0, 0, 0)].push_back(static_cast<std::uint32_t>(found));
      }
      remap[i] = static_cast<std::uint32_t>(found);
    }
  }
  for (const auto& t : mesh.triangles) {
    const std::array<std::uint32_t, 3> r{remap[t[0]], remap[t[1]], remap[t[2]]};
    if (r[0] == r[1] || r[1] == r[2] || r[0] == r[2]) continue;
    out.triangles.push_back(r);
  }
  return out;
}

void flip(TriangleMesh& mesh) {
  for (auto& t : mesh.triangles) std::swap(t[1], t[2]);
}

}  // namespace bitsim::core
