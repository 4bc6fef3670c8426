// Fuzz target: a bit file (bit.file). The input is the JSON; beside it lies bit.obj, a valid
// one-cutter bit whose groups the corpus names, so that mutations reach the parts' checks
// (roles, cutters, face centres, meshes) and not only the JSON.
#include <fstream>
#include <iterator>
#include <string>

#include "core/bit/bit_file.hpp"
#include "fuzz_input.hpp"

namespace {

void place_bit_mesh() {
  std::ifstream in(BITSIM_FUZZ_BIT_MESH, std::ios::binary);
  const std::string mesh((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (mesh.empty()) {
    std::fprintf(stderr, "fuzz: cannot read %s\n", BITSIM_FUZZ_BIT_MESH);
    std::abort();
  }
  bitsim::fuzz::write_scratch_file("bit.obj", reinterpret_cast<const std::uint8_t*>(mesh.data()), mesh.size());
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const bool placed = (place_bit_mesh(), true);
  (void)placed;
  const std::string path = bitsim::fuzz::write_scratch_file("bit.json", data, size);
  bitsim::fuzz::expect_clean([&] { (void)bitsim::core::read_bit_file(path); });
  return 0;
}
