// read_mesh_file / write_mesh_file: the format from the extension, whole-file reading, and
// writing through a ".partial" file. The formats themselves are in mesh_format_*.cpp.
#include "core/mesh/mesh_io.hpp"

#include "core/base/file_output.hpp"

#include <cerrno>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <system_error>

#include "core/base/error.hpp"
#include "core/base/text.hpp"
#include "core/mesh/mesh_formats.hpp"

namespace bitsim::core {
namespace {

namespace fs = std::filesystem;
using namespace mesh_formats;

enum class Format { stl, obj, ply, vtk };

struct FormatName {
  const char* extension;  // lower case, with the dot
  Format format;
};

// The one list of formats: dispatch, the error message and mesh_file_extensions() read it.
constexpr FormatName formats[] = {
    {".stl", Format::stl}, {".obj", Format::obj}, {".ply", Format::ply}, {".vtk", Format::vtk}};

// ".stl, .obj, .ply or .vtk"
std::string extension_list() {
  std::string out;
  const std::size_t count = std::size(formats);
  for (std::size_t i = 0; i < count; ++i)
    out += std::string(i == 0 ? "" : i + 1 == count ? " or " : ", ") + formats[i].extension;
  return out;
}

Format format_of(const std::string& path) {
  const std::string extension = lower_case_extension(path);
  for (const FormatName& f : formats)
    if (extension == f.extension) return f.format;
  throw InputError(path + ": unknown mesh format " +
                   (extension.empty() ? std::string("(no extension)") : "'" + extension + "'") +
                   "; expected " + extension_list());
}

std::string system_message() { return std::error_code(errno, std::generic_category()).message(); }

std::string read_whole_file(const std::string& path) {
  std::error_code error;
  if (fs::is_directory(path, error)) throw InputError(path + ": is a directory, not a mesh file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open mesh file: " + system_message());
  // One read of the known size: growing a string through stream iterators is several times
  // slower on the hundreds of megabytes an ASCII STL of a bit can take.
  const std::uintmax_t size = fs::file_size(path, error);
  if (error) throw InputError(path + ": cannot read mesh file: " + error.message());
  std::string bytes(static_cast<std::size_t>(size), '\0');
  in.read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (static_cast<std::uintmax_t>(in.gcount()) != size)
    throw InputError(path + ": cannot read mesh file: it changed size while being read");
  return bytes;
}

}  // namespace

std::vector<std::string> mesh_file_extensions() {
  std::vector<std::string> out;
  for (const FormatName& f : formats) out.emplace_back(f.extension);
  return out;
}

bool is_mesh_file_path(const std::string& path) {
  const std::string extension = lower_case_extension(path);
  for (const FormatName& f : formats)
    if (extension == f.extension) return true;
  return false;
}

std::vector<NamedMesh> read_mesh_file(const std::string& path) {
  const Format format = format_of(path);
  const std::string bytes = read_whole_file(path);
  const Source source{path, fs::path(path).stem().string(), bytes};
  switch (format) {
    case Format::stl: return read_stl(source);
    case Format::obj: return read_obj(source);
    case Format::ply: return read_ply(source);
    case Format::vtk: return read_vtk(source);
  }
  return {};
}

void write_mesh_file(const std::string& path, const std::vector<NamedMesh>& parts,
                     const MeshWriteOptions& options) {
  const Format format = format_of(path);
  if (!options.ply_face_colours.empty()) {
    std::size_t triangles = 0;
    for (const NamedMesh& part : parts) triangles += part.mesh.triangles.size();
    if (format != Format::ply || options.ply_face_colours.size() != triangles)
      throw RunError(path + ": " + std::to_string(options.ply_face_colours.size()) + " face colours for " +
                     std::to_string(triangles) + " triangles" + (format != Format::ply ? " (PLY only)" : ""));
  }
  const std::string partial = path + ".partial";
  std::ofstream out(partial, std::ios::binary | std::ios::trunc);
  if (!out) throw RunError(path + ": cannot create '" + partial + "': " + system_message());
  switch (format) {
    case Format::stl:
      if (options.binary_stl)
        write_stl_binary(out, parts);
      else
        write_stl_ascii(out, parts);
      break;
    case Format::obj: write_obj(out, parts); break;
    case Format::ply: write_ply(out, parts, options.ascii_ply, options.ply_face_colours); break;
    case Format::vtk: write_vtk(out, parts); break;
  }
  out.close();
  std::error_code error;
  if (!out) {
    const std::string reason = system_message();
    fs::remove(partial, error);
    throw RunError(path + ": writing '" + partial + "' failed: " + reason);
  }
  try {
    core::sync_to_disk(partial);
  } catch (...) {
    fs::remove(partial, error);
    throw;
  }
  fs::rename(partial, path, error);
  if (error) {
    const std::string reason = error.message();
    fs::remove(partial, error);
    throw RunError(path + ": cannot rename '" + partial + "' to it: " + reason);
  }
}

void write_vtp_file(const std::string& path, const std::vector<NamedMesh>& parts,
                    const std::vector<CellArray>& cell_arrays) {
  std::size_t triangles = 0;
  for (const NamedMesh& part : parts) triangles += part.mesh.triangles.size();
  for (const CellArray& array : cell_arrays)
    if (array.values.size() != triangles)
      throw RunError(path + ": cell array " + array.name + " holds " + std::to_string(array.values.size()) +
                     " values for " + std::to_string(triangles) + " triangles");
  write_file_atomically(path, [&](std::ostream& out) { mesh_formats::write_vtp(out, parts, cell_arrays); });
}

VtpContents read_vtp_file(const std::string& path) {
  const std::string bytes = read_whole_file(path);
  return read_vtp({path, fs::path(path).stem().string(), bytes});
}

}  // namespace bitsim::core
