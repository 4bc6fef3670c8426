#include "brep/swept_tube.hpp"

#include <cassert>
#include <cstdint>
#include <unordered_map>

#include "brep/face_labels.hpp"
#include "core/error.hpp"

namespace bitsim::brep {
namespace {

constexpr double parallel_tolerance = 1e-12;  // cosine between a face's normal and its motion

std::uint64_t edge_key(std::uint32_t a, std::uint32_t b) { return (std::uint64_t(a) << 32) | b; }

// The surface of the sweep, vertices shared between the pieces that meet at them.
class TubeBuilder {
public:
  TubeBuilder(const core::TriangleMesh& part, const std::vector<core::Pose>& poses)
      : part_(part), poses_(poses), index_(poses.size() * part.vertices.size(), -1) {}

  void add(std::uint32_t a, std::size_t pose_a, std::uint32_t b, std::size_t pose_b, std::uint32_t c,
           std::size_t pose_c, int label) {
    out_.mesh.triangles.push_back({vertex(a, pose_a), vertex(b, pose_b), vertex(c, pose_c)});
    out_.labels.push_back(label);
  }
  core::Vec3 at(std::uint32_t v, std::size_t pose) const { return poses_[pose].apply(part_.vertices[v]); }
  LabelledMesh take() { return std::move(out_); }

private:
  std::uint32_t vertex(std::uint32_t v, std::size_t pose) {
    int& i = index_[pose * part_.vertices.size() + v];
    if (i < 0) {
      i = static_cast<int>(out_.mesh.vertices.size());
      out_.mesh.vertices.push_back(at(v, pose));
    }
    return static_cast<std::uint32_t>(i);
  }

  const core::TriangleMesh& part_;
  const std::vector<core::Pose>& poses_;
  std::vector<int> index_;  // (pose, part vertex) -> tube vertex
  LabelledMesh out_;
};

}  // namespace

std::vector<int> face_sides(const core::TriangleMesh& part, const std::vector<core::Pose>& poses) {
  std::vector<int> sides(part.triangles.size(), 0);
  for (std::size_t t = 0; t < part.triangles.size(); ++t) {
    const auto& c = part.triangles[t];
    const core::Vec3 centre = (part.vertices[c[0]] + part.vertices[c[1]] + part.vertices[c[2]]) / 3;
    const core::Vec3 normal = core::triangle_normal(part, t);
    bool forward = false, backward = false;
    for (std::size_t i = 0; i + 1 < poses.size(); ++i) {
      const core::Vec3 moved = poses[i + 1].apply(centre) - poses[i].apply(centre);
      // The normal half way through the substep.
      const core::Vec3 turned = poses[i].rotate(normal) + poses[i + 1].rotate(normal);
      const double along = moved.dot(turned);
      // A face moving in its own plane sweeps nothing beyond its edges: a back face, also when
      // rounding leaves it a hair in front (the sides of a table moving along its axis).
      (along > parallel_tolerance * moved.norm() * turned.norm() ? forward : backward) = true;
    }
    sides[t] = forward == backward ? 0 : (forward ? 1 : -1);
  }
  return sides;
}

std::optional<ExactSolid> swept_tube(const SweptPart& part, const std::vector<int>& sides,
                                     const std::vector<core::Pose>& poses, int front_base, std::string* why) {
  assert(poses.size() >= 2 && sides.size() == part.mesh.triangles.size());
  const core::TriangleMesh& mesh = part.mesh;
  const std::size_t last = poses.size() - 1;
  TubeBuilder tube(mesh, poses);
  std::unordered_map<std::uint64_t, std::size_t> face_of_edge;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
    for (int e = 0; e < 3; ++e)
      face_of_edge[edge_key(mesh.triangles[t][e], mesh.triangles[t][(e + 1) % 3])] = t;

  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto& c = mesh.triangles[t];
    if (sides[t] == 0) throw core::RunError("swept tube: a face turns over within the poses");
    if (sides[t] < 0) {
      tube.add(c[0], 0, c[1], 0, c[2], 0, face_label::sweep_back);
      continue;
    }
    const auto region = part.regions.empty() ? core::CutterRegion::face : part.regions.at(t);
    tube.add(c[0], last, c[1], last, c[2], last, face_label::front(region, front_base));
    // Each edge between this front face and a back one traces a strip of quads a_i b_i b_i+1 a_i+1.
    for (int e = 0; e < 3; ++e) {
      const std::uint32_t a = c[e], b = c[(e + 1) % 3];
      const auto twin = face_of_edge.find(edge_key(b, a));
      if (twin == face_of_edge.end()) throw core::RunError("swept tube: the part is not closed");
      if (sides[twin->second] > 0) continue;
      for (std::size_t i = 0; i < last; ++i) {
        // The shorter diagonal.
        if ((tube.at(a, i) - tube.at(b, i + 1)).squaredNorm() <= (tube.at(b, i) - tube.at(a, i + 1)).squaredNorm()) {
          tube.add(a, i, b, i, b, i + 1, face_label::sweep_wall);
          tube.add(a, i, b, i + 1, a, i + 1, face_label::sweep_wall);
        } else {
          tube.add(a, i, b, i, a, i + 1, face_label::sweep_wall);
          tube.add(b, i, b, i + 1, a, i + 1, face_label::sweep_wall);
        }
      }
    }
  }
  LabelledMesh surface = tube.take();
  try {
    return ExactSolid::from_mesh(surface.mesh, "swept tube", surface.labels);
  } catch (const core::InputError& e) {
    if (why) *why = e.what();
    return std::nullopt;
  }
}

}  // namespace bitsim::brep
