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

// The units a string may give `q` in besides its config unit (known_units' first), joined by ", ",
// each between `quote`s.
std::string other_units(Quantity q, const std::string& quote) {
  const std::vector<std::string> units = known_units(q);
  std::string others;
  for (std::size_t i = 1; i < units.size(); ++i) others += (i > 1 ? ", " : "") + quote + units[i] + quote;
  return others;
}

using ordered_json = nlohmann::ordered_json;

ordered_json object_schema(const std::string& description) {
  return {{"type", {"object", "null"}}, {"description", description}, {"additionalProperties", false},
          {"properties", ordered_json::object()}};
}

ordered_json value_schema(const KeySpec& k) {
  ordered_json s;
  std::string description = k.doc;
  switch (k.kind) {
    case ValueKind::quantity: {
      s["type"] = {"number", "string", "null"};
      description += std::string(" (") + config_unit(k.quantity) + "; or a string with a unit: " +
                     other_units(k.quantity, "") + ")";
      break;
    }
    case ValueKind::number: s["type"] = {"number", "null"}; break;
    case ValueKind::integer: s["type"] = {"integer", "null"}; break;
    case ValueKind::text: s["type"] = {"string", "null"}; break;
    case ValueKind::choice: {
      ordered_json choices = k.choices;
      choices.push_back(nullptr);
      s["enum"] = choices;
      break;
    }
    case ValueKind::list:
      s["type"] = {"array", "null"};
      s["items"] = object_schema("an entry of " + k.path);
      s["items"]["type"] = "object";
      break;
  }
  if (k.kind == ValueKind::quantity || k.kind == ValueKind::number || k.kind == ValueKind::integer) {
    if (std::isfinite(k.range.lo)) s[k.range.lo_open ? "exclusiveMinimum" : "minimum"] = k.range.lo;
    if (std::isfinite(k.range.hi)) s[k.range.hi_open ? "exclusiveMaximum" : "maximum"] = k.range.hi;
  }
  if (!k.default_value.is_null()) s["default"] = k.default_value;
  s["description"] = description;
  return s;
}

}  // namespace

ordered_json config_json_schema() {
  ordered_json root = {{"$schema", "http://json-schema.org/draft-07/schema#"}, {"title", "bitsim config"}};
  root.update(object_schema("A bitsim case (docs/config-reference.md); every key is optional."));
  root["type"] = "object";
  for (const KeySpec& k : config_schema()) {
    ordered_json* node = &root;
    std::string rest = k.path;
    for (std::size_t dot; (dot = rest.find('.')) != std::string::npos; rest = rest.substr(dot + 1)) {
      const std::string segment = rest.substr(0, dot);
      const bool entry = segment.size() > 2 && segment.compare(segment.size() - 2, 2, "[]") == 0;
      const std::string name = entry ? segment.substr(0, segment.size() - 2) : segment;
      ordered_json& properties = (*node)["properties"];
      if (!properties.contains(name)) properties[name] = object_schema("the " + name + " section");
      node = entry ? &properties[name]["items"] : &properties[name];
    }
    (*node)["properties"][rest] = value_schema(k);
  }
  return root;
}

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
    out << "| " << to_string(q) << " | `" << config_unit(q) << "` | " << other_units(q, "`") << " |\n";
  }
  return out.str();
}

}  // namespace bitsim::core
