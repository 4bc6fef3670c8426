// Fuzz target: a table motion's CSV (motion.type = table). The input is the whole file.
#include "core/motion/motion.hpp"
#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = bitsim::fuzz::write_scratch_file("table.csv", data, size);
  bitsim::fuzz::expect_clean([&] { (void)bitsim::core::read_pose_table(path); });
  return 0;
}
