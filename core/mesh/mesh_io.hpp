#pragma once
/// @file mesh_io.hpp
/// @brief Reading and writing triangle-mesh files (STL, OBJ, PLY, legacy VTK) with their named
/// parts.
///
/// Coordinates are taken as they are in the file, as mm in the frame the file was written in;
/// no unit or frame conversion happens here. Reading validates the file format only (syntax,
/// indices, finite coordinates); whether a mesh is closed and outward is check_mesh's job
/// (mesh_check.hpp).

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/mesh/mesh.hpp"

namespace bitsim::core {

/// The extensions read_mesh_file and write_mesh_file know, lower case with the dot, in a fixed
/// order: ".stl", ".obj", ".ply", ".vtk".
std::vector<std::string> mesh_file_extensions();

/// True when the extension of `path` (any case) is one of mesh_file_extensions(). Lets a caller
/// refuse an output path before doing the work that would produce the mesh.
bool is_mesh_file_path(const std::string& path);

/// Reads every mesh in `path`, choosing the format from the extension (.stl, .obj, .ply, .vtk,
/// any case). What becomes a separate NamedMesh:
/// - STL: each `solid NAME ... endsolid` block of an ASCII file; a binary file is one mesh.
///   STL stores a triangle soup; it is welded (exact coordinate equality) into an indexed mesh,
///   dropping triangles with two equal corners.
/// - OBJ: each `o` or `g` group (faces before any group form one group); groups with the same
///   name are merged. Polygons are fan-triangulated; negative (relative) indices are allowed.
/// - PLY (ascii, binary little or big endian): faces are split by their integer `part`
///   property when the header names parts with `comment part <index> <name>` lines, in
///   increasing part index; otherwise one mesh. Polygons are fan-triangulated.
/// - VTK (legacy ASCII, DATASET POLYDATA, file version 2 to 5: counted cells or OFFSETS /
///   CONNECTIVITY): POLYGONS (fan-triangulated) and TRIANGLE_STRIPS become triangles;
///   VERTICES and LINES are skipped. Cells are split by the integer cell array `part` (CELL_DATA
///   `SCALARS part <type> 1` or a one-component `FIELD` array named `part`; whole numbers), in
///   increasing part value; without it, one mesh. Part p is named by entry p of the dataset's
///   field array `part_names` (`FIELD FieldData 1` right after `DATASET POLYDATA`, then
///   `part_names 1 <count> string` and one name per line, percent-encoded as VTK writes strings:
///   %20 for a blank), or "part_<p>" when it has none. Other attributes and METADATA blocks are
///   read past; BINARY files and other dataset types are refused.
/// Unnamed meshes are named after the file stem ("bits/gauge.stl" -> "gauge"). OBJ, PLY and VTK
/// meshes hold only the vertices their triangles use, in file order. Groups without triangles
/// are dropped.
/// @throw InputError naming the file (and, for text, the line) when the file is missing,
///        unreadable, of an unknown extension, malformed, truncated, has a non-finite coordinate
///        or an out-of-range index, or holds no triangle at all.
std::vector<NamedMesh> read_mesh_file(const std::string& path);

/// A colour, 0 - 255 per channel.
using Rgb = std::array<std::uint8_t, 3>;

/// Options for write_mesh_file.
struct MeshWriteOptions {
  bool binary_stl = false;  ///< STL: binary (float32; all parts merged, names lost) instead of ASCII
  bool ascii_ply = false;   ///< PLY: ASCII instead of binary little endian
  /// PLY: a colour per triangle of all parts in their order (face properties red, green, blue,
  /// which MeshLab and ParaView show), or none.
  std::vector<Rgb> ply_face_colours;
};

/// Writes `parts` to `path` in the format of its extension, so that read_mesh_file gives the
/// parts back with their names and exact coordinates (except binary STL: one float32 mesh).
/// Parts without triangles are not read back, and OBJ merges parts of the same name.
/// - STL ASCII: one `solid <name>` per part, facet normals computed, shortest round-trip
///   decimal coordinates (exact for doubles).
/// - OBJ: one `o <name>` per part, vertex numbering global over the file.
/// - PLY: vertices of all parts concatenated as doubles, faces carrying `int part`, and one
///   `comment part <i> <name>` header line per part.
/// - VTK: "# vtk DataFile Version 3.0", ASCII POLYDATA: the `part_names` field array (one
///   percent-encoded name per part), POINTS of all parts concatenated (double, shortest
///   round-trip decimals), one 3-point POLYGONS cell per triangle, and CELL_DATA
///   `SCALARS part int 1` holding each triangle's part index (ParaView colours by it).
/// Names are written on one line: line breaks become spaces, surrounding blanks are trimmed,
/// and an empty name becomes "part_<i>".
/// The file is written to "<path>.partial" and renamed to `path` once complete, so an interrupted
/// write never leaves a complete-looking file; an existing file at `path` is replaced.
/// @throw InputError for an unknown extension.
/// @throw RunError naming the file when it cannot be created, written or renamed.
void write_mesh_file(const std::string& path, const std::vector<NamedMesh>& parts,
                     const MeshWriteOptions& options = {});

/// One value per triangle of a list of parts (in the parts' order, each part's in its own), under
/// a name: what ParaView colours a .vtp by.
struct CellArray {
  std::string name;
  std::vector<double> values;
};

/// Writes `parts` as VTK XML PolyData (.vtp, what a ParaView .pvd series indexes), as
/// write_mesh_file writes (atomically, names as there): ASCII, one Piece holding every part's
/// points and triangles, the cell array `part` (each triangle's part index), the field array
/// `part_names` (their names), then `cell_arrays` (Float64).
/// @throw RunError naming the file when it cannot be created, written or renamed, or a cell array
///        does not hold one value per triangle.
void write_vtp_file(const std::string& path, const std::vector<NamedMesh>& parts,
                    const std::vector<CellArray>& cell_arrays = {});

/// A .vtp file's parts and cell arrays (without `part`), as read_vtp_file reads them.
struct VtpContents {
  std::vector<NamedMesh> parts;  ///< each holding only the vertices its triangles use, in file order
  std::vector<CellArray> cell_arrays;
};

/// Reads a .vtp as write_vtp_file writes it (ASCII PolyData of triangles, parts by the `part`
/// cell array, named by `part_names`; every other cell array kept, each of one value per
/// triangle: one of more components is refused), so that bitsim reads back its own .vtp (the
/// report reads bit_rubbing.vtp). Triangles keep their file order
/// within a part; parts come in increasing `part`.
/// @throw InputError naming the file (and line) when it is missing or not such a file.
VtpContents read_vtp_file(const std::string& path);

}  // namespace bitsim::core
