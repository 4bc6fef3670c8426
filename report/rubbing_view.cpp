#include "report/rubbing_view.hpp"

#include <algorithm>
#include <cmath>

#include "core/base/error.hpp"
#include "core/mesh/mesh_io.hpp"
#include "core/results/rubbing_map.hpp"

namespace bitsim::report {
namespace {

using Json = nlohmann::ordered_json;

double rounded(double value, double step) { return std::round(value / step) * step; }

// `value` to four significant digits: the page shows three.
double significant(double value) {
  if (value == 0 || !std::isfinite(value)) return value;
  const double step = std::pow(10.0, std::floor(std::log10(std::abs(value))) - 3);
  return rounded(value, step);
}

}  // namespace

nlohmann::ordered_json rubbing_view(const std::filesystem::path& folder) {
  const std::filesystem::path path = folder / core::rubbing_vtp_name;
  if (!std::filesystem::exists(path)) return nullptr;
  const core::VtpContents vtp = core::read_vtp_file(path.string());
  const auto array = [&](const char* name) -> const std::vector<double>& {
    const auto it = std::find_if(vtp.cell_arrays.begin(), vtp.cell_arrays.end(),
                                 [name](const core::CellArray& a) { return a.name == name; });
    if (it == vtp.cell_arrays.end())
      throw core::InputError(path.string() + ": has no cell array " + name + " (not a bitsim rubbing map)");
    return it->values;
  };
  const std::vector<double>& contact_part = array("contact_part");
  const std::vector<double>& share = array("contact_share_pct");
  const std::vector<double>& work = array("rubbing_work_J");

  Json positions = Json::array(), triangles = Json::array(), part_of = Json::array(), parts = Json::array();
  Json shares = Json::array(), works = Json::array();
  std::size_t first_vertex = 0, t = 0;
  for (std::size_t p = 0; p < vtp.parts.size(); ++p) {
    const core::TriangleMesh& mesh = vtp.parts[p].mesh;
    for (const core::Vec3& v : mesh.vertices)
      for (int k = 0; k < 3; ++k) positions.push_back(rounded(v[k], view_rounding_mm));
    bool is_contact = false;
    for (const auto& tri : mesh.triangles) {
      for (const std::uint32_t corner : tri) triangles.push_back(first_vertex + corner);
      part_of.push_back(p);
      is_contact = is_contact || contact_part[t] == 1;
      shares.push_back(rounded(share[t], 0.01));
      works.push_back(significant(work[t]));
      ++t;
    }
    parts.push_back(Json{{"name", vtp.parts[p].name}, {"contact_part", is_contact}});
    first_vertex += mesh.vertices.size();
  }
  Json scale = Json::array();
  for (const core::ColourStop& stop : core::rubbing_colour_scale())
    scale.push_back(Json{{"share_pct", stop.share_pct}, {"rgb", stop.rgb}});
  return Json{{"file", path.string()},
              {"positions", positions},
              {"triangles", triangles},
              {"part", part_of},
              {"parts", parts},
              {"contact_share_pct", shares},
              {"rubbing_work_J", works},
              {"colour_scale", scale},
              {"never_in_contact_rgb", core::never_in_contact_rgb}};
}

}  // namespace bitsim::report
