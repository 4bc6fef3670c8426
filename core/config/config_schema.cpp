#include "core/config/config_schema.hpp"

#include <cmath>
#include <sstream>

#include "core/base/text.hpp"
#include "core/config/config_keys.hpp"

namespace bitsim::core {
namespace {

using nlohmann::json;

std::vector<KeySpec> build_schema() {
  std::vector<KeySpec> keys;
  for (const config_fields::Field<Config>& f : config_fields::config_table()) {
    keys.push_back(f.spec);
    for (KeySpec entry : f.entries) {
      entry.path = f.spec.path + "[]." + entry.path;
      keys.push_back(entry);
    }
  }
  return keys;
}

std::string format_default(const KeySpec& k) {
  if (k.default_value.is_null()) return k.default_text;
  if (k.default_value.is_string()) {
    const auto s = k.default_value.get<std::string>();
    return s.empty() ? "none" : "`" + s + "`";
  }
  if (k.default_value.is_array()) return "[]";
  std::ostringstream out;
  out << k.default_value.get<double>();
  return out.str();
}

}  // namespace

std::string Range::describe() const {
  const bool has_lo = std::isfinite(lo), has_hi = std::isfinite(hi);
  if (has_lo && has_hi) {
    return std::string(lo_open ? "(" : "[") + format_number(lo) + ", " + format_number(hi) + (hi_open ? ")" : "]");
  }
  if (has_lo) return std::string(lo_open ? "> " : ">= ") + format_number(lo);
  if (has_hi) return std::string(hi_open ? "< " : "<= ") + format_number(hi);
  return "";
}

const std::vector<KeySpec>& config_schema() {
  static const std::vector<KeySpec> keys = build_schema();
  return keys;
}

const KeySpec* find_key(const std::string& path) {
  for (const KeySpec& k : config_schema())
    if (k.path == path) return &k;
  return nullptr;
}

std::string config_reference_markdown() {
  std::ostringstream out;
  out << "| key | default | unit | range | meaning |\n|---|---|---|---|---|\n";
  for (const KeySpec& k : config_schema()) {
    std::string unit, range = k.range.describe();
    if (k.kind == ValueKind::quantity) unit = config_unit(k.quantity);
    if (k.kind == ValueKind::choice) {
      for (const auto& c : k.choices) range += (range.empty() ? "" : ", ") + std::string("`") + c + "`";
    }
    const std::string def = format_default(k);
    out << "| `" << k.path << "` | " << def << " | " << unit << " | " << range << " | " << k.doc << " |\n";
  }
  return out.str();
}

std::string units_reference_markdown() {
  std::ostringstream out;
  out << "| quantity | unit of a bare number (configs and results) | also accepted in a string |\n|---|---|---|\n";
  for (const Quantity q : all_quantities()) {
    const std::vector<std::string> units = known_units(q);
    std::string others;
    for (std::size_t i = 1; i < units.size(); ++i) others += (i > 1 ? ", " : "") + std::string("`") + units[i] + "`";
    out << "| " << to_string(q) << " | `" << units.front() << "` | " << others << " |\n";
  }
  return out.str();
}

}  // namespace bitsim::core
