#include "core/results/rubbing_map.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "core/base/error.hpp"

namespace bitsim::core {
namespace {

constexpr double mJ_per_J = 1000;  // forces in N times distances in mm

}  // namespace

RubbingMap rubbing_map(const Case& c, const RunResult& run) {
  const Bit& bit = c.bit();
  RubbingMap map;
  map.contact_s.resize(bit.parts.size());
  map.work_J.resize(bit.parts.size());
  // Each facet's unit normal in B, once.
  std::vector<std::vector<Vec3>> normals(bit.parts.size());
  for (std::size_t p = 0; p < bit.parts.size(); ++p) {
    const Part& part = bit.parts[p];
    if (removes_rock(part.role)) continue;
    const std::size_t n = part.mesh.triangles.size();
    map.contact_s[p].assign(n, 0.0);
    map.work_J[p].assign(n, 0.0);
    for (std::size_t t = 0; t < n; ++t) {
      const Vec3 normal = triangle_normal(part.mesh, t);
      normals[p].push_back(normal.norm() > 0 ? Vec3(normal.normalized()) : Vec3::Zero());
    }
  }
  for (const StepResult& step : run.steps) {
    if (!step.measured || !step.interactions.recorded) continue;
    const double dt = step.t1_s - step.t0_s;
    map.measured_s += dt;
    // As the forces layer takes velocities (complete_step): at mid-step, for the patch as it
    // stands at the step's end.
    const double t_mid = 0.5 * (step.t0_s + step.t1_s);
    const Twist twist = c.motion().twist(t_mid);
    const Vec3 origin = c.motion().pose(t_mid).translation;
    const Mat3 rotation = step.pose.matrix();
    for (std::size_t p = 0; p < bit.parts.size(); ++p) {
      const ContactRecord& contact = step.interactions.parts[p].contact;
      if (map.contact_s[p].empty() || contact.facets.empty()) continue;
      const double friction_N_per_mm2 =
          contact.area_mm2 > 0 && p < step.forces.size() ? step.forces[p].tangential_N / contact.area_mm2 : 0.0;
      for (const FacetContact& f : contact.facets) {
        if (f.facet >= map.contact_s[p].size())
          throw RunError("part '" + bit.parts[p].name + "': a contact record names facet " + std::to_string(f.facet) +
                         " of " + std::to_string(map.contact_s[p].size()));
        if (!(f.area_mm2 > 0)) continue;
        map.contact_s[p][f.facet] += dt;
        if (friction_N_per_mm2 <= 0) continue;
        const Vec3 n = rotation * normals[p][f.facet];
        Vec3 v = twist.velocity_at(step.pose.apply(Vec3(f.centre_b[0], f.centre_b[1], f.centre_b[2])), origin);
        v -= v.dot(n) * n;
        map.work_J[p][f.facet] += friction_N_per_mm2 * f.area_mm2 * v.norm() * dt / mJ_per_J;
      }
    }
  }
  return map;
}

const std::vector<ColourStop>& rubbing_colour_scale() {
  // Pale yellow through orange to a dark red: a heat scale that stays apart from the grey of the
  // facets never in contact, and reads in grey print by its lightness.
  static const std::vector<ColourStop> scale{
      {0, {255, 237, 160}}, {10, {254, 178, 76}}, {30, {240, 59, 32}}, {60, {189, 0, 38}}, {100, {90, 0, 30}}};
  return scale;
}

Rgb rubbing_colour(double share_pct) {
  if (!(share_pct > 0)) return never_in_contact_rgb;
  const std::vector<ColourStop>& scale = rubbing_colour_scale();
  const double s = std::min(share_pct, scale.back().share_pct);
  std::size_t i = 1;
  while (i + 1 < scale.size() && scale[i].share_pct < s) ++i;
  const ColourStop &lo = scale[i - 1], &hi = scale[i];
  const double w = (s - lo.share_pct) / (hi.share_pct - lo.share_pct);
  Rgb out{};
  for (int k = 0; k < 3; ++k) out[k] = static_cast<std::uint8_t>(std::lround(lo.rgb[k] + w * (hi.rgb[k] - lo.rgb[k])));
  return out;
}

std::vector<CellArray> rubbing_cell_arrays(const Bit& bit, const RubbingMap& map) {
  std::vector<CellArray> arrays{{"contact_part", {}}, {"contact_s", {}}, {"contact_share_pct", {}}, {"rubbing_work_J", {}}};
  for (std::size_t p = 0; p < bit.parts.size(); ++p) {
    const bool measured = !map.contact_s[p].empty();
    for (std::size_t t = 0; t < bit.parts[p].mesh.triangles.size(); ++t) {
      arrays[0].values.push_back(measured ? 1 : 0);
      arrays[1].values.push_back(measured ? map.contact_s[p][t] : 0);
      arrays[2].values.push_back(measured ? map.contact_share_pct(p, t) : 0);
      arrays[3].values.push_back(measured ? map.work_J[p][t] : 0);
    }
  }
  return arrays;
}

void write_rubbing_files(const std::string& dir, const Bit& bit, const RubbingMap& map) {
  const std::vector<NamedMesh> parts = part_meshes(bit);
  const std::filesystem::path folder(dir);
  write_vtp_file((folder / rubbing_vtp_name).string(), parts, rubbing_cell_arrays(bit, map));
  MeshWriteOptions coloured;
  for (std::size_t p = 0; p < bit.parts.size(); ++p)
    for (std::size_t t = 0; t < bit.parts[p].mesh.triangles.size(); ++t)
      coloured.ply_face_colours.push_back(map.contact_s[p].empty() ? never_in_contact_rgb
                                                                   : rubbing_colour(map.contact_share_pct(p, t)));
  write_mesh_file((folder / rubbing_ply_name).string(), parts, coloured);
}

}  // namespace bitsim::core
