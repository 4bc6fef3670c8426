// PLY (ascii, binary little and big endian): reading vertices and faces, split into parts by a
// face "part" property, and writing.
#include <array>
#include <cassert>
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <sstream>

#include "core/mesh/mesh_formats.hpp"

namespace bitsim::core::mesh_formats {
namespace {

enum class Scalar { int8, uint8, int16, uint16, int32, uint32, float32, float64 };

struct ScalarName {
  std::string_view name;
  Scalar type;
};

// Both the original names and the sized ones later writers use.
constexpr std::array<ScalarName, 16> scalar_names = {{
    {"char", Scalar::int8},     {"int8", Scalar::int8},       {"uchar", Scalar::uint8},
    {"uint8", Scalar::uint8},   {"short", Scalar::int16},     {"int16", Scalar::int16},
    {"ushort", Scalar::uint16}, {"uint16", Scalar::uint16},   {"int", Scalar::int32},
    {"int32", Scalar::int32},   {"uint", Scalar::uint32},     {"uint32", Scalar::uint32},
    {"float", Scalar::float32}, {"float32", Scalar::float32}, {"double", Scalar::float64},
    {"float64", Scalar::float64},
}};

// A value from the file for a message, whole numbers without a fraction.
std::string shown_number(double value) {
  std::ostringstream out;
  out.precision(17);
  out << value;
  return out.str();
}

std::optional<Scalar> scalar_from_name(std::string_view name) {
  for (const ScalarName& s : scalar_names)
    if (s.name == name) return s.type;
  return std::nullopt;
}

std::size_t size_of(Scalar type) {
  switch (type) {
    case Scalar::int8: case Scalar::uint8: return 1;
    case Scalar::int16: case Scalar::uint16: return 2;
    case Scalar::int32: case Scalar::uint32: case Scalar::float32: return 4;
    case Scalar::float64: return 8;
  }
  return 0;
}

/// What a property's values are used for.
enum class Role { none, x, y, z, vertex_indices, part };

struct Property {
  std::string name;
  Scalar type = Scalar::float32;  ///< of the value, or of each list item
  bool is_list = false;
  Scalar count_type = Scalar::uint8;  ///< of a list's length
  Role role = Role::none;
};

struct Element {
  std::string name;
  std::uint64_t count = 0;
  std::vector<Property> properties;
};

struct Header {
  bool ascii = true;
  ByteOrder order = ByteOrder::little;  ///< binary files only
  std::vector<Element> elements;
  std::map<long long, std::string> part_names;  ///< from "comment part <index> <name>"
  std::size_t data_offset = 0;                  ///< first byte after "end_header"
  std::size_t data_line = 0;                    ///< line number of "end_header" (ascii data)
};

void read_format(const Source& source, std::size_t at, Words& words, Header& header) {
  std::string_view format;
  if (!words.next(format)) fail(source, at, "format line names no format");
  if (format == "ascii") {
    header.ascii = true;
  } else if (format == "binary_little_endian") {
    header.ascii = false;
    header.order = ByteOrder::little;
  } else if (format == "binary_big_endian") {
    header.ascii = false;
    header.order = ByteOrder::big;
  } else {
    fail(source, at, "unknown PLY format " + quoted(format) +
                         " (expected ascii, binary_little_endian or binary_big_endian)");
  }
}

void read_part_comment(const Source& source, std::size_t at, Words& words, Header& header) {
  std::string_view word;
  long long index = 0;
  if (!words.next(word) || word != "part") return;  // an ordinary comment
  if (!words.next(word) || !parse_integer(word, index)) return;
  std::string name(words.rest());
  if (name.empty()) name = "part_" + std::to_string(index);
  if (!header.part_names.emplace(index, name).second)
    fail(source, at, "part " + std::to_string(index) + " named twice");
}

Scalar read_scalar_type(const Source& source, std::size_t at, Words& words) {
  std::string_view word;
  if (!words.next(word)) fail(source, at, "property without a type");
  const auto type = scalar_from_name(word);
  if (!type) fail(source, at, "unknown property type " + quoted(word));
  return *type;
}

void read_property(const Source& source, std::size_t at, Words& words, Header& header) {
  if (header.elements.empty()) fail(source, at, "property before any element");
  Property property;
  std::string_view word;
  Words peek = words;
  if (peek.next(word) && word == "list") {
    words.next(word);
    property.is_list = true;
    property.count_type = read_scalar_type(source, at, words);
  }
  property.type = read_scalar_type(source, at, words);
  if (!words.next(word)) fail(source, at, "property without a name");
  property.name = std::string(word);
  header.elements.back().properties.push_back(property);
}

Header read_header(const Source& source) {
  LineReader lines(source.bytes);
  std::string_view line;
  if (!lines.next(line) || trimmed(line) != "ply")
    fail(source, 1, "not a PLY file: the first line is not 'ply'");
  Header header;
  bool has_format = false;
  while (lines.next(line)) {
    const std::size_t at = lines.line_number();
    Words words(line);
    std::string_view keyword;
    if (!words.next(keyword)) continue;
    if (keyword == "format") {
      read_format(source, at, words, header);
      has_format = true;
    } else if (keyword == "comment") {
      read_part_comment(source, at, words, header);
    } else if (keyword == "obj_info") {
      continue;
    } else if (keyword == "element") {
      std::string_view name, count;
      long long n = 0;
      if (!words.next(name) || !words.next(count) || !parse_integer(count, n) || n < 0)
        fail(source, at, "expected 'element <name> <count>', found " + quoted(line));
      header.elements.push_back({std::string(name), static_cast<std::uint64_t>(n), {}});
    } else if (keyword == "property") {
      read_property(source, at, words, header);
    } else if (keyword == "end_header") {
      if (!has_format) fail(source, at, "header has no 'format' line");
      header.data_offset = lines.offset();
      header.data_line = at;
      return header;
    } else {
      fail(source, at, "unknown header line " + quoted(line));
    }
  }
  fail(source, 0, "header has no 'end_header' line");
}

Element* find_element(Header& header, std::string_view name) {
  for (Element& e : header.elements)
    if (e.name == name) return &e;
  return nullptr;
}

// Marks the properties the reader uses; checks that the vertex and face elements have them.
void assign_roles(const Source& source, Element& vertex, Element& face) {
  constexpr std::uint64_t max_count = std::numeric_limits<std::uint32_t>::max();
  if (vertex.count > max_count) fail(source, 0, "too many vertices (" + std::to_string(vertex.count) + ")");
  if (face.count > max_count) fail(source, 0, "too many faces (" + std::to_string(face.count) + ")");
  int coordinates = 0;
  for (Property& p : vertex.properties) {
    if (p.name != "x" && p.name != "y" && p.name != "z") continue;
    if (p.is_list) fail(source, 0, "vertex property '" + p.name + "' is a list, expected a number");
    p.role = p.name == "x" ? Role::x : p.name == "y" ? Role::y : Role::z;
    ++coordinates;
  }
  if (coordinates != 3) fail(source, 0, "vertex element needs the properties x, y and z");
  bool has_indices = false;
  for (Property& p : face.properties) {
    if (p.name == "vertex_indices" || p.name == "vertex_index") {
      if (!p.is_list) fail(source, 0, "face property '" + p.name + "' is not a list");
      p.role = Role::vertex_indices;
      has_indices = true;
    } else if (p.name == "part" && !p.is_list) {
      p.role = Role::part;
    }
  }
  if (!has_indices) fail(source, 0, "face element has no 'vertex_indices' list");
}

/// Reads the values after the header one at a time, in either encoding, and reports where in
/// the data a value is wrong.
class DataReader {
public:
  DataReader(const Source& source, const Header& header)
      : source_(source), ascii_(header.ascii), order_(header.order), offset_(header.data_offset),
        lines_(source.bytes, header.data_offset), words_({}), line_base_(header.data_line) {}

  /// The element instance the next values belong to, for messages.
  void locate(const Element& element, std::uint64_t index) {
    element_ = &element;
    index_ = index;
  }

  double value(Scalar type) { return ascii_ ? text_value() : binary_value(type); }

  /// A value that must be a whole number in [min, max].
  long long integer(Scalar type, double min, double max, const char* what) {
    const double v = value(type);
    if (!(v >= min && v <= max) || std::floor(v) != v)
      fail_here(std::string(what) + " " + shown_number(v) + " is not a whole number in range");
    return static_cast<long long>(v);
  }

  [[noreturn]] void fail_here(const std::string& what) const {
    const std::string where = element_->name + " " + std::to_string(index_) + ": ";
    if (ascii_) fail(source_, line_base_ + lines_.line_number(), where + what);
    fail(source_, 0, where + what + " (at byte " + std::to_string(offset_) + ")");
  }

private:
  double text_value() {
    std::string_view word;
    while (!words_.next(word)) {
      std::string_view line;
      if (!lines_.next(line)) fail_here("file ends before all " + std::to_string(element_->count) + " " +
                                        element_->name + " entries are read");
      words_ = Words(line);
    }
    double v = 0;
    if (!parse_number(word, v)) fail_here("bad number " + quoted(word));
    return v;
  }

  double binary_value(Scalar type) {
    const std::size_t size = size_of(type);
    if (source_.bytes.size() - offset_ < size)
      fail_here("truncated file: data ends before all " + std::to_string(element_->count) + " " +
                element_->name + " entries are read");
    const char* at = source_.bytes.data() + offset_;
    offset_ += size;
    const std::uint64_t bits = type == Scalar::float64 ? 0 : load_unsigned(at, size, order_);
    switch (type) {
      case Scalar::int8: return static_cast<std::int8_t>(bits);
      case Scalar::uint8: return static_cast<double>(bits);
      case Scalar::int16: return static_cast<std::int16_t>(bits);
      case Scalar::uint16: return static_cast<double>(bits);
      case Scalar::int32: return static_cast<std::int32_t>(bits);
      case Scalar::uint32: return static_cast<double>(bits);
      case Scalar::float32: return load_float32(at, order_);
      case Scalar::float64: return load_float64(at, order_);
    }
    return 0;
  }

  const Source& source_;
  bool ascii_;
  ByteOrder order_;
  std::size_t offset_;      // binary: next byte
  LineReader lines_;        // ascii: lines after the header
  Words words_;             // ascii: rest of the current line
  std::size_t line_base_;    // ascii: line number of "end_header"
  const Element* element_ = nullptr;
  std::uint64_t index_ = 0;
};

}  // namespace

std::vector<NamedMesh> read_ply(const Source& source) {
  if (source.bytes.empty()) fail(source, 0, "empty file");
  Header header = read_header(source);
  Element* vertex_element = find_element(header, "vertex");
  Element* face_element = find_element(header, "face");
  if (!vertex_element) fail(source, 0, "no 'element vertex' in the header");
  if (!face_element) fail(source, 0, "no 'element face' in the header (a point cloud has no triangles)");
  assign_roles(source, *vertex_element, *face_element);
  const double vertex_count = static_cast<double>(vertex_element->count);

  bool by_part = false;
  for (const Property& p : face_element->properties) by_part |= p.role == Role::part;
  by_part = by_part && !header.part_names.empty();
  std::map<long long, IndexedGroup> groups;  // by part index; one group (0) when not split
  if (!by_part) groups[0].name = source.stem;
  for (const auto& [index, name] : header.part_names)
    if (by_part) groups[index].name = name;

  std::vector<Vec3> vertices;
  // The header's count bounds the reservation only as far as the file could hold it.
  vertices.reserve(std::min<std::uint64_t>(vertex_element->count, source.bytes.size() / 3));
  std::vector<std::uint32_t> corners;
  DataReader data(source, header);
  for (const Element& element : header.elements) {
    const bool is_vertex = &element == vertex_element;
    const bool is_face = &element == face_element;
    // A record of no property holds no value (the reader takes values, not lines): nothing but
    // the header bounds their count, so they are not visited.
    if (element.properties.empty()) continue;
    for (std::uint64_t i = 0; i < element.count; ++i) {
      data.locate(element, i);
      Vec3 p = Vec3::Zero();
      long long part = 0;
      corners.clear();
      for (const Property& property : element.properties) {
        if (property.is_list) {
          const long long length = data.integer(property.count_type, 0, 4294967295.0, "list length");
          for (long long k = 0; k < length; ++k) {
            if (property.role != Role::vertex_indices) {
              data.value(property.type);
              continue;
            }
            const double index = data.value(property.type);
            if (!(index >= 0 && index < vertex_count) || std::floor(index) != index)
              data.fail_here("vertex index " + shown_number(index) +
                             " out of range (" + std::to_string(vertex_element->count) + " vertices)");
            corners.push_back(static_cast<std::uint32_t>(index));
          }
          continue;
        }
        if (property.role == Role::part) {
          part = data.integer(property.type, -2147483648.0, 4294967295.0, "part");
          continue;
        }
        const double v = data.value(property.type);
        if (property.role == Role::x) p.x() = v;
        if (property.role == Role::y) p.y() = v;
        if (property.role == Role::z) p.z() = v;
      }
      if (is_vertex) {
        if (!p.allFinite()) data.fail_here("non-finite coordinate");
        vertices.push_back(p);
      }
      if (is_face) {
        if (corners.size() < 3)
          data.fail_here("face with " + std::to_string(corners.size()) + " vertices, needs at least 3");
        IndexedGroup& group = groups[by_part ? part : 0];
        if (group.name.empty()) group.name = "part_" + std::to_string(part);
        add_polygon(group, corners);
      }
    }
  }
  std::vector<IndexedGroup> ordered;
  for (auto& entry : groups) ordered.push_back(std::move(entry.second));
  return split_groups(source, vertices, ordered);
}

void write_ply(std::ostream& out, const std::vector<NamedMesh>& parts, bool ascii, const std::vector<Rgb>& face_colours) {
  std::size_t vertex_count = 0, face_count = 0;
  for (const NamedMesh& part : parts) {
    vertex_count += part.mesh.vertices.size();
    face_count += part.mesh.triangles.size();
  }
  assert(vertex_count <= static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max()));
  out << "ply\nformat " << (ascii ? "ascii" : "binary_little_endian") << " 1.0\n"
      << "comment written by bitsim\n";
  for (std::size_t i = 0; i < parts.size(); ++i) out << "comment part " << i << ' ' << name_for_file(parts[i], i) << '\n';
  out << "element vertex " << vertex_count << "\n"
      << "property double x\nproperty double y\nproperty double z\n"
      << "element face " << face_count << "\n"
      << "property list uchar int vertex_indices\nproperty int part\n";
  const bool coloured = !face_colours.empty();
  assert(!coloured || face_colours.size() == face_count);
  if (coloured) out << "property uchar red\nproperty uchar green\nproperty uchar blue\n";
  out << "end_header\n";
  std::size_t face = 0;
  for (const NamedMesh& part : parts) {
    for (const Vec3& v : part.mesh.vertices) {
      if (ascii) {
        put_point(out, v);
        out << '\n';
      } else {
        for (int axis = 0; axis < 3; ++axis) put_float64_le(out, v[axis]);
      }
    }
  }
  std::size_t first_vertex = 0;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    for (const auto& t : parts[i].mesh.triangles) {
      if (ascii) {
        out << "3 " << first_vertex + t[0] << ' ' << first_vertex + t[1] << ' ' << first_vertex + t[2] << ' ' << i;
        if (coloured)
          for (const std::uint8_t c : face_colours[face]) out << ' ' << static_cast<int>(c);
        out << '\n';
      } else {
        put_unsigned_le(out, 3, 1);
        for (std::uint32_t corner : t) put_unsigned_le(out, first_vertex + corner, 4);
        put_unsigned_le(out, i, 4);
        if (coloured)
          for (const std::uint8_t c : face_colours[face]) put_unsigned_le(out, c, 1);
      }
      ++face;
    }
    first_vertex += parts[i].mesh.vertices.size();
  }
}

}  // namespace bitsim::core::mesh_formats
