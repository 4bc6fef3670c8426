#include "brep/measures.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <numeric>
#include <optional>

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Simple_cartesian.h>

#include "brep/face_labels.hpp"

namespace bitsim::brep {
namespace {

using core::Vec3;

struct Corners {
  Vec3 a, b, c;
  Vec3 area_normal() const { return 0.5 * (b - a).cross(c - a); }
  Vec3 centre() const { return (a + b + c) / 3; }
};

Corners corners(const LabelledMesh& m, std::size_t t) {
  const auto& c = m.mesh.triangles[t];
  return {m.mesh.vertices[c[0]], m.mesh.vertices[c[1]], m.mesh.vertices[c[2]]};
}

// Distance from p to the triangle (closest point by the triangle's Voronoi regions).
double triangle_distance(const Vec3& p, const Corners& t) {
  const Vec3 ab = t.b - t.a, ac = t.c - t.a, ap = p - t.a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return ap.norm();
  const Vec3 bp = p - t.b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return bp.norm();
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return (p - (t.a + d1 / (d1 - d3) * ab)).norm();
  const Vec3 cp = p - t.c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return cp.norm();
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return (p - (t.a + d2 / (d2 - d6) * ac)).norm();
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0)
    return (p - (t.b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (t.c - t.b))).norm();
  const double denominator = 1 / (va + vb + vc);
  return (p - (t.a + ab * (vb * denominator) + ac * (vc * denominator))).norm();
}

// The foot of `p` on the plane of `t` when it falls inside `t`.
std::optional<Vec3> foot_on(const Vec3& p, const Corners& t) {
  const Vec3 n = (t.b - t.a).cross(t.c - t.a);
  const double n2 = n.squaredNorm();
  const Vec3 foot = p - (p - t.a).dot(n) / n2 * n;
  // Inside when it is on the inner side of each edge, or on the edge to within rounding (a crest
  // ending on the patch's edge has its foot there).
  const auto inner = [&](const Vec3& from, const Vec3& to) {
    return (to - from).cross(foot - from).dot(n) >= -1e-9 * n2;
  };
  if (inner(t.a, t.b) && inner(t.b, t.c) && inner(t.c, t.a)) return foot;
  return std::nullopt;
}

// A triangle lower over its longest edge than 1e-7 mm: its normal, from corners rounded to
// double (1e-14 mm apart at 50 mm from the origin), is not to be trusted to 1e-7.
bool sliver(const Corners& c) {
  const double longest = std::max({(c.b - c.a).norm(), (c.c - c.b).norm(), (c.a - c.c).norm()});
  return !(2 * c.area_normal().norm() > 1e-7 * longest);
}

// Connected groups of the triangles `chosen` marks, sharing an edge.
int patch_count(const LabelledMesh& m, const std::vector<bool>& chosen) {
  std::vector<std::size_t> parent(m.mesh.triangles.size());
  std::iota(parent.begin(), parent.end(), 0);
  const auto root = [&](std::size_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  std::vector<std::pair<std::uint64_t, std::size_t>> edges;
  for (std::size_t t = 0; t < m.mesh.triangles.size(); ++t) {
    if (!chosen[t]) continue;
    const auto& c = m.mesh.triangles[t];
    for (int e = 0; e < 3; ++e) {
      const std::uint64_t a = std::min(c[e], c[(e + 1) % 3]), b = std::max(c[e], c[(e + 1) % 3]);
      edges.emplace_back((a << 32) | b, t);
    }
  }
  std::sort(edges.begin(), edges.end());
  for (std::size_t i = 1; i < edges.size(); ++i)
    if (edges[i].first == edges[i - 1].first) parent[root(edges[i].second)] = root(edges[i - 1].second);
  int patches = 0;
  for (std::size_t t = 0; t < chosen.size(); ++t)
    if (chosen[t] && root(t) == t) ++patches;
  return patches;
}

}  // namespace

ChipSums ChipSums::operator-(const ChipSums& earlier) const {
  return {volume_mm3 - earlier.volume_mm3, moment - earlier.moment, rock_area - earlier.rock_area};
}

ChipSums& ChipSums::operator+=(const ChipSums& other) {
  volume_mm3 += other.volume_mm3;
  moment += other.moment;
  rock_area += other.rock_area;
  return *this;
}

ChipSums chip_sums(const LabelledMesh& chip) {
  ChipSums sums;
  if (chip.mesh.vertices.empty()) return sums;
  // Tetrahedra from a point of the chip, so the sums do not lose digits far from the origin.
  const Vec3 o = chip.mesh.vertices.front();
  Vec3 moment = Vec3::Zero();
  for (std::size_t t = 0; t < chip.mesh.triangles.size(); ++t) {
    const Corners c = corners(chip, t);
    const Vec3 a = c.a - o, b = c.b - o, d = c.c - o;
    const double six_volume = a.dot(b.cross(d));
    sums.volume_mm3 += six_volume / 6;
    moment += six_volume * (a + b + d) / 24;
    if (chip.labels[t] == face_label::rock) sums.rock_area += c.area_normal();
  }
  sums.moment = moment + sums.volume_mm3 * o;
  return sums;
}

ChipFront chip_front(const LabelledMesh& chip, const core::Pose& from, const core::Pose& to) {
  ChipFront front;
  const core::Pose back = from * to.inverse();  // where a point of the part at `to` was at `from`
  for (std::size_t t = 0; t < chip.mesh.triangles.size(); ++t) {
    if (!face_label::is_front(chip.labels[t])) continue;
    const Corners c = corners(chip, t);
    const Vec3 advance = c.centre() - back.apply(c.centre());
    front.region_weight[static_cast<int>(face_label::front_region(chip.labels[t]))] +=
        std::max(0.0, advance.dot(c.area_normal()));
  }
  return front;
}

// The chip's triangles in an AABB tree, for the first one a ray from the new surface meets,
// and which of them are uncut rock. Plain doubles: the triangles are the chip's rounded ones,
// and a depth needs no exact predicate.
struct UncutSurface::Impl {
  using Kernel = CGAL::Simple_cartesian<double>;
  using Triangles = std::vector<Kernel::Triangle_3>;
  using Primitive = CGAL::AABB_triangle_primitive<Kernel, Triangles::const_iterator>;
  using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive>>;
  Triangles triangles;
  std::vector<int> labels;  ///< per triangle
  Tree tree;
};

UncutSurface::UncutSurface(const LabelledMesh& chip) : impl_(std::make_unique<Impl>()) {
  using P = Impl::Kernel::Point_3;
  for (std::size_t t = 0; t < chip.mesh.triangles.size(); ++t) {
    const Corners c = corners(chip, t);
    // A ray meets a sliver where it meets its neighbours, and the sliver's side, from corners
    // rounded to double, can be either.
    if (sliver(c)) continue;
    impl_->triangles.emplace_back(P(c.a.x(), c.a.y(), c.a.z()), P(c.b.x(), c.b.y(), c.b.z()),
                                  P(c.c.x(), c.c.y(), c.c.z()));
    impl_->labels.push_back(chip.labels[t]);
  }
  impl_->tree.insert(impl_->triangles.begin(), impl_->triangles.end());
  impl_->tree.build();
}

UncutSurface::UncutSurface(UncutSurface&&) noexcept = default;
UncutSurface::~UncutSurface() = default;

double UncutSurface::depth(const LabelledMesh& piece) const {
  if (impl_->triangles.empty()) return 0;
  using K = Impl::Kernel;
  // Rays start this far inside the chip, clear of the faces at their point.
  constexpr double inset_mm = 1e-6;
  double deepest = 0;
  // From each corner of each face of the new surface, along the face's normal into the chip.
  for (std::size_t t = 0; t < piece.mesh.triangles.size(); ++t) {
    if (piece.labels[t] != face_label::sweep_wall) continue;
    const Corners c = corners(piece, t);
    // A sliver's normal, from corners rounded to double, can point anywhere: its corners are
    // its neighbours', which measure there.
    if (sliver(c)) continue;
    const Vec3 d = -c.area_normal().normalized();
    for (const Vec3& corner : {c.a, c.b, c.c}) {
      const Vec3 p = corner + inset_mm * d;
      const K::Ray_3 ray(K::Point_3(p.x(), p.y(), p.z()), K::Vector_3(d.x(), d.y(), d.z()));
      const auto hit = impl_->tree.first_intersection(ray);
      if (!hit) continue;
      // Counted where the ray leaves the chip through the uncut surface: not where it enters
      // the chip there (it started outside, where the chip pinches out to an edge), nor where
      // it leaves through the new surface or the sweep's ends (no separation to measure).
      const std::size_t hit_t = static_cast<std::size_t>(hit->second - impl_->triangles.begin());
      const K::Triangle_3& f = impl_->triangles[hit_t];
      const bool leaves = CGAL::cross_product(f[1] - f[0], f[2] - f[0]) * ray.to_vector() > 0;
      if (impl_->labels[hit_t] != face_label::rock || !leaves) continue;
      if (const K::Point_3* q = boost::get<K::Point_3>(&hit->first))
        deepest = std::max(deepest, inset_mm + (Vec3(q->x(), q->y(), q->z()) - p).norm());
    }
  }
  return deepest;
}

core::CutRecord cut_record(const ChipSums& sums, const ChipFront& front, double depth_mm) {
  core::CutRecord cut;
  if (sums.volume_mm3 <= 0) return cut;
  cut.removed_volume_mm3 = sums.volume_mm3;
  cut.centroid = sums.moment / sums.volume_mm3;
  if (sums.rock_area.norm() > 0) cut.rock_normal = sums.rock_area.normalized();
  const double weight = front.region_weight[0] + front.region_weight[1] + front.region_weight[2];
  for (int r = 0; r < core::cutter_region_count; ++r)
    cut.region_volume_mm3[r] = weight > 0 ? sums.volume_mm3 * front.region_weight[r] / weight : 0.0;
  if (weight <= 0) cut.region_volume_mm3[static_cast<int>(core::CutterRegion::face)] = sums.volume_mm3;
  cut.depth_mm = depth_mm;
  return cut;
}

core::ContactRecord contact_record(const LabelledMesh& overlap, const core::Pose& part_to_world) {
  core::ContactRecord contact;
  const double volume_mm3 = chip_sums(overlap).volume_mm3;
  std::vector<bool> on_part(overlap.mesh.triangles.size(), false);
  struct FacetSums {
    double area = 0;
    Vec3 moment = Vec3::Zero();  // of the area about the origin, W
  };
  std::map<std::uint32_t, FacetSums> facet_area;  // ascending by facet
  std::vector<std::size_t> rock;
  Vec3 normal = Vec3::Zero(), centre = Vec3::Zero();
  for (std::size_t t = 0; t < overlap.mesh.triangles.size(); ++t) {
    if (overlap.labels[t] == face_label::rock) rock.push_back(t);
    if (!face_label::is_part(overlap.labels[t])) continue;
    on_part[t] = true;
    const Corners c = corners(overlap, t);
    const Vec3 n = c.area_normal();
    contact.area_mm2 += n.norm();
    FacetSums& sums = facet_area[static_cast<std::uint32_t>(overlap.labels[t] - face_label::part_facet)];
    sums.area += n.norm();
    sums.moment += n.norm() * c.centre();
    normal += n;
    centre += n.norm() * c.centre();
  }
  if (contact.area_mm2 <= 0) return contact;
  const core::Pose to_b = part_to_world.inverse();
  for (const auto& [facet, sums] : facet_area) {
    if (!(sums.area > 0)) continue;  // faces of no area (slivers a boolean leaves) hold no contact
    const Vec3 centre = to_b.apply(sums.moment / sums.area);
    contact.facets.push_back({facet, static_cast<float>(sums.area),
                              {static_cast<float>(centre.x()), static_cast<float>(centre.y()), static_cast<float>(centre.z())}});
  }
  contact.overlap_volume_mm3 = volume_mm3;
  contact.mean_penetration_mm = volume_mm3 / contact.area_mm2;
  if (normal.norm() > 0) contact.normal = normal.normalized();
  contact.centroid = centre / contact.area_mm2;
  contact.patches = patch_count(overlap, on_part);
  // Penetration: how far the part's surface inside the rock lies below the rock's surface
  // there (the rock's faces within the part): the largest distance to those faces over the
  // part's faces in the rock. It is taken at the part's vertices and at the feet of the rock's
  // vertices on the part's faces: under a crest of rock that a part's flat face rests on, whose
  // only vertices lie on the patch's edge, the deepest point is the crest's foot.
  std::vector<std::size_t> part;
  std::vector<std::uint32_t> rock_vertices;
  for (std::size_t t = 0; t < on_part.size(); ++t)
    if (on_part[t]) part.push_back(t);
  {
    std::vector<bool> listed(overlap.mesh.vertices.size(), false);
    for (const std::size_t r : rock)
      for (const std::uint32_t v : overlap.mesh.triangles[r])
        if (!listed[v]) {
          listed[v] = true;
          rock_vertices.push_back(v);
        }
  }
  const auto depth_at = [&](const Vec3& p) {
    double nearest = 1e300;
    for (const std::size_t r : rock) nearest = std::min(nearest, triangle_distance(p, corners(overlap, r)));
    contact.max_penetration_mm = std::max(contact.max_penetration_mm, nearest);
  };
  if (!rock.empty()) {
    std::vector<bool> seen(overlap.mesh.vertices.size(), false);
    for (const std::size_t t : part)
      for (const std::uint32_t v : overlap.mesh.triangles[t])
        if (!seen[v]) {
          seen[v] = true;
          depth_at(overlap.mesh.vertices[v]);
        }
    for (const std::size_t t : part) {
      const Corners c = corners(overlap, t);
      if (sliver(c)) continue;
      for (const std::uint32_t v : rock_vertices)
        if (const std::optional<Vec3> foot = foot_on(overlap.mesh.vertices[v], c)) depth_at(*foot);
    }
  }
  return contact;
}

}  // namespace bitsim::brep
