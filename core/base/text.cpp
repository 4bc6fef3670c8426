#include "core/base/text.hpp"

#include <filesystem>
#include <sstream>

namespace bitsim::core {

std::string lower_case(std::string text) {
  for (char& c : text)
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  return text;
}

std::string lower_case_extension(const std::string& path) {
  return lower_case(std::filesystem::path(path).extension().string());
}

std::string format_number(double value) {
  std::ostringstream out;
  out.precision(6);
  out << value;
  return out.str();
}

}  // namespace bitsim::core
