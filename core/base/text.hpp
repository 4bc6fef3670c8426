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

/// `text` as a one-line message can show it: bytes other than printable ASCII as \xNN, and no
/// more than 60 characters of it (then "...").
std::string printable(const std::string& text);

}  // namespace bitsim::core
