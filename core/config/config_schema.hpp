#pragma once
/// @file config_schema.hpp
/// @brief What is known of every config key: its kind, unit, default, range and meaning, read
/// off the key table (config_keys.cpp). config.cpp validates against it, and `bitsim config
/// --reference` prints it as docs/config-reference.md (a test keeps the two identical).

#include <limits>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/base/units.hpp"

namespace bitsim::core {

enum class ValueKind {
  quantity,  ///< a number in the config unit of `quantity`, or a string with a unit
  number,    ///< a plain number (dimensionless)
  integer,
  choice,    ///< one of `choices`
  text,      ///< a string (a name or a file path)
  list,      ///< a JSON array whose entries follow the keys "<path>[].*"
};

/// Accepted interval of a numeric key.
struct Range {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false;   ///< lo itself excluded
  bool hi_open = false;   ///< hi itself excluded

  static Range positive() { return {0, std::numeric_limits<double>::infinity(), true, false}; }
  static Range non_negative() { return {0, std::numeric_limits<double>::infinity(), false, false}; }
  static Range closed(double lo, double hi) { return {lo, hi, false, false}; }
  bool contains(double v) const {
    return (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi);
  }
  /// "> 0", ">= 0", "in [0, 90]", "" for unbounded.
  std::string describe() const;
};

struct KeySpec {
  std::string path;            ///< dotted; entries of a list are "<list>[].<key>"
  ValueKind kind = ValueKind::number;
  Quantity quantity = Quantity::length;  ///< for ValueKind::quantity
  nlohmann::json default_value;  ///< in config units; null = taken from elsewhere, as `default_text` says
  std::string default_text;    ///< the default in words, for a default taken from elsewhere
  Range range;
  std::vector<std::string> choices;  ///< for ValueKind::choice
  std::string doc;             ///< one line for the reference
};

/// Every key, in reference order.
const std::vector<KeySpec>& config_schema();

/// The spec for `path` (list indices written "[]"), or nullptr.
const KeySpec* find_key(const std::string& path);

/// The reference table (Markdown) of every key: key, default, unit, range, meaning.
std::string config_reference_markdown();

/// A JSON Schema (draft-07) of a config file, made from the same table: every section and key
/// (an unknown one is refused), each value's type, its choices, its range (a bare number is in
/// the key's config unit; a string with a unit is left to bitsim to check), its default and
/// meaning. `null` is allowed wherever bitsim takes it as the key not given.
nlohmann::ordered_json config_json_schema();

/// The table (Markdown) of every quantity's config unit and the other units a config string may
/// give it in.
std::string units_reference_markdown();

}  // namespace bitsim::core
