// Fuzz target: one mesh reader, chosen at build time by BITSIM_FUZZ_MESH_EXTENSION (".stl",
// ".obj", ".ply", ".vtk" through read_mesh_file; ".vtp" through read_vtp_file). The input is
// the whole file.
#include <string>

#include "core/mesh/mesh_io.hpp"
#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string extension = BITSIM_FUZZ_MESH_EXTENSION;
  const std::string path = bitsim::fuzz::write_scratch_file("mesh" + extension, data, size);
  bitsim::fuzz::expect_clean([&] {
    if (extension == ".vtp")
      (void)bitsim::core::read_vtp_file(path);
    else
      (void)bitsim::core::read_mesh_file(path);
  });
  return 0;
}
