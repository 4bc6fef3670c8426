#pragma once
/// @file mesh.hpp
/// @brief The plain triangle mesh every part, rock export and engine boundary uses.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "core/base/pose.hpp"

namespace bitsim::core {

/// An indexed triangle mesh. A closed, outward-oriented mesh lists each triangle's corners
/// counter-clockwise seen from outside (normal = (b - a) x (c - a) points out), so its signed
/// volume is positive.
struct TriangleMesh {
  std::vector<Vec3> vertices;                         ///< positions, mm, in the frame of the owner
  std::vector<std::array<std::uint32_t, 3>> triangles;  ///< corner indices into `vertices`

  bool empty() const { return triangles.empty(); }
};

/// Visits points along the edges of triangle (a, b, c), at most `spacing_mm` apart, its corners
/// included: where a function convex along lines (a radius) or linear over the triangle is
/// largest or least within a band, it is on an edge.
template <class Visit>
void for_each_edge_point(const Vec3& a, const Vec3& b, const Vec3& c, double spacing_mm, Visit&& visit) {
  const Vec3* corner[3] = {&a, &b, &c};
  for (int e = 0; e < 3; ++e) {
    const Vec3 &p0 = *corner[e], &p1 = *corner[(e + 1) % 3];
    const int n = std::max(1, static_cast<int>(std::ceil((p1 - p0).norm() / spacing_mm)));
    for (int i = 0; i <= n; ++i) visit(Vec3(p0 + (p1 - p0) * (double(i) / n)));
  }
}

/// The same over every triangle of `mesh`.
template <class Visit>
void for_each_edge_point(const TriangleMesh& mesh, double spacing_mm, Visit&& visit) {
  for (const auto& t : mesh.triangles)
    for_each_edge_point(mesh.vertices[t[0]], mesh.vertices[t[1]], mesh.vertices[t[2]], spacing_mm, visit);
}

/// A mesh with the name of the part (or group) it belongs to, as files carry it.
struct NamedMesh {
  std::string name;
  TriangleMesh mesh;
};

/// Axis-aligned box, mm. Empty when min > max on any axis.
struct Box {
  Vec3 min = Vec3::Constant(1e300);
  Vec3 max = Vec3::Constant(-1e300);

  bool empty() const { return (min.array() > max.array()).any(); }
  void extend(const Vec3& p) { min = min.cwiseMin(p); max = max.cwiseMax(p); }
  void extend(const Box& b) { if (!b.empty()) { extend(b.min); extend(b.max); } }
  /// The box moved out by `by_mm` on every side (in, for a negative amount).
  Box grown(double by_mm) const { return {min - Vec3::Constant(by_mm), max + Vec3::Constant(by_mm)}; }
  /// Whether the two boxes share a point (touching counts); an empty box meets nothing.
  bool meets(const Box& b) const {
    return !empty() && !b.empty() && (min.array() <= b.max.array()).all() && (b.min.array() <= max.array()).all();
  }
};

/// Signed enclosed volume, mm^3 (positive for a closed outward mesh; meaningless if open).
double signed_volume(const TriangleMesh& mesh);
/// Total triangle area, mm^2.
double surface_area(const TriangleMesh& mesh);
/// Volume centroid (mm) of a closed mesh.
Vec3 volume_centroid(const TriangleMesh& mesh);
Box bounding_box(const TriangleMesh& mesh);
/// The point of the mesh's surface nearest `point` (infinity each way for a mesh without
/// triangles).
Vec3 nearest_surface_point(const TriangleMesh& mesh, const Vec3& point);
/// Unnormalised normal (b - a) x (c - a) of triangle `t`; its norm is twice the area.
Vec3 triangle_normal(const TriangleMesh& mesh, std::size_t t);

/// The axis-aligned box [min, max] as 8 vertices and 12 outward triangles.
TriangleMesh box_mesh(const Vec3& min, const Vec3& max);
/// The same box with each face cut into a grid of squares no wider than `cell_mm` (at least one
/// per face), two outward triangles each.
TriangleMesh gridded_box_mesh(const Vec3& min, const Vec3& max, double cell_mm);
/// The mesh with every vertex mapped through `pose`.
TriangleMesh transformed(const TriangleMesh& mesh, const Pose& pose);
/// Appends `other` to `into`, re-indexing its triangles.
void append(TriangleMesh& into, const TriangleMesh& other);
/// Merges vertices closer than `tolerance_mm` (exact duplicates with 0) and drops triangles that
/// become degenerate in index (two equal corners). Used on triangle soups such as STL.
TriangleMesh welded(const TriangleMesh& mesh, double tolerance_mm = 0.0);
/// Reverses every triangle's orientation.
void flip(TriangleMesh& mesh);

}  // namespace bitsim::core
