#include "core/bit/bit_file.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/base/file_output.hpp"
#include "core/base/json_text.hpp"
#include "core/mesh/convex_pieces.hpp"
#include "core/bit/cutter_fit.hpp"
#include "core/bit/cutter_orientation.hpp"
#include "core/base/error.hpp"
#include "core/mesh/mesh_check.hpp"
#include "core/mesh/mesh_io.hpp"
#include "core/base/units.hpp"

namespace bitsim::core {
namespace {

// Vertices of an imported table farther than this from the chamfered cylinder fitted to it make
// it a general mesh: far below any voxel, above float32 (binary STL) rounding and the rounding
// of a hand-written axis.
constexpr double table_fit_tolerance_mm = 0.005;
// How far a hand-written face centre and axis may miss a cylindrical table's own face and still
// be taken as meaning it (a file's rounding); beyond, the table was moved without them.
constexpr double rounding_of_face_mm = 0.05;
constexpr double rounding_of_axis_rad = 0.5 * deg;
// How far the face centre of a table that is no cylinder may lie from its mesh: a file's
// rounding and the faceting of a curved face.
constexpr double face_centre_off_mesh_mm = 0.5;

using nlohmann::json;

std::string folder_of(const std::string& path) {
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? "." : path.substr(0, slash);
}

std::string stem_of(const std::string& path) {
  const auto slash = path.find_last_of('/');
  std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
  const auto dot = name.find_last_of('.');
  return dot == std::string::npos ? name : name.substr(0, dot);
}

std::string relative_to(const std::string& folder, const std::string& file) {
  return file.empty() || file.front() == '/' ? file : folder + "/" + file;
}

// Reads the bit file's JSON; every failure names the file and the field.
class BitFileReader {
public:
  explicit BitFileReader(std::string path) : path_(std::move(path)), folder_(folder_of(path_)) {}

  Bit read() {
    std::error_code ec;
    if (std::filesystem::is_directory(path_, ec)) throw InputError(path_ + ": is a folder, not a bit file");
    std::ifstream in(path_);
    if (!in) throw InputError(path_ + ": cannot open bit file");
    std::stringstream text;
    text << in.rdbuf();
    doc_ = parse_json_text(text.str(), path_);
    if (!doc_.is_object()) fail("", "expected an object {...}");
    for (const auto& [key, value] : doc_.items()) {
      static const std::set<std::string> known{"name", "diameter", "units", "mesh", "parts", "blades"};
      if (!known.count(key)) fail(key, "unknown key (known: name, diameter, units, mesh, parts, blades)");
      (void)value;
    }
    Bit bit;
    bit.name = doc_.contains("name") ? text_field(doc_, "name", "name") : stem_of(path_);
    bit.diameter_mm = quantity(doc_, "diameter", "diameter", true);
    if (bit.diameter_mm <= 0) fail("diameter", "must be > 0");
    scale_ = unit_scale();
    if (doc_.contains("mesh")) shared_meshes_ = read_meshes(text_field(doc_, "mesh", "mesh"));
    if (!doc_.contains("parts") || !doc_["parts"].is_array() || doc_["parts"].empty())
      fail("parts", "expected a non-empty list of parts");

    std::map<std::string, int> cutter_of_name;
    std::vector<std::pair<std::size_t, std::string>> substrates;  // part index, cutter name
    int max_blade = 0;
    for (std::size_t i = 0; i < doc_["parts"].size(); ++i) {
      const json& entry = doc_["parts"][i];
      const std::string where = "parts[" + std::to_string(i) + "]";
      if (!entry.is_object()) fail(where, "expected an object");
      Part part;
      part.name = text_field(entry, "name", where + ".name");
      for (const Part& other : bit.parts)
        if (other.name == part.name) fail(where + ".name", "duplicate part name '" + part.name + "'");
      const std::string role = text_field(entry, "role", where + ".role");
      const auto parsed = part_role_from_string(role);
      if (!parsed) fail(where + ".role", "unknown role '" + role + "' (known: cutter, substrate, blade, gauge, body)");
      part.role = *parsed;
      part.blade = whole_number(entry, "blade", where + ".blade", -1);
      max_blade = std::max(max_blade, part.blade);
      part.mesh = part_mesh(entry, where, part.name);
      if (part.role == PartRole::cutter) {
        part.cutter = static_cast<int>(bit.cutters.size());
        cutter_of_name[part.name] = part.cutter;
        bit.cutters.push_back(cutter_record(entry, where, part, static_cast<int>(bit.cutters.size()) + 1));
        if (!bit.cutters.back().cylindrical) take_convex_pieces(part, bit.cutters.back());
      } else if (part.role == PartRole::substrate && entry.contains("cutter")) {
        substrates.emplace_back(bit.parts.size(), text_field(entry, "cutter", where + ".cutter"));
      }
      bit.parts.push_back(std::move(part));
    }
    for (const auto& [index, name] : substrates) {
      const auto it = cutter_of_name.find(name);
      if (it == cutter_of_name.end())
        fail("parts[" + std::to_string(index) + "].cutter", "no cutter part named '" + name + "'");
      bit.parts[index].cutter = it->second;
    }
    bit.blade_count = whole_number(doc_, "blades", "blades", max_blade);
    if (bit.blade_count < max_blade)
      fail("blades", std::to_string(bit.blade_count) + ", fewer than the largest blade number of a part, " +
                         std::to_string(max_blade));
    complete_cutters(bit);
    return bit;
  }

private:
  [[noreturn]] void fail(const std::string& field, const std::string& problem) const {
    throw InputError(path_ + (field.empty() ? "" : ": " + field) + ": " + problem);
  }

  // A count or number (blade, blades, row) at `key`: a whole number from 1 to 10,000, or
  // `absent` when the key is not given.
  int whole_number(const json& object, const char* key, const std::string& where, int absent) const {
    if (!object.contains(key)) return absent;
    const json& v = object[key];
    if (!v.is_number_integer() || v.get<long long>() < 1 || v.get<long long>() > 10000)
      fail(where, "expected a whole number from 1 to 10000");
    return static_cast<int>(v.get<long long>());
  }

  std::string text_field(const json& object, const char* key, const std::string& where) const {
    if (!object.contains(key)) fail(where, "missing");
    if (!object[key].is_string()) fail(where, "expected a string");
    return object[key].get<std::string>();
  }

  double quantity(const json& object, const char* key, const std::string& where, bool required) const {
    if (!object.contains(key)) {
      if (required) fail(where, "missing");
      return 0;
    }
    const json& v = object[key];
    if (v.is_number()) return v.get<double>();
    if (v.is_string()) return parse_quantity(v.get<std::string>(), Quantity::length, path_ + ": " + where);
    fail(where, "expected a number (mm) or a string with a unit");
  }

  double unit_scale() const {
    if (!doc_.contains("units")) return 1.0;
    if (!doc_["units"].is_string()) fail("units", "expected a string");
    return parse_quantity("1 " + doc_["units"].get<std::string>(), Quantity::length, path_ + ": units");
  }

  std::vector<NamedMesh> read_meshes(const std::string& file) const {
    std::vector<NamedMesh> meshes = read_mesh_file(relative_to(folder_, file));
    for (NamedMesh& m : meshes)
      for (Vec3& v : m.mesh.vertices) v *= scale_;
    return meshes;
  }

  TriangleMesh part_mesh(const json& entry, const std::string& where, const std::string& name) const {
    std::vector<NamedMesh> own;
    const std::vector<NamedMesh>* source = &shared_meshes_;
    std::string group;
    if (entry.contains("mesh")) {
      own = read_meshes(text_field(entry, "mesh", where + ".mesh"));
      source = &own;
      if (entry.contains("group")) group = text_field(entry, "group", where + ".group");
    } else if (entry.contains("group")) {
      if (shared_meshes_.empty()) fail(where + ".group", "needs a top-level \"mesh\" file holding the groups");
      group = text_field(entry, "group", where + ".group");
    } else {
      fail(where, "needs \"mesh\" (a file) or \"group\" (a group of the top-level mesh)");
    }
    TriangleMesh mesh;
    if (group.empty()) {
      if (source->size() != 1)
        fail(where + ".mesh", "the file holds " + std::to_string(source->size()) + " groups; name one with \"group\"");
      mesh = source->front().mesh;
    } else {
      bool found = false;
      for (const NamedMesh& m : *source)
        if (m.name == group) { mesh = m.mesh; found = true; }
      if (!found) fail(where + ".group", "no group named '" + group + "' in the mesh file");
    }
    require_closed_outward(mesh, path_ + ": part '" + name + "'");
    return mesh;
  }

  Vec3 vector_field(const json& entry, const char* key, const std::string& where) const {
    if (!entry.contains(key)) fail(where, "missing (cutter parts need face_centre and axis)");
    const json& v = entry[key];
    if (!v.is_array() || v.size() != 3 || !v[0].is_number() || !v[1].is_number() || !v[2].is_number())
      fail(where, "expected [x, y, z]");
    const Vec3 out(v[0].get<double>(), v[1].get<double>(), v[2].get<double>());
    if (!out.allFinite()) fail(where, "not finite");
    return out;
  }

  // The placement of a CAD cutter is derived from its mesh and the given face centre and axis,
  // with the same definitions the generator uses (bit.hpp, Cutter).
  Cutter cutter_record(const json& entry, const std::string& where, const Part& part, int id) const {
    Cutter c;
    c.id = id;
    c.blade = part.blade > 0 ? part.blade : 1;
    c.face_centre = vector_field(entry, "face_centre", where + ".face_centre") * scale_;
    const Vec3 axis = vector_field(entry, "axis", where + ".axis");
    if (axis.norm() < 1e-12) fail(where + ".axis", "zero vector");
    c.axis = axis.normalized();
    // A table that is a chamfered cylinder about the given axis is taken as exactly that solid,
    // as a generated one is (the voxel engine sweeps only those).
    std::string not_cylindrical;
    std::optional<TableShape> shape =
        fit_cylindrical_table(part.mesh, c.face_centre, c.axis, table_fit_tolerance_mm, &not_cylindrical);
    if (!shape) shape = fit_about_own_face(part.mesh, c, where);
    if (!shape) c.shape_note = not_cylindrical;

    c.radius_mm = std::hypot(c.face_centre.x(), c.face_centre.y());
    c.height_mm = c.face_centre.z();
    c.angular_position_rad = std::atan2(c.face_centre.y(), c.face_centre.x());
    // The rakes about the profile normal the file gives (as `bitsim bit --bit-file` writes it),
    // else about the one the axis gives when free of side rake.
    CutterOrientation o = orientation_without_side_rake(c.face_centre, c.axis);
    if (entry.contains("profile_angle")) {
      const json& a = entry["profile_angle"];
      if (!a.is_number() || !std::isfinite(a.get<double>()) || std::abs(a.get<double>()) > 180)
        fail(where + ".profile_angle", "expected a number of degrees in [-180, 180]");
      o = orientation_on(c.face_centre, c.axis, a.get<double>() * deg);
    }
    c.profile_angle_rad = o.profile_angle_rad;
    c.design.back_rake_rad = o.back_rake_rad;
    c.design.side_rake_rad = o.side_rake_rad;
    c.design.substrate_length_mm = 0;
    c.design.exposure_mm = std::numeric_limits<double>::quiet_NaN();  // read off its blade, once all parts are in
    c.row = whole_number(entry, "row", where + ".row", 0);  // 0: ranked once all parts are in
    if (shape) {
      c.cylindrical = true;
      c.design.diameter_mm = shape->diameter_mm;
      c.design.table_thickness_mm = shape->thickness_mm;
      c.design.chamfer_size_mm = shape->chamfer_size_mm;
      c.design.chamfer_angle_rad = shape->chamfer_angle_rad;
    } else {
      // The face centre places the cutter (its radius, rakes, exposure): it must be on the
      // table, not wherever a file says.
      const Vec3 nearest = nearest_surface_point(part.mesh, c.face_centre);
      if ((nearest - c.face_centre).norm() > face_centre_off_mesh_mm) {
        std::ostringstream s;
        s << "lies " << (nearest - c.face_centre).norm() / scale_ << " from the table's mesh (its nearest point is ("
          << nearest.x() / scale_ << ", " << nearest.y() / scale_ << ", " << nearest.z() / scale_
          << ")): give the centre of the table's cutting face";
        fail(where + ".face_centre", s.str());
      }
      double radius = 0, front = -1e300, back = 1e300;
      for (const Vec3& v : part.mesh.vertices) {
        const Vec3 d = v - c.face_centre;
        radius = std::max(radius, (d - d.dot(c.axis) * c.axis).norm());
        front = std::max(front, d.dot(c.axis));
        back = std::min(back, d.dot(c.axis));
      }
      c.design.diameter_mm = 2 * radius;
      c.design.table_thickness_mm = front - back;
      c.design.chamfer_size_mm = 0;
    }
    const auto [rmin, rmax] = radial_extent(part.mesh);
    c.reach_min_mm = rmin;
    c.reach_max_mm = rmax;
    return c;
  }

  // A table that is not a cylinder about the face centre and axis given, but is one about the
  // face of its own mesh: taken about that face when the given ones miss it by no more than a
  // hand-written file rounds (0.05 mm, 0.5 deg); refused, giving that face, when they miss it by
  // more (a table turned or moved without them: its rakes and radius would be read off the wrong
  // place). nullopt when the mesh is no such cylinder.
  std::optional<TableShape> fit_about_own_face(const TriangleMesh& mesh, Cutter& c, const std::string& where) const {
    const auto face = table_face(mesh, c.axis);
    if (!face) return std::nullopt;
    const auto shape = fit_cylindrical_table(mesh, face->first, face->second, table_fit_tolerance_mm);
    if (!shape) return std::nullopt;
    const double off_mm = (face->first - c.face_centre).norm();
    const double off_rad = std::acos(std::clamp(face->second.dot(c.axis), -1.0, 1.0));
    if (off_mm <= rounding_of_face_mm && off_rad <= rounding_of_axis_rad) {
      c.face_centre = face->first;
      c.axis = face->second;
      return shape;
    }
    std::ostringstream s;
    s << "the table mesh is a cylinder whose face is centred at (" << face->first.x() / scale_ << ", "
      << face->first.y() / scale_ << ", " << face->first.z() / scale_ << ") with axis (" << face->second.x() << ", "
      << face->second.y() << ", " << face->second.z() << "), " << off_mm / scale_ << " away and "
      << off_rad / deg << " deg off: give those as face_centre and axis";
    fail(where + ".face_centre", s.str());
  }

  // Rows (ranks on each blade from the centre by face-centre radius, for cutters the file gives
  // none) and exposures (above the cutter's blade, where the bit has that blade) once every part
  // is read.
  static void complete_cutters(Bit& bit) {
    std::vector<std::size_t> order(bit.cutters.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return bit.cutters[a].radius_mm < bit.cutters[b].radius_mm; });
    std::map<int, int> rows;
    for (std::size_t i : order)
      if (bit.cutters[i].row == 0) bit.cutters[i].row = ++rows[bit.cutters[i].blade];
    for (const Part& part : bit.parts) {
      if (part.role != PartRole::cutter) continue;
      Cutter& c = bit.cutters[part.cutter];
      for (const Part& blade : bit.parts)
        if (blade.role == PartRole::blade && blade.blade == c.blade)
          if (const auto e = exposure_above_blade(part.mesh, c.face_centre,
                                                  profile_normal_at(c.face_centre, c.profile_angle_rad), blade.mesh))
            c.design.exposure_mm = std::isnan(c.design.exposure_mm) ? *e : std::min(c.design.exposure_mm, *e);
    }
  }

  // A table that is not a chamfered cylinder is swept as the union of its closed shells, when
  // each is convex; otherwise the cutter's shape note says why not.
  static void take_convex_pieces(Part& part, Cutter& c) {
    std::string not_convex;
    part.convex_pieces = convex_shells(part.mesh, convexity_tolerance_mm, &not_convex);
    if (part.convex_pieces.empty()) c.shape_note += "; nor a union of convex closed shells: " + not_convex;
  }

  std::string path_;
  std::string folder_;
  json doc_;
  double scale_ = 1.0;
  std::vector<NamedMesh> shared_meshes_;
};

}  // namespace

Bit read_bit_file(const std::string& path) { return BitFileReader(path).read(); }

void write_bit_file(const std::string& path, const Bit& bit, const std::string& mesh_path) {
  const std::string folder = folder_of(path);
  std::string mesh = mesh_path;
  if (folder_of(mesh_path) == folder) mesh = mesh_path.substr(mesh_path.find_last_of('/') + 1);
  json doc;
  doc["name"] = bit.name;
  doc["diameter"] = bit.diameter_mm;
  doc["blades"] = bit.blade_count;
  doc["units"] = "mm";
  doc["mesh"] = mesh;
  json parts = json::array();
  for (const Part& part : bit.parts) {
    json entry{{"name", part.name}, {"role", to_string(part.role)}, {"group", part.name}};
    if (part.blade > 0) entry["blade"] = part.blade;
    if (part.role == PartRole::cutter) {
      const Cutter& c = bit.cutters.at(part.cutter);
      entry["face_centre"] = {c.face_centre.x(), c.face_centre.y(), c.face_centre.z()};
      entry["axis"] = {c.axis.x(), c.axis.y(), c.axis.z()};
      entry["profile_angle"] = c.profile_angle_rad / deg;
      entry["row"] = c.row;
    } else if (part.cutter >= 0) {
      entry["cutter"] = bit.parts.at(bit.cutter_part(part.cutter)).name;
    }
    parts.push_back(entry);
  }
  doc["parts"] = parts;
  write_file_atomically(path, [&doc](std::ostream& out) { out << doc.dump(2) << "\n"; });
}

}  // namespace bitsim::core
