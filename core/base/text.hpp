#pragma once
/// @file text.hpp
/// @brief Small text helpers shared by the readers and the command line.

#include <string>

namespace bitsim::core {

/// `text` with ASCII letters in lower case (locale-independent).
std::string lower_case(std::string text);

/// The extension of `path` with its dot, in lower case ("" for none): "Bit.STL" -> ".stl".
std::string lower_case_extension(const std::string& path);

/// A number as error messages show it: up to 6 significant digits, no trailing zeros.
std::string format_number(double value);

}  // namespace bitsim::core
