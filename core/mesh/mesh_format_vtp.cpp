// VTK XML PolyData (.vtp), ASCII, as bitsim writes it: the parts' points and triangles in one
// Piece, the part of each triangle and the parts' names, and cell arrays beside them; read back
// for what bitsim writes (the report reads bit_rubbing.vtp), not as a general XML reader.
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "core/base/text.hpp"
#include "core/mesh/mesh_formats.hpp"

namespace bitsim::core::mesh_formats {
namespace {

// One element of the file: its tag's attributes and the text up to its end tag.
struct Element {
  std::string_view attributes;  ///< between the tag's name and its ">"
  std::string_view body;        ///< up to the matching end tag (none nested of the same name)
  std::size_t at = 0;           ///< offset of the tag, for line numbers
  std::size_t end = 0;          ///< offset just past the end tag
};

class VtpText {
public:
  explicit VtpText(const Source& source) : source_(source), text_(source.bytes) {}

  // The first element `tag` at or after `from` and before `limit`; none when there is none.
  bool find(std::string_view tag, std::size_t from, std::size_t limit, Element& out) const {
    const std::string open = "<" + std::string(tag);
    for (std::size_t at = text_.find(open, from); at != std::string_view::npos && at < limit;
         at = text_.find(open, at + 1)) {
      const std::size_t after = at + open.size();
      if (after >= text_.size() || std::string_view(" \t\r\n>/").find(text_[after]) == std::string_view::npos) continue;
      const std::size_t close = text_.find('>', after);
      if (close == std::string_view::npos) fail(source_, line_at(at), "<" + std::string(tag) + " is not closed");
      out.at = at;
      out.attributes = text_.substr(after, close - after);
      if (close > after && text_[close - 1] == '/') {  // <Tag ... />
        out.body = {};
        out.end = close + 1;
        return true;
      }
      const std::string end_tag = "</" + std::string(tag) + ">";
      const std::size_t finish = text_.find(end_tag, close + 1);
      if (finish == std::string_view::npos) fail(source_, line_at(at), "<" + std::string(tag) + "> has no " + end_tag);
      out.body = text_.substr(close + 1, finish - close - 1);
      out.end = finish + end_tag.size();
      return true;
    }
    return false;
  }

  Element require(std::string_view tag, std::size_t from, std::size_t limit) const {
    Element e;
    if (!find(tag, from, limit, e)) fail(source_, 0, "no <" + std::string(tag) + "> where a .vtp has one");
    return e;
  }

  // The attribute `name`'s value; empty when it has none.
  static std::string_view attribute(const Element& e, std::string_view name) {
    const std::string key = " " + std::string(name) + "=\"";
    std::string padded = " " + std::string(e.attributes);
    const std::size_t at = padded.find(key);
    if (at == std::string::npos) return {};
    const std::size_t start = at + key.size() - 1;  // in e.attributes
    const std::size_t finish = e.attributes.find('"', start);
    return finish == std::string_view::npos ? std::string_view{} : e.attributes.substr(start, finish - start);
  }

  std::size_t count_attribute(const Element& e, std::string_view name) const {
    long long value = -1;
    if (!parse_integer(attribute(e, name), value) || value < 0)
      fail(source_, line_at(e.at), std::string(name) + " " + quoted(attribute(e, name)) + " is not a count");
    return static_cast<std::size_t>(value);
  }

  // The numbers of `e`'s body, which must be ASCII.
  std::vector<double> numbers(const Element& e, const std::string& what) const {
    const std::string_view format = attribute(e, "format");
    if (!format.empty() && format != "ascii")
      fail(source_, line_at(e.at), what + ": format " + quoted(format) + "; bitsim reads ASCII .vtp only");
    std::vector<double> out;
    const std::string_view body = e.body;
    const auto blank = [](char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; };
    for (std::size_t i = 0; i < body.size();) {
      if (blank(body[i])) {
        ++i;
        continue;
      }
      std::size_t j = i;
      while (j < body.size() && !blank(body[j])) ++j;
      const std::string_view word = body.substr(i, j - i);
      i = j;
      double v = 0;
      if (!parse_number(word, v) || !std::isfinite(v))
        fail(source_, line_at(e.at), what + ": " + quoted(word) + " is not a finite number");
      out.push_back(v);
    }
    return out;
  }

  std::size_t line_at(std::size_t offset) const {
    return 1 + static_cast<std::size_t>(std::count(text_.begin(), text_.begin() + static_cast<std::ptrdiff_t>(offset), '\n'));
  }

  std::string_view text() const { return text_; }

private:
  const Source& source_;
  std::string_view text_;
};

// A whole number in [0, limit), or a failure naming `what`.
std::size_t index_in(const Source& source, std::size_t line, double value, std::size_t limit, const std::string& what) {
  if (!(value >= 0 && value < static_cast<double>(limit) && value == std::floor(value)))
    fail(source, line, what + " " + format_number(value) + " is not an index below " + std::to_string(limit));
  return static_cast<std::size_t>(value);
}

}  // namespace

void write_vtp(std::ostream& out, const std::vector<NamedMesh>& parts, const std::vector<CellArray>& cell_arrays) {
  std::size_t vertex_count = 0, triangle_count = 0;
  for (const NamedMesh& part : parts) {
    vertex_count += part.mesh.vertices.size();
    triangle_count += part.mesh.triangles.size();
  }
  out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"0.1\" byte_order=\"LittleEndian\">\n<PolyData>\n";
  out << "<FieldData>\n<Array type=\"String\" Name=\"" << part_names_array << "\" NumberOfTuples=\"" << parts.size()
      << "\" format=\"ascii\">\n";
  // A String array's values are its names' bytes as numbers, each name ended by a 0.
  for (std::size_t i = 0; i < parts.size(); ++i) {
    for (unsigned char c : name_for_file(parts[i], i)) out << static_cast<int>(c) << ' ';
    out << "0\n";
  }
  out << "</Array>\n</FieldData>\n";
  out << "<Piece NumberOfPoints=\"" << vertex_count << "\" NumberOfPolys=\"" << triangle_count << "\">\n";
  out << "<Points>\n<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (const NamedMesh& part : parts)
    for (const Vec3& v : part.mesh.vertices) {
      put_point(out, v);
      out << '\n';
    }
  out << "</DataArray>\n</Points>\n<Polys>\n<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
  std::size_t first_vertex = 0;
  for (const NamedMesh& part : parts) {
    for (const auto& t : part.mesh.triangles)
      out << first_vertex + t[0] << ' ' << first_vertex + t[1] << ' ' << first_vertex + t[2] << '\n';
    first_vertex += part.mesh.vertices.size();
  }
  out << "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
  for (std::size_t t = 1; t <= triangle_count; ++t) out << 3 * t << '\n';
  out << "</DataArray>\n</Polys>\n<CellData Scalars=\"" << part_cell_array << "\">\n<DataArray type=\"Int32\" Name=\""
      << part_cell_array << "\" format=\"ascii\">\n";
  for (std::size_t i = 0; i < parts.size(); ++i)
    for (std::size_t t = 0; t < parts[i].mesh.triangles.size(); ++t) out << i << '\n';
  out << "</DataArray>\n";
  for (const CellArray& array : cell_arrays) {
    out << "<DataArray type=\"Float64\" Name=\"" << array.name << "\" format=\"ascii\">\n";
    for (const double v : array.values) {
      put_number(out, v);
      out << '\n';
    }
    out << "</DataArray>\n";
  }
  out << "</CellData>\n</Piece>\n</PolyData>\n</VTKFile>\n";
}

VtpContents read_vtp(const Source& source) {
  const VtpText text(source);
  const std::size_t all = text.text().size();
  Element root;
  if (!text.find("VTKFile", 0, all, root) || VtpText::attribute(root, "type") != "PolyData")
    fail(source, 0, "not VTK XML PolyData (no <VTKFile type=\"PolyData\">)");

  // The parts' names: the field array's bytes, each name ended by a 0.
  std::vector<std::string> names;
  Element field;
  if (text.find("FieldData", root.at, root.end, field)) {
    Element array;
    for (std::size_t from = field.at + 1; text.find("Array", from, field.end, array); from = array.end)
      if (VtpText::attribute(array, "Name") == part_names_array) {
        std::string name;
        const std::size_t line = text.line_at(array.at);
        for (const double byte : text.numbers(array, part_names_array)) {
          const std::size_t b = index_in(source, line, byte, 256, "a byte of a part name");
          if (b == 0) names.push_back(std::move(name)), name.clear();
          else name += static_cast<char>(b);
        }
      }
  }

  const Element piece = text.require("Piece", root.at, root.end);
  const std::size_t point_count = text.count_attribute(piece, "NumberOfPoints");
  const std::size_t poly_count = text.count_attribute(piece, "NumberOfPolys");
  const Element points = text.require("Points", piece.at, piece.end);
  const Element point_array = text.require("DataArray", points.at, points.end);
  const std::vector<double> xyz = text.numbers(point_array, "Points");
  if (xyz.size() != 3 * point_count)
    fail(source, text.line_at(point_array.at), "Points holds " + std::to_string(xyz.size()) + " numbers for " +
                                                   std::to_string(point_count) + " points");
  std::vector<Vec3> vertices(point_count);
  for (std::size_t i = 0; i < point_count; ++i) vertices[i] = Vec3(xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]);

  const Element polys = text.require("Polys", piece.at, piece.end);
  std::vector<double> connectivity, offsets;
  std::size_t polys_line = text.line_at(polys.at);
  Element array;
  for (std::size_t from = polys.at + 1; text.find("DataArray", from, polys.end, array); from = array.end) {
    const std::string_view name = VtpText::attribute(array, "Name");
    if (name == "connectivity") connectivity = text.numbers(array, "connectivity");
    if (name == "offsets") offsets = text.numbers(array, "offsets");
  }
  if (offsets.size() != poly_count)
    fail(source, polys_line, "offsets holds " + std::to_string(offsets.size()) + " values for " +
                                 std::to_string(poly_count) + " polygons");
  for (std::size_t i = 0; i < poly_count; ++i)
    if (offsets[i] != 3.0 * static_cast<double>(i + 1))
      fail(source, polys_line, "polygon " + std::to_string(i) + " is not a triangle; bitsim's .vtp hold triangles");
  if (connectivity.size() != 3 * poly_count)
    fail(source, polys_line, "connectivity holds " + std::to_string(connectivity.size()) + " indices for " +
                                 std::to_string(poly_count) + " triangles");

  VtpContents out;
  std::vector<double> part_of(poly_count, 0);
  Element cells;
  if (text.find("CellData", piece.at, piece.end, cells))
    for (std::size_t from = cells.at + 1; text.find("DataArray", from, cells.end, array); from = array.end) {
      const std::string name(VtpText::attribute(array, "Name"));
      std::vector<double> values = text.numbers(array, "cell array " + name);
      if (values.size() != poly_count)
        fail(source, text.line_at(array.at), "cell array " + name + " holds " + std::to_string(values.size()) +
                                                 " values for " + std::to_string(poly_count) + " triangles");
      if (name == part_cell_array) part_of = std::move(values);
      else out.cell_arrays.push_back({name, std::move(values)});
    }

  // The triangles grouped by part, in increasing part; the cell arrays put in the same order.
  std::map<std::size_t, std::vector<std::size_t>> by_part;
  for (std::size_t t = 0; t < poly_count; ++t)
    by_part[index_in(source, polys_line, part_of[t], std::numeric_limits<std::uint32_t>::max(), "part")].push_back(t);
  std::vector<IndexedGroup> groups;
  std::vector<std::size_t> order;
  for (const auto& [part, triangles] : by_part) {
    IndexedGroup group;
    group.name = part < names.size() && !names[part].empty() ? names[part] : "part_" + std::to_string(part);
    for (const std::size_t t : triangles) {
      std::array<std::uint32_t, 3> corners{};
      for (int k = 0; k < 3; ++k)
        corners[k] = static_cast<std::uint32_t>(
            index_in(source, polys_line, connectivity[3 * t + k], point_count, "point index"));
      group.triangles.push_back(corners);
      order.push_back(t);
    }
    groups.push_back(std::move(group));
  }
  for (CellArray& a : out.cell_arrays) {
    std::vector<double> sorted;
    sorted.reserve(order.size());
    for (const std::size_t t : order) sorted.push_back(a.values[t]);
    a.values = std::move(sorted);
  }
  out.parts = split_groups(source, vertices, groups);
  return out;
}

}  // namespace bitsim::core::mesh_formats
