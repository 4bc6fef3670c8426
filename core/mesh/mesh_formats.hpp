#pragma once
/// @file mesh_formats.hpp
/// @brief Internal to core/mesh_*.cpp: the per-format readers and writers (STL, OBJ, PLY,
/// VTK) behind read_mesh_file / write_mesh_file (mesh_io.hpp), and the parsing helpers they
/// share. Other code uses mesh_io.hpp.

#include <array>
#include <cstdint>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include "core/mesh/mesh.hpp"
#include "core/mesh/mesh_io.hpp"

namespace bitsim::core::mesh_formats {

/// The file a reader parses.
struct Source {
  std::string path;        ///< as the user gave it; starts every error message
  std::string stem;        ///< file name without folder and extension; names unnamed meshes
  std::string_view bytes;  ///< the whole file
};

/// Throws InputError "<path>:<line>: <what>", or "<path>: <what>" when `line` is 0.
[[noreturn]] void fail(const Source& source, std::size_t line, const std::string& what);

// Readers: the meshes of `source.bytes`; throw InputError (through `fail`) on any defect.
std::vector<NamedMesh> read_stl(const Source& source);
std::vector<NamedMesh> read_obj(const Source& source);
std::vector<NamedMesh> read_ply(const Source& source);
std::vector<NamedMesh> read_vtk(const Source& source);

// Writers: the whole file to `out` (opened in binary mode). Parts' triangles index their vertices.
void write_stl_ascii(std::ostream& out, const std::vector<NamedMesh>& parts);
void write_stl_binary(std::ostream& out, const std::vector<NamedMesh>& parts);
void write_obj(std::ostream& out, const std::vector<NamedMesh>& parts);
/// PLY faces carry `part`, and `red green blue` when `face_colours` holds one per triangle.
void write_ply(std::ostream& out, const std::vector<NamedMesh>& parts, bool ascii, const std::vector<Rgb>& face_colours);
void write_vtk(std::ostream& out, const std::vector<NamedMesh>& parts);
/// VTK XML PolyData (.vtp, ASCII): one Piece holding every part, the cell array `part` giving each
/// triangle's part and the field array `part_names` their names (as write_vtk), then
/// `cell_arrays` (one value per triangle of all parts, in their order; checked by the caller).
void write_vtp(std::ostream& out, const std::vector<NamedMesh>& parts, const std::vector<CellArray>& cell_arrays);
/// What write_vtp wrote (mesh_io.hpp, read_vtp_file).
VtpContents read_vtp(const Source& source);

/// The VTK formats' names for a part's name (a dataset field array of strings) and for the part
/// of each cell (a cell array).
constexpr const char* part_names_array = "part_names";
constexpr const char* part_cell_array = "part";

// ---- text ---------------------------------------------------------------------------------

/// Splits text into lines ending in "\n" or "\r\n" (the last line may lack its terminator).
class LineReader {
public:
  explicit LineReader(std::string_view text, std::size_t start = 0) : text_(text), next_(start) {}
  /// The next line without its terminator; false at the end of the text.
  bool next(std::string_view& line);
  std::size_t line_number() const { return line_number_; }  ///< 1-based, of the line last read
  std::size_t offset() const { return next_; }              ///< byte just after the line last read

private:
  std::string_view text_;
  std::size_t next_ = 0;
  std::size_t line_number_ = 0;
};

/// Walks the blank-separated words of one line.
class Words {
public:
  explicit Words(std::string_view line) : rest_(line) {}
  /// The next word; false when only blanks are left.
  bool next(std::string_view& word);
  /// The rest of the line with surrounding blanks trimmed (e.g. a name with spaces).
  std::string_view rest() const;

private:
  std::string_view rest_;
};

std::string_view trimmed(std::string_view text);
/// Case-insensitive comparison with a lower-case keyword.
bool is_keyword(std::string_view word, std::string_view lower_case_keyword);
/// The whole of `word` as a decimal number ("nan" and "inf" parse; callers check finiteness).
bool parse_number(std::string_view word, double& value);
/// The whole of `word` as a decimal integer.
bool parse_integer(std::string_view word, long long& value);
/// `word` quoted for an error message: shortened, unprintable bytes shown as '?'.
std::string quoted(std::string_view word);

/// Writes `value` as the shortest decimal that reads back as the same double.
void put_number(std::ostream& out, double value);
/// Writes "x y z", each as put_number does.
void put_point(std::ostream& out, const Vec3& point);
/// A part name as it can stand on one line of a file (see write_mesh_file).
std::string name_for_file(const NamedMesh& part, std::size_t index);

// ---- binary -------------------------------------------------------------------------------

enum class ByteOrder { little, big };

/// The unsigned integer of `size` (1..8) bytes at `bytes`, in `order`, whatever the host order.
std::uint64_t load_unsigned(const char* bytes, std::size_t size, ByteOrder order);
float load_float32(const char* bytes, ByteOrder order);
double load_float64(const char* bytes, ByteOrder order);
/// Writes the low `size` bytes of `value`, little endian.
void put_unsigned_le(std::ostream& out, std::uint64_t value, std::size_t size);
void put_float32_le(std::ostream& out, float value);
void put_float64_le(std::ostream& out, double value);

// ---- grouping -----------------------------------------------------------------------------

/// Triangles of one named group, indexing a vertex array shared by the whole file (OBJ, PLY).
struct IndexedGroup {
  std::string name;
  std::vector<std::array<std::uint32_t, 3>> triangles;
};

/// Fan-triangulates the polygon `corners` (>= 3 indices) into `group`.
void add_polygon(IndexedGroup& group, const std::vector<std::uint32_t>& corners);

/// One NamedMesh per group with triangles, each holding only the vertices it uses (in their
/// file order). Throws (through `fail`) when no group has a triangle.
std::vector<NamedMesh> split_groups(const Source& source, const std::vector<Vec3>& vertices,
                                    const std::vector<IndexedGroup>& groups);

/// `meshes` without the empty ones. Throws (through `fail`) when none is left.
std::vector<NamedMesh> non_empty(const Source& source, std::vector<NamedMesh> meshes);

}  // namespace bitsim::core::mesh_formats
