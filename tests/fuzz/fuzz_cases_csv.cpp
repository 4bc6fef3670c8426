// Fuzz target: a sweep's cases file (`bitsim sweep --cases FILE`). The input is the whole file.
#include "core/config/parameter_sets.hpp"
#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = bitsim::fuzz::write_scratch_file("cases.csv", data, size);
  bitsim::fuzz::expect_clean([&] { (void)bitsim::core::case_sets(path); });
  return 0;
}
