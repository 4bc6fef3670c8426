#pragma once
/// @file json_text.hpp
/// @brief Reading JSON a user wrote (configs, bit files, sweep definitions, --set values, cases
/// cells) by one set of rules, every failure an InputError that says where:
/// "<where>:<line>:<column>: <what>".
///
/// The rules: comments (// and /* */) are allowed, as editors of JSON-with-comments write them;
/// a key given twice in one object is refused (which one was meant cannot be known); a number
/// beyond the range of a double is refused; nesting deeper than `max_json_depth` is refused
/// before the text is parsed (the parser and every copy of a document recurse once a level, and
/// no bitsim file is nested more than a few levels).

#include <optional>
#include <string>

#include <nlohmann/json.hpp>

namespace bitsim::core {

constexpr int max_json_depth = 64;

/// The JSON document `text`, read from `where` (a file's path, or "--set KEY=VALUE").
/// @throw InputError "<where>:<line>:<column>: <what>" for text that is not JSON by the rules.
nlohmann::json parse_json_text(const std::string& text, const std::string& where);

/// The JSON value `text` where it is one; nullopt where it is plain text (a --set value or a cases
/// cell that is a word). JSON that breaks the rules (nested too deep, a key twice, a number out
/// of range) is an InputError, not text.
std::optional<nlohmann::json> parse_json_value(const std::string& text, const std::string& where);

/// "<line>:<column>" (1-based) of byte `byte` of `text`.
std::string line_and_column(const std::string& text, std::size_t byte);

}  // namespace bitsim::core
