// Fuzz target: a config file and its --set overrides, as `bitsim simulate FILE --set ...` reads
// them. The input is the file's text; a line "--set" ends it, and each line after it is one
// override (KEY=VALUE).
#include <string>
#include <string_view>
#include <vector>

#include "core/config/config.hpp"
#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const std::string_view separator = "\n--set\n";
  const std::size_t end = text.find(separator);
  std::vector<std::string> overrides;
  if (end != std::string_view::npos) {
    std::string_view rest = text.substr(end + separator.size());
    while (!rest.empty()) {
      const std::size_t line_end = rest.find('\n');
      overrides.emplace_back(rest.substr(0, line_end));
      rest = line_end == std::string_view::npos ? std::string_view() : rest.substr(line_end + 1);
    }
  }
  const std::size_t file_size = end == std::string_view::npos ? size : end + 1;
  const std::string path = bitsim::fuzz::write_scratch_file("config.json", data, file_size);
  bitsim::fuzz::expect_clean([&] { (void)bitsim::core::load_config(path, overrides); });
  return 0;
}
