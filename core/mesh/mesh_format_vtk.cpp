// Legacy VTK, ASCII POLYDATA: reading polygons and triangle strips, split into parts by a
// "part" cell array and named by a "part_names" string array, and writing. Both cell layouts
// are read: counted cells (file versions 2 to 4) and OFFSETS / CONNECTIVITY (version 5, which
// ParaView writes by default); files are written as version 3.0, which every reader knows.
#include <cassert>
#include <cmath>
#include <limits>
#include <map>

#include "core/mesh/mesh_formats.hpp"

namespace bitsim::core::mesh_formats {
namespace {

constexpr const char* names_array = part_names_array;
constexpr const char* part_array = part_cell_array;

constexpr long long max_count = std::numeric_limits<std::uint32_t>::max();

/// The words after the header, read across line ends, each with its line for messages. Values
/// may be split over lines in any way (VTK writes nine numbers a line); string arrays are the
/// exception, one value a line, read with `line`.
class Tokens {
public:
  Tokens(const Source& source, const LineReader& lines) : source_(&source), lines_(lines), words_({}) {}

  /// The next word; false at the end of the file.
  bool next(std::string_view& word) {
    while (!words_.next(word)) {
      std::string_view text;
      if (!lines_.next(text)) return false;
      words_ = Words(text);
      line_ = lines_.line_number();
    }
    return true;
  }

  /// The next word without consuming it; false at the end of the file.
  bool peek(std::string_view& word) const {
    Tokens copy = *this;
    return copy.next(word);
  }

  static constexpr std::uint64_t no_index = std::numeric_limits<std::uint64_t>::max();

  /// The next word, which must exist. `what` and `index` (when given) name it in messages; they
  /// are turned into text only on failure, which keeps reading millions of values cheap.
  std::string_view word(const char* what, std::uint64_t index = no_index) {
    std::string_view w;
    if (!next(w)) fail_here("file ends where " + named(what, index) + " is expected");
    return w;
  }

  long long integer(const char* what, long long min, long long max, std::uint64_t index = no_index) {
    const std::string_view w = word(what, index);
    long long value = 0;
    if (!parse_integer(w, value)) fail_here("bad " + named(what, index) + " " + quoted(w));
    if (value < min || value > max) fail_here(named(what, index) + " " + std::to_string(value) + " out of range");
    return value;
  }

  double number(const char* what, std::uint64_t index = no_index) {
    const std::string_view w = word(what, index);
    double value = 0;
    if (!parse_number(w, value)) fail_here("bad number " + quoted(w) + " in " + named(what, index));
    return value;
  }

  /// The next whole line, dropping what is left of the current one; false at the end.
  bool line(std::string_view& text) {
    words_ = Words({});
    if (!lines_.next(text)) return false;
    line_ = lines_.line_number();
    return true;
  }

  std::size_t line_number() const { return line_; }  ///< of the word or line last read
  /// Bytes not read yet: bounds reservations made from counts the file declares.
  std::size_t bytes_left() const { return source_->bytes.size() - lines_.offset(); }

  [[noreturn]] void fail_here(const std::string& what) const { fail(*source_, line_, what); }
  [[noreturn]] void fail_at(std::size_t line, const std::string& what) const { fail(*source_, line, what); }

private:
  static std::string named(const char* what, std::uint64_t index) {
    return index == no_index ? std::string(what) : what + (" " + std::to_string(index));
  }

  const Source* source_;
  LineReader lines_;
  Words words_;
  std::size_t line_ = 0;
};

/// One VERTICES, LINES, POLYGONS or TRIANGLE_STRIPS section: cell i holds the point indices
/// connectivity[offsets[i] .. offsets[i + 1]).
struct Cells {
  std::vector<std::size_t> offsets{0};
  std::vector<std::uint32_t> connectivity;
  std::size_t count() const { return offsets.size() - 1; }
};

/// Where the reader is: the dataset's structure and field, or one of its attribute sections.
enum class Section { dataset, point_data, cell_data };

/// What the reader keeps of the file.
struct Dataset {
  bool has_points = false;
  std::vector<Vec3> points;
  std::size_t vertex_cells = 0, line_cells = 0;  // counted only: they order the cell data
  Cells polygons, strips;
  std::vector<std::string> part_names;
  bool has_parts = false;
  std::vector<long long> part_of_cell;  // in VTK cell order: vertices, lines, polygons, strips
  // Indices read before POINTS are checked once the point count is known: the largest suffices.
  std::uint64_t largest_index = 0;
  std::size_t largest_index_line = 0;
};

std::string lower(std::string_view word) {
  std::string out(word);
  for (char& c : out)
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  return out;
}

bool is_string_type(std::string_view type) { return is_keyword(type, "string") || is_keyword(type, "utf8_string"); }

// VTK writes the strings of an array percent-encoded (%20 for a blank), one a line.
std::string encoded(const std::string& text) {
  static const char digits[] = "0123456789ABCDEF";
  std::string out;
  for (const char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    if (byte <= ' ' || byte >= 0x7f || c == '%') {
      out += '%';
      out += digits[byte >> 4];
      out += digits[byte & 0xf];
    } else {
      out += c;
    }
  }
  return out;
}

int hex_value(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

// A '%' not followed by two hex digits is kept as it is, as VTK does.
std::string decoded(std::string_view text) {
  std::string out;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const int high = text[i] == '%' && i + 2 < text.size() ? hex_value(text[i + 1]) : -1;
    const int low = high >= 0 ? hex_value(text[i + 2]) : -1;
    if (low >= 0) {
      out += static_cast<char>(high * 16 + low);
      i += 2;
    } else {
      out += text[i];
    }
  }
  return out;
}

std::vector<std::string> read_strings(Tokens& tokens, std::uint64_t count, const std::string& array) {
  std::vector<std::string> values;
  for (std::uint64_t i = 0; i < count; ++i) {
    std::string_view text;
    if (!tokens.line(text))
      tokens.fail_here("file ends before all " + std::to_string(count) + " strings of '" + array + "' are read");
    values.push_back(decoded(trimmed(text)));
  }
  return values;
}

void skip_values(Tokens& tokens, std::string_view type, std::uint64_t count, const std::string& array) {
  if (is_string_type(type)) {
    read_strings(tokens, count, array);
    return;
  }
  std::string_view word;
  for (std::uint64_t i = 0; i < count; ++i)
    if (!tokens.next(word))
      tokens.fail_here("file ends before all " + std::to_string(count) + " values of '" + array + "' are read");
}

// A METADATA block (VTK 8 and later) follows an array and ends at an empty line.
void skip_metadata(Tokens& tokens) {
  std::string_view text;
  while (tokens.line(text))
    if (trimmed(text).empty()) return;
}

void skip_metadata_if_any(Tokens& tokens) {
  std::string_view next;
  if (tokens.peek(next) && is_keyword(next, "metadata")) {
    tokens.next(next);
    skip_metadata(tokens);
  }
}

std::vector<long long> read_part_values(Tokens& tokens, std::uint64_t count) {
  std::vector<long long> values;
  values.reserve(std::min<std::uint64_t>(count, tokens.bytes_left() / 2));
  for (std::uint64_t i = 0; i < count; ++i) {
    const double v = tokens.number("'part' of cell", i);
    if (!(v >= std::numeric_limits<int>::min() && v <= std::numeric_limits<int>::max()) || std::floor(v) != v)
      tokens.fail_here("'part' of cell " + std::to_string(i) + " is not a whole number in range");
    values.push_back(static_cast<long long>(v));
  }
  return values;
}

void keep_parts(Tokens& tokens, Dataset& data, std::vector<long long> values) {
  if (data.has_parts) tokens.fail_here("a second cell array named 'part'");
  data.has_parts = true;
  data.part_of_cell = std::move(values);
}

// Checks one point index and returns it; indices read before POINTS are checked at the end.
std::uint32_t point_index(Tokens& tokens, Dataset& data, const std::string& what) {
  const auto index = static_cast<std::uint64_t>(tokens.integer(what.c_str(), 0, max_count));
  if (data.has_points && index >= data.points.size())
    tokens.fail_here("point index " + std::to_string(index) + " out of range (" + std::to_string(data.points.size()) +
                     " points)");
  if (index >= data.largest_index) {
    data.largest_index = index;
    data.largest_index_line = tokens.line_number();
  }
  return static_cast<std::uint32_t>(index);
}

// "KEYWORD n size" then n counted cells, or (version 5) "KEYWORD offsets connectivity" then the
// OFFSETS and CONNECTIVITY arrays.
Cells read_cells(Tokens& tokens, Dataset& data, const std::string& section, std::size_t min_corners) {
  const std::size_t header_line = tokens.line_number();
  const std::string index_name = section + " point index", size_name = section + " cell size";
  const long long first = tokens.integer((section + " cell count").c_str(), 0, max_count);
  const long long second = tokens.integer((section + " size").c_str(), 0, std::numeric_limits<long long>::max());
  Cells cells;
  const auto too_few = [&](std::size_t cell, std::size_t corners) {
    tokens.fail_here(section + " cell " + std::to_string(cell) + " has " + std::to_string(corners) +
                     " points, needs at least " + std::to_string(min_corners));
  };
  std::string_view next;
  if (tokens.peek(next) && is_keyword(next, "offsets")) {
    tokens.next(next);
    tokens.word("OFFSETS type");
    const long long connectivity = second;
    for (long long i = 0; i < first; ++i) {
      const auto offset = static_cast<std::size_t>(tokens.integer("offset", 0, connectivity));
      if (i == 0 && offset != 0) tokens.fail_here("the first offset is " + std::to_string(offset) + ", expected 0");
      if (i > 0) {
        if (offset < cells.offsets.back()) tokens.fail_here("offsets decrease at offset " + std::to_string(i));
        if (offset - cells.offsets.back() < min_corners)
          too_few(static_cast<std::size_t>(i - 1), offset - cells.offsets.back());
        cells.offsets.push_back(offset);
      }
    }
    if (first > 0 && cells.offsets.back() != static_cast<std::size_t>(connectivity))
      tokens.fail_here("the last offset is " + std::to_string(cells.offsets.back()) + ", expected " +
                       std::to_string(connectivity));
    if (!is_keyword(tokens.word("CONNECTIVITY"), "connectivity"))
      tokens.fail_here("expected CONNECTIVITY after the offsets of " + section);
    tokens.word("CONNECTIVITY type");
    cells.connectivity.reserve(std::min<std::uint64_t>(connectivity, tokens.bytes_left() / 2));
    for (long long i = 0; i < connectivity; ++i) cells.connectivity.push_back(point_index(tokens, data, index_name));
    return cells;
  }
  cells.offsets.reserve(std::min<std::uint64_t>(first, tokens.bytes_left() / 2) + 1);
  cells.connectivity.reserve(std::min<std::uint64_t>(second, tokens.bytes_left() / 2));
  for (long long i = 0; i < first; ++i) {
    const auto corners = static_cast<std::size_t>(tokens.integer(size_name.c_str(), 0, max_count));
    if (corners < min_corners) too_few(static_cast<std::size_t>(i), corners);
    for (std::size_t k = 0; k < corners; ++k) cells.connectivity.push_back(point_index(tokens, data, index_name));
    cells.offsets.push_back(cells.connectivity.size());
  }
  const auto values = static_cast<unsigned long long>(cells.connectivity.size() + cells.count());
  if (values != static_cast<unsigned long long>(second))
    tokens.fail_at(header_line, section + " declares " + std::to_string(second) +
                                    " values, its cells hold " + std::to_string(values));
  return cells;
}

void read_points(Tokens& tokens, Dataset& data) {
  if (data.has_points) tokens.fail_here("a second POINTS section");
  const long long count = tokens.integer("point count", 0, max_count);
  tokens.word("POINTS type");
  data.points.reserve(std::min<std::uint64_t>(count, tokens.bytes_left() / 6));
  for (long long i = 0; i < count; ++i) {
    Vec3 p;
    for (int axis = 0; axis < 3; ++axis) p[axis] = tokens.number("point", static_cast<std::uint64_t>(i));
    if (!p.allFinite()) tokens.fail_here("point " + std::to_string(i) + " has a non-finite coordinate");
    data.points.push_back(p);
  }
  data.has_points = true;
}

// "FIELD name n" and n arrays "name components tuples type" with their values. The dataset's
// own field may name the parts ("part_names"); a cell data field may split them ("part", one
// value per cell: `cell_count`).
void read_field(Tokens& tokens, Dataset& data, Section section, std::uint64_t cell_count) {
  tokens.word("FIELD name");
  const long long arrays = tokens.integer("FIELD array count", 0, max_count);
  for (long long a = 0; a < arrays; ++a) {
    const std::string name = decoded(tokens.word("FIELD array name"));
    const std::string shown = "'" + name + "'";
    const long long components = tokens.integer(("component count of " + shown).c_str(), 0, max_count);
    const long long tuples = tokens.integer(("tuple count of " + shown).c_str(), 0, max_count);
    const std::string_view type = tokens.word(("type of " + shown).c_str());
    const auto values = static_cast<std::uint64_t>(components) * static_cast<std::uint64_t>(tuples);
    if (section == Section::dataset && name == names_array && is_string_type(type) && components == 1) {
      data.part_names = read_strings(tokens, values, name);
    } else if (section == Section::cell_data && name == part_array && components == 1 && !is_string_type(type)) {
      if (static_cast<std::uint64_t>(tuples) != cell_count)
        tokens.fail_here("'part' has " + std::to_string(tuples) + " values for " + std::to_string(cell_count) +
                         " cells of CELL_DATA");
      keep_parts(tokens, data, read_part_values(tokens, values));
    } else {
      skip_values(tokens, type, values, name);
    }
    skip_metadata_if_any(tokens);
  }
}

// One attribute of POINT_DATA or CELL_DATA (the keyword already read); `count` values per
// component. Only the cell scalar "part" is kept.
void read_attribute(Tokens& tokens, Dataset& data, const std::string& keyword, Section section, std::uint64_t count) {
  assert(section != Section::dataset);
  if (keyword == "field") return read_field(tokens, data, section, count);
  if (keyword == "lookup_table") {  // a colour table: name, size, then 4 values per entry
    tokens.word("LOOKUP_TABLE name");
    const long long size = tokens.integer("LOOKUP_TABLE size", 0, max_count);
    return skip_values(tokens, "float", 4 * static_cast<std::uint64_t>(size), "LOOKUP_TABLE");
  }
  std::string shown = keyword;  // upper case, as in the file format's documentation
  for (char& c : shown) c = static_cast<char>(c >= 'a' && c <= 'z' ? c - 'a' + 'A' : c);
  const std::string name = decoded(tokens.word((shown + " name").c_str()));
  std::uint64_t components = 1;
  std::string type = "float";
  if (keyword == "scalars") {
    type = lower(tokens.word("SCALARS type"));
    std::string_view next;
    long long optional_components = 0;
    if (tokens.peek(next) && parse_integer(next, optional_components))
      components = static_cast<std::uint64_t>(tokens.integer("SCALARS component count", 1, 4));
    if (tokens.peek(next) && is_keyword(next, "lookup_table")) {
      tokens.next(next);
      tokens.word("LOOKUP_TABLE name");
    }
    if (section == Section::cell_data && name == part_array && components == 1)
      return keep_parts(tokens, data, read_part_values(tokens, count));
  } else if (keyword == "color_scalars") {
    components = static_cast<std::uint64_t>(tokens.integer("COLOR_SCALARS component count", 1, 4));
  } else if (keyword == "vectors" || keyword == "normals") {
    type = lower(tokens.word((shown + " type").c_str()));
    components = 3;
  } else if (keyword == "tensors" || keyword == "tensors6") {
    type = lower(tokens.word("TENSORS type"));
    components = keyword == "tensors" ? 9 : 6;
  } else if (keyword == "texture_coordinates") {
    components = static_cast<std::uint64_t>(tokens.integer("TEXTURE_COORDINATES dimension", 1, 3));
    type = lower(tokens.word("TEXTURE_COORDINATES type"));
  } else if (keyword == "global_ids" || keyword == "pedigree_ids") {
    type = lower(tokens.word((shown + " type").c_str()));
  } else {
    assert(false && "not an attribute keyword");
  }
  skip_values(tokens, type, components * count, name);
}

bool is_attribute_keyword(const std::string& keyword) {
  static const char* const keywords[] = {"scalars", "color_scalars", "lookup_table", "vectors", "normals",
                                         "tensors", "tensors6", "texture_coordinates", "global_ids",
                                         "pedigree_ids", "field"};
  for (const char* k : keywords)
    if (keyword == k) return true;
  return false;
}

void read_header(const Source& source, LineReader& lines) {
  std::string_view line;
  if (!lines.next(line) || lower(trimmed(line)).rfind("# vtk datafile", 0) != 0)
    fail(source, 1, "not a legacy VTK file: the first line is not '# vtk DataFile Version ...'");
  if (!lines.next(line)) fail(source, 1, "file ends after the first line (no title and format)");
  // Line 2 is a free title.
  if (!lines.next(line)) fail(source, 2, "file ends before the ASCII / BINARY line");
  const std::string format = lower(trimmed(line));
  if (format == "binary") fail(source, 3, "binary VTK files are not supported (only ASCII)");
  if (format != "ascii") fail(source, 3, "expected ASCII or BINARY, found " + quoted(trimmed(line)));
}

// Fan-triangulated polygons and decomposed strips, grouped by the part of their cell.
std::vector<IndexedGroup> grouped_triangles(const Source& source, const Dataset& data) {
  const std::size_t first_polygon = data.vertex_cells + data.line_cells;
  const std::size_t first_strip = first_polygon + data.polygons.count();
  std::map<long long, IndexedGroup> groups;
  auto group_of = [&](std::size_t cell) -> IndexedGroup& {
    const long long part = data.has_parts ? data.part_of_cell[cell] : 0;
    IndexedGroup& group = groups[part];
    if (group.name.empty()) {
      if (!data.has_parts)
        group.name = source.stem;
      else if (part >= 0 && static_cast<std::size_t>(part) < data.part_names.size() &&
               !data.part_names[static_cast<std::size_t>(part)].empty())
        group.name = data.part_names[static_cast<std::size_t>(part)];
      else
        group.name = "part_" + std::to_string(part);
    }
    return group;
  };
  std::vector<std::uint32_t> corners;
  for (std::size_t i = 0; i < data.polygons.count(); ++i) {
    corners.assign(data.polygons.connectivity.begin() + static_cast<std::ptrdiff_t>(data.polygons.offsets[i]),
                   data.polygons.connectivity.begin() + static_cast<std::ptrdiff_t>(data.polygons.offsets[i + 1]));
    add_polygon(group_of(first_polygon + i), corners);
  }
  for (std::size_t i = 0; i < data.strips.count(); ++i) {
    IndexedGroup& group = group_of(first_strip + i);
    const std::uint32_t* c = data.strips.connectivity.data() + data.strips.offsets[i];
    const std::size_t corners_in_strip = data.strips.offsets[i + 1] - data.strips.offsets[i];
    // Every other triangle of a strip is flipped so that all share the first one's orientation.
    for (std::size_t t = 0; t + 2 < corners_in_strip; ++t)
      group.triangles.push_back(t % 2 == 0 ? std::array<std::uint32_t, 3>{c[t], c[t + 1], c[t + 2]}
                                           : std::array<std::uint32_t, 3>{c[t + 1], c[t], c[t + 2]});
  }
  std::vector<IndexedGroup> ordered;
  for (auto& entry : groups) ordered.push_back(std::move(entry.second));
  return ordered;
}

}  // namespace

std::vector<NamedMesh> read_vtk(const Source& source) {
  if (source.bytes.empty()) fail(source, 0, "empty file");
  LineReader lines(source.bytes);
  read_header(source, lines);
  Tokens tokens(source, lines);
  std::string_view word;
  if (!tokens.next(word) || !is_keyword(word, "dataset")) tokens.fail_here("expected 'DATASET POLYDATA'");
  const std::string_view kind = tokens.word("dataset type");
  if (!is_keyword(kind, "polydata"))
    tokens.fail_here("dataset type " + quoted(kind) + " is not supported (only POLYDATA)");

  Dataset data;
  Section section = Section::dataset;
  std::uint64_t attribute_count = 0;  // values per component in the current POINT_DATA / CELL_DATA
  std::size_t cell_data_line = 0;
  std::uint64_t cell_data_count = 0;
  while (tokens.next(word)) {
    const std::string keyword = lower(word);
    if (keyword == "metadata") {
      skip_metadata(tokens);
    } else if (keyword == "field" && section == Section::dataset) {
      read_field(tokens, data, section, 0);
    } else if (keyword == "points") {
      read_points(tokens, data);
    } else if (keyword == "vertices") {
      data.vertex_cells += read_cells(tokens, data, "VERTICES", 1).count();
    } else if (keyword == "lines") {
      data.line_cells += read_cells(tokens, data, "LINES", 2).count();
    } else if (keyword == "polygons" || keyword == "triangle_strips") {
      const bool strips = keyword == "triangle_strips";
      Cells& into = strips ? data.strips : data.polygons;
      const std::string section_name = strips ? "TRIANGLE_STRIPS" : "POLYGONS";
      if (into.count() > 0) tokens.fail_here("a second " + section_name + " section");
      into = read_cells(tokens, data, section_name, 3);
    } else if (keyword == "point_data" || keyword == "cell_data") {
      section = keyword == "cell_data" ? Section::cell_data : Section::point_data;
      attribute_count = static_cast<std::uint64_t>(
          tokens.integer(section == Section::cell_data ? "CELL_DATA count" : "POINT_DATA count", 0, max_count));
      if (section == Section::cell_data) {
        cell_data_line = tokens.line_number();
        cell_data_count = attribute_count;
      }
    } else if (is_attribute_keyword(keyword)) {
      if (section == Section::dataset) tokens.fail_here(quoted(word) + " before POINT_DATA or CELL_DATA");
      read_attribute(tokens, data, keyword, section, attribute_count);
    } else {
      tokens.fail_here("unknown keyword " + quoted(word));
    }
  }

  const std::size_t cells = data.vertex_cells + data.line_cells + data.polygons.count() + data.strips.count();
  if (data.polygons.count() + data.strips.count() > 0 && !data.has_points)
    fail(source, 0, "the file has polygons but no POINTS");
  if (data.largest_index_line > 0 && data.largest_index >= data.points.size())
    fail(source, data.largest_index_line, "point index " + std::to_string(data.largest_index) + " out of range (" +
                                              std::to_string(data.points.size()) + " points)");
  if (data.has_parts && cell_data_count != cells)
    fail(source, cell_data_line, "CELL_DATA " + std::to_string(cell_data_count) + " for " + std::to_string(cells) +
                                     " cells");
  return split_groups(source, data.points, grouped_triangles(source, data));
}

void write_vtk(std::ostream& out, const std::vector<NamedMesh>& parts) {
  std::size_t vertex_count = 0, triangle_count = 0;
  for (const NamedMesh& part : parts) {
    vertex_count += part.mesh.vertices.size();
    triangle_count += part.mesh.triangles.size();
  }
  out << "# vtk DataFile Version 3.0\nwritten by bitsim: " << parts.size() << (parts.size() == 1 ? " part" : " parts")
      << "\nASCII\nDATASET POLYDATA\n";
  if (!parts.empty()) {
    out << "FIELD FieldData 1\n" << names_array << " 1 " << parts.size() << " string\n";
    for (std::size_t i = 0; i < parts.size(); ++i) out << encoded(name_for_file(parts[i], i)) << '\n';
  }
  out << "POINTS " << vertex_count << " double\n";
  for (const NamedMesh& part : parts) {
    for (const Vec3& v : part.mesh.vertices) {
      put_point(out, v);
      out << '\n';
    }
  }
  out << "POLYGONS " << triangle_count << ' ' << 4 * triangle_count << '\n';
  std::size_t first_vertex = 0;
  for (const NamedMesh& part : parts) {
    for (const auto& t : part.mesh.triangles)
      out << "3 " << first_vertex + t[0] << ' ' << first_vertex + t[1] << ' ' << first_vertex + t[2] << '\n';
    first_vertex += part.mesh.vertices.size();
  }
  out << "CELL_DATA " << triangle_count << "\nSCALARS " << part_array << " int 1\nLOOKUP_TABLE default\n";
  for (std::size_t i = 0; i < parts.size(); ++i)
    for (std::size_t t = 0; t < parts[i].mesh.triangles.size(); ++t) out << i << '\n';
}

}  // namespace bitsim::core::mesh_formats
