#include "core/config/config.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <set>
#include <sstream>

#include "core/config/config_keys.hpp"
#include "core/config/config_schema.hpp"
#include "core/base/error.hpp"
#include "core/base/json_text.hpp"

namespace bitsim::core {
namespace {

using nlohmann::json;

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> parts;
  std::string cur;
  for (char c : s) {
    if (c == sep) { parts.push_back(cur); cur.clear(); } else cur += c;
  }
  parts.push_back(cur);
  return parts;
}

bool is_index(const std::string& s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
}

// "rock.layers.2.top" -> "rock.layers[].top": the form the schema lists entries of lists in.
std::string schema_path(const std::string& dotted) {
  std::string out;
  for (const auto& part : split(dotted, '.')) {
    if (is_index(part)) { out += "[]"; continue; }
    if (!out.empty()) out += '.';
    out += part;
  }
  return out;
}

bool is_section(const std::string& spath) {
  const std::string prefix = spath + ".";
  for (const KeySpec& k : config_schema())
    if (k.path.rfind(prefix, 0) == 0) return true;
  return false;
}

// Edit distance where swapping two neighbouring letters (the commonest typo: "rmp") costs
// half of an insertion, deletion or substitution (optimal string alignment, weights 2 and 1).
std::size_t edit_distance(const std::string& a, const std::string& b) {
  const std::size_t n = a.size(), m = b.size();
  std::vector<std::vector<std::size_t>> d(n + 1, std::vector<std::size_t>(m + 1));
  for (std::size_t i = 0; i <= n; ++i) d[i][0] = 2 * i;
  for (std::size_t j = 0; j <= m; ++j) d[0][j] = 2 * j;
  for (std::size_t i = 1; i <= n; ++i)
    for (std::size_t j = 1; j <= m; ++j) {
      d[i][j] = std::min({d[i - 1][j] + 2, d[i][j - 1] + 2, d[i - 1][j - 1] + (a[i - 1] == b[j - 1] ? 0 : 2)});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  return d[n][m];
}

std::string format_value(const json& v) { return v.is_string() ? "'" + v.get<std::string>() + "'" : v.dump(); }

// Checks a user config key by key against the schema and writes each value, converted to its
// config unit, into the resolved config.
struct Resolver {
  const config_fields::ConfigSource& source;

  std::string label(const std::string& key) const { return source.label(key); }
  [[noreturn]] void fail(const std::string& key, const std::string& problem) const { source.fail(key, problem); }

  json leaf(const KeySpec& spec, const std::string& key, const json& v) const {
    double number = 0;
    switch (spec.kind) {
      case ValueKind::text:
        if (!v.is_string()) fail(key, "expected a string, got " + format_value(v));
        return v;
      case ValueKind::choice: {
        if (!v.is_string()) fail(key, "expected one of " + join(spec.choices) + ", got " + format_value(v));
        const auto s = v.get<std::string>();
        if (std::find(spec.choices.begin(), spec.choices.end(), s) == spec.choices.end()) {
          std::string hint;
          for (const auto& c : spec.choices)
            if (edit_distance(s, c) <= 4) hint = " (did you mean '" + c + "'?)";
          fail(key, "unknown value '" + s + "'" + hint + "; expected one of " + join(spec.choices));
        }
        return v;
      }
      case ValueKind::quantity:
        if (v.is_number()) number = v.get<double>();
        else if (v.is_string()) number = parse_quantity(v.get<std::string>(), spec.quantity, label(key));
        else fail(key, std::string("expected a number (") + config_unit(spec.quantity) + ") or a string with a unit, got " + format_value(v));
        break;
      case ValueKind::number:
      case ValueKind::integer:
        if (!v.is_number()) fail(key, "expected a number, got " + format_value(v));
        number = v.get<double>();
        if (spec.kind == ValueKind::integer && number != std::floor(number)) fail(key, "expected a whole number, got " + v.dump());
        break;
      case ValueKind::list:
        fail(key, "expected a list");
    }
    if (!std::isfinite(number)) fail(key, "not a finite number");
    if (!spec.range.contains(number)) {
      std::ostringstream got;
      got << number;
      fail(key, "must be " + spec.range.describe() + " (got " + got.str() + ")");
    }
    if (spec.kind == ValueKind::integer) return static_cast<long long>(number);
    return number;
  }

  static std::string join(const std::vector<std::string>& names) {
    std::string out;
    for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
    return out;
  }

  // Checks every key of `object` (found at dotted `prefix`) and writes converted values into
  // `out` at the same place.
  void walk(const json& object, const std::string& prefix, json& out) const {
    if (!object.is_object()) fail(prefix.empty() ? "config" : prefix, "expected an object {...}");
    for (const auto& [name, value] : object.items()) {
      const std::string key = prefix.empty() ? name : prefix + "." + name;
      const std::string spath = schema_path(key);
      const KeySpec* spec = find_key(spath);
      // null is "not given": the default stands (a resolved config writes it for keys nothing
      // reads, as a bit file's for the template's keys).
      if (spec && value.is_null()) continue;
      if (spec && spec->kind == ValueKind::list) {
        if (!value.is_array()) fail(key, "expected a list [...]");
        json list = json::array();
        for (std::size_t i = 0; i < value.size(); ++i) {
          json entry = json::object();
          walk(value[i], key + "." + std::to_string(i), entry);
          list.push_back(entry);
        }
        out[name] = list;
      } else if (spec) {
        if (value.is_object()) fail(key, "is a value, not a section");
        out[name] = leaf(*spec, key, value);
      } else if (is_section(spath)) {
        if (!value.is_object()) fail(key, "expected a section {...}");
        json& section = out[name];
        if (!section.is_object()) section = json::object();
        walk(value, key, section);
      } else {
        const std::string near = closest_key(key);
        fail(key, near.empty() ? "unknown key" : "unknown key (did you mean '" + near + "'?)");
      }
    }
  }
};

void set_path(json& root, const std::string& spath, const json& value) {
  json* node = &root;
  for (const auto& part : split(spath, '.')) node = &(*node)[part];
  *node = value;
}

json defaults() {
  json root = json::object();
  for (const KeySpec& k : config_schema())
    if (k.path.find("[]") == std::string::npos) set_path(root, k.path, k.default_value);
  return root;
}

// A layer lists every key: what it does not give, the defaults of its own keys (name: "layer
// <n>"), and for its models the models.* values.
void complete_layers(json& rock, const json& models) {
  const std::string prefix = "rock.layers[].";
  for (std::size_t i = 0; i < rock.at("layers").size(); ++i) {
    json& entry = rock["layers"][i];
    for (const KeySpec& k : config_schema()) {
      if (k.path.rfind(prefix, 0) != 0 || k.default_value.is_null()) continue;
      const std::string key = k.path.substr(prefix.size());
      if (key.find('.') == std::string::npos && !entry.contains(key)) entry[key] = k.default_value;
    }
    if (entry["name"].get<std::string>().empty()) entry["name"] = "layer " + std::to_string(i + 1);
    for (const char* group : {"cutting", "contact"}) {
      json merged = models.at(group);
      if (entry.contains(group))
        for (const auto& [name, value] : entry[group].items()) merged[name] = value;
      entry[group] = merged;
    }
  }
}

// What no single key can say: keys that only make sense together.
void check_across_keys(const Config& c, const config_fields::ConfigSource& source) {
  if (const auto* motor = std::get_if<MotorOptions>(&c.motion))
    if (!(motor->string_rate_rad_s + motor->motor_rate_rad_s > 0))
      source.fail("motion.motor_rpm", "motor motion needs motion.string_rpm or motion.motor_rpm > 0");
  if (c.rock.initial == InitialRock::steady && !has_steady_state(c.motion))
    source.fail("rock.initial", std::string("'steady' is the hole a motion leaves in steady state, and motion.type = ") +
                                    to_string(motion_type(c.motion)) + " has none; use 'flat' or 'mesh'");
  if (c.rock.initial == InitialRock::mesh && c.rock.mesh_file.empty())
    source.fail("rock.mesh", "required when rock.initial is 'mesh'");
  for (std::size_t i = 1; i < c.rock.layers.size(); ++i)
    if (c.rock.layers[i].top_mm <= c.rock.layers[i - 1].top_mm)
      source.fail("rock.layers." + std::to_string(i) + ".top",
                  "layers must be listed shallowest first (top deeper than the previous layer's)");
}

}  // namespace

std::string closest_key(const std::string& key) {
  // Candidates are the schema's keys and sections cut to the depth of `key`, so a misspelt
  // section is matched against sections ("motoin" -> "motion").
  const std::string spath = schema_path(key);
  const std::size_t depth = split(spath, '.').size();
  std::set<std::string> candidates;
  for (const KeySpec& k : config_schema()) {
    const auto parts = split(k.path, '.');
    if (parts.size() < depth) continue;
    std::string cut;
    for (std::size_t i = 0; i < depth; ++i) cut += (i ? "." : "") + parts[i];
    candidates.insert(cut);
  }
  std::string best;
  std::size_t best_distance = 2 * std::max<std::size_t>(2, split(spath, '.').back().size() / 3) + 1;
  for (const std::string& c : candidates) {
    const std::size_t d = edit_distance(spath, c);
    if (d < best_distance) { best_distance = d; best = c; }
  }
  if (best.empty()) {
    // A right key name under the wrong section: compare the last component alone.
    const std::string leaf = split(spath, '.').back();
    for (const KeySpec& k : config_schema())
      if (split(k.path, '.').back() == leaf) return k.path;
  }
  return best;
}

bool is_config_key(const std::string& key) {
  const std::string spath = schema_path(key);
  return find_key(spath) != nullptr || is_section(spath);
}

void apply_override(json& config, const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError("--set " + assignment + ": expected KEY=VALUE, e.g. motion.rpm=150");
  const std::string key = assignment.substr(0, eq), text = assignment.substr(eq + 1);
  const std::optional<json> parsed = parse_json_value(text, "--set " + key);
  const json value = parsed ? *parsed : json(text);
  json* node = &config;
  const auto parts = split(key, '.');
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const std::string& part = parts[i];
    if (part.empty()) throw InputError("--set " + assignment + ": empty component in key '" + key + "'");
    const bool last = i + 1 == parts.size();
    if (node->is_null() && is_index(part)) {
      // An entry of a list the config does not give: there is nothing to set a key of.
      const std::string list = key.substr(0, key.find("." + part));
      throw InputError("--set " + assignment + ": '" + list + "' has no entry " + part +
                       " here (give the whole list, e.g. --set '" + list + "=[{...}]')");
    }
    if (node->is_array()) {
      if (!is_index(part) || std::stoul(part) >= node->size())
        throw InputError("--set " + assignment + ": '" + part + "' is not an entry of the list (it has " +
                         std::to_string(node->size()) + ")");
      node = &(*node)[std::stoul(part)];
    } else {
      if (node->is_null()) *node = json::object();
      if (!node->is_object())
        throw InputError("--set " + assignment + ": '" + part + "' is inside a value that is not a section");
      node = &(*node)[part];
    }
    if (last) *node = value;
  }
}

Config resolve_config(const json& user_in, const std::string& source, const std::vector<std::string>& overrides,
                      const std::string& base_dir) {
  config_fields::ConfigSource from{source, base_dir, {}};
  json user = user_in.is_null() ? json::object() : user_in;
  for (const auto& o : overrides) {
    apply_override(user, o);
    from.overridden.insert(o.substr(0, o.find('=')));
  }
  json resolved = defaults();
  Resolver{from}.walk(user, "", resolved);
  // A bit file replaces the template.
  if (!resolved["bit"]["file"].get<std::string>().empty()) resolved["bit"]["template"] = nullptr;
  complete_layers(resolved["rock"], resolved["models"]);

  Config c;
  c.source = source;
  c.base_dir = base_dir;
  config_fields::fill_from(c, config_fields::config_table(), resolved, "", from);
  // rock.initial left to the motion: the hole it leaves in steady state, where it has one.
  if (resolved["rock"]["initial"].is_null()) {
    c.rock.initial = has_steady_state(c.motion) ? InitialRock::steady : InitialRock::flat;
    resolved["rock"]["initial"] = to_string(c.rock.initial);
  }
  if (c.rock.layers.empty()) {
    RockLayer layer;
    static_cast<RockModels&>(layer) = c.models;
    layer.name = "rock";
    c.rock.layers.push_back(layer);
  }
  check_across_keys(c, from);
  c.resolved = std::move(resolved);
  return c;
}

Config load_config(const std::string& path, const std::vector<std::string>& overrides) {
  if (path.empty()) return resolve_config(json::object(), "<default case>", overrides, ".");
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw InputError(path + ": is a folder, not a config file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open config file");
  std::stringstream buffer;
  buffer << in.rdbuf();
  if (in.bad()) throw InputError(path + ": cannot read config file");
  const json user = parse_json_text(buffer.str(), path);
  const auto slash = path.find_last_of('/');
  const std::string base = slash == std::string::npos ? "." : path.substr(0, slash);
  return resolve_config(user, path, overrides, base);
}

}  // namespace bitsim::core
