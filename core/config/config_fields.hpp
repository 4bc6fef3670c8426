#pragma once
/// @file config_fields.hpp
/// @brief Internal to core/config: a config key bound to the member it fills (`Field`), tables of
/// them, and the makers config_keys.cpp writes the key table with.
///
/// A field is a key's whole definition: its spec (config_schema.hpp: kind, unit, range, default,
/// one-line meaning), which the validation and the reference read, and its `fill`, which the
/// parser calls with the value the validation has checked and converted to the key's config
/// unit. Defaults are read off the options structs (the member's value in a default-constructed
/// struct), so each is written once, inline in its struct.
///
/// The options of a choice of alternatives (a motion, a cutting law) are a std::variant; a key
/// bound to a member of one of their structs, or of a base struct several share, fills that
/// member of whichever alternative has it, and its meaning names those alternatives when not
/// all of them do.

#include <functional>
#include <set>
#include <string>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/base/units.hpp"
#include "core/config/config_schema.hpp"

namespace bitsim::core::config_fields {

/// The config being read, for messages and file paths: its name, its folder and the keys
/// `--set` gave.
struct ConfigSource {
  std::string name;                   ///< the config file, or "<default case>"
  std::string base_dir = ".";         ///< relative file paths in it are taken from here
  std::set<std::string> overridden;   ///< dotted keys an override set

  /// "case.json: motion.rpm", with " (from --set)" for a key an override set.
  std::string label(const std::string& key) const;
  /// @throw InputError "<label(key)>: <problem>".
  [[noreturn]] void fail(const std::string& key, const std::string& problem) const;
  /// `path` taken relative to base_dir (as it is when absolute or empty).
  std::string file(const std::string& path) const;
};

/// Fills `target` from the value of the key `key` (dotted, list indices as numbers) in config
/// units. The value may be completed in place, for the resolved echo (a template default
/// echoes the template's value).
template <class T>
using Fill = std::function<void(T& target, nlohmann::json& value, const std::string& key, const ConfigSource& source)>;

/// The member's value in config units (null where `target` has no such member).
template <class T>
using Read = std::function<nlohmann::json(const T& target)>;

template <class T>
struct Field {
  KeySpec spec;                    ///< path relative to the table's own section
  Fill<T> fill;
  Read<T> read;                    ///< numeric fields only
  std::vector<KeySpec> entries;    ///< a list's: the keys of each entry, paths relative to it
};

template <class T>
using Table = std::vector<Field<T>>;

template <class T>
struct is_variant : std::false_type {};
template <class... A>
struct is_variant<std::variant<A...>> : std::true_type {};

/// Scaled from the internal unit to the config unit of `q`, rounded to 12 significant digits so
/// that a default such as 20 m/h does not echo as 20.000000000000004.
nlohmann::json in_config_units(double internal, Quantity q);

/// Calls `f(owner)` for the part of `target` that is an `Owner`: `target` itself, or, for a
/// variant, its current alternative when that derives from Owner (nothing otherwise). `T` may
/// be const.
template <class Owner, class T, class F>
void with_owner(T& target, F&& f) {
  using O = std::conditional_t<std::is_const_v<T>, const Owner, Owner>;
  if constexpr (is_variant<std::remove_const_t<T>>::value) {
    std::visit(
        [&f](auto& alternative) {
          if constexpr (std::is_base_of_v<Owner, std::decay_t<decltype(alternative)>>) f(static_cast<O&>(alternative));
        },
        target);
  } else {
    static_assert(std::is_base_of_v<Owner, std::remove_const_t<T>>);
    f(static_cast<O&>(target));
  }
}

/// The Read of `member`, in internal units divided by `to_internal`.
template <class T, class Owner, class M>
Read<T> reader(M Owner::*member, double to_internal) {
  return [member, to_internal](const T& target) {
    nlohmann::json out;
    with_owner<Owner>(target, [&](const Owner& o) { out = o.*member / to_internal; });
    return out;
  };
}

template <class T, std::size_t... I>
std::vector<std::string> alternative_names(std::index_sequence<I...>) {
  return {std::variant_alternative_t<I, T>::name...};
}

template <class Owner, class T, std::size_t... I>
std::vector<bool> alternatives_with(std::index_sequence<I...>) {
  return {std::is_base_of_v<Owner, std::variant_alternative_t<I, T>>...};
}

template <class T, std::size_t... I>
void emplace_named(T& target, const std::string& name, std::index_sequence<I...>) {
  ((name == std::variant_alternative_t<I, T>::name ? (void)target.template emplace<I>() : (void)0), ...);
}

/// " (helix, build)": the variant's alternatives that have an Owner, when not all of them do;
/// "" for a struct.
template <class Owner, class T>
std::string readers() {
  if constexpr (is_variant<T>::value) {
    const auto sequence = std::make_index_sequence<std::variant_size_v<T>>{};
    const std::vector<std::string> names = alternative_names<T>(sequence);
    const std::vector<bool> with = alternatives_with<Owner, T>(sequence);
    std::string out;
    bool all = true;
    for (std::size_t i = 0; i < names.size(); ++i) {
      all = all && with[i];
      if (with[i]) out += (out.empty() ? " (" : ", ") + names[i];
    }
    return all ? "" : out + ")";
  } else {
    return "";
  }
}

inline KeySpec spec_of(std::string path, ValueKind kind, nlohmann::json default_value, Range range, std::string meaning) {
  KeySpec k;
  k.path = std::move(path);
  k.kind = kind;
  k.default_value = std::move(default_value);
  k.range = range;
  k.doc = std::move(meaning);
  return k;
}

/// A quantity in the config unit of `q` (or a string with a unit), filling `member` in its
/// internal unit.
template <class T, class Owner>
Field<T> quantity(std::string path, double Owner::*member, Quantity q, Range range, const std::string& meaning) {
  Field<T> f;
  f.spec = spec_of(std::move(path), ValueKind::quantity, in_config_units(Owner{}.*member, q), range,
                      meaning + readers<Owner, T>());
  f.spec.quantity = q;
  f.fill = [member, q](T& target, nlohmann::json& value, const std::string&, const ConfigSource&) {
    const double internal = value.get<double>() * config_to_internal(q);
    with_owner<Owner>(target, [&](Owner& o) { o.*member = internal; });
  };
  f.read = reader<T>(member, config_to_internal(q));
  return f;
}

/// A plain number: dimensionless (a double member) or whole (an int member).
template <class T, class Owner, class M>
Field<T> number(std::string path, M Owner::*member, Range range, const std::string& meaning) {
  static_assert(std::is_same_v<M, double> || std::is_same_v<M, int>);
  Field<T> f;
  f.spec = spec_of(std::move(path), std::is_same_v<M, int> ? ValueKind::integer : ValueKind::number, Owner{}.*member,
                   range, meaning + readers<Owner, T>());
  f.fill = [member](T& target, nlohmann::json& value, const std::string&, const ConfigSource&) {
    with_owner<Owner>(target, [&](Owner& o) { o.*member = value.get<M>(); });
  };
  f.read = [member](const T& target) {
    nlohmann::json out;
    with_owner<Owner>(target, [&](const Owner& o) { out = o.*member; });
    return out;
  };
  return f;
}

/// One of named values of `member`, the default's name first found for its default value.
template <class T, class Owner, class V>
Field<T> choice(std::string path, V Owner::*member, std::vector<std::pair<std::string, V>> names,
                const std::string& meaning) {
  Field<T> f;
  const V default_value = Owner{}.*member;
  std::string default_name;
  for (const auto& [name, v] : names)
    if (v == default_value && default_name.empty()) default_name = name;
  f.spec = spec_of(std::move(path), ValueKind::choice, default_name, {}, meaning + readers<Owner, T>());
  for (const auto& name_value : names) f.spec.choices.push_back(name_value.first);
  f.fill = [member, names](T& target, nlohmann::json& value, const std::string&, const ConfigSource&) {
    if (value.is_null()) return;  // defaulted elsewhere, and resolved there
    const std::string name = value.get<std::string>();
    for (const auto& name_value : names)
      if (name_value.first == name) with_owner<Owner>(target, [&](Owner& o) { o.*member = name_value.second; });
  };
  return f;
}

/// Which alternative of the variant `T` (by the alternatives' `name`), the first by default.
/// Filling it resets the options to that alternative's defaults, so it comes before the keys of
/// the alternatives.
template <class T>
Field<T> alternative(std::string path, const std::string& meaning) {
  static_assert(is_variant<T>::value);
  Field<T> f;
  f.spec = spec_of(std::move(path), ValueKind::choice, std::variant_alternative_t<0, T>::name, {}, meaning);
  f.spec.choices = alternative_names<T>(std::make_index_sequence<std::variant_size_v<T>>{});
  f.fill = [](T& target, nlohmann::json& value, const std::string&, const ConfigSource&) {
    emplace_named(target, value.get<std::string>(), std::make_index_sequence<std::variant_size_v<T>>{});
  };
  return f;
}

/// A string (a name or a file path) that `fill` takes as it needs.
template <class T>
Field<T> text(std::string path, const std::string& meaning, Fill<T> fill) {
  Field<T> f;
  f.spec = spec_of(std::move(path), ValueKind::text, "", {}, meaning);
  f.fill = std::move(fill);
  return f;
}

/// A choice of fixed names that fills nothing: there is one possibility today.
template <class T>
Field<T> fixed_choice(std::string path, std::string only, const std::string& meaning) {
  Field<T> f;
  f.spec = spec_of(std::move(path), ValueKind::choice, only, {}, meaning);
  f.spec.choices = {std::move(only)};
  f.fill = [](T&, nlohmann::json&, const std::string&, const ConfigSource&) {};
  return f;
}

/// The fields of `inner`, keyed under `prefix` ("cutter."), filling the part of a T that
/// `part` gives: a generic lambda taking a T& or a const T& (`[](auto& c) -> auto& { ... }`).
template <class T, class S, class Part>
Table<T> nested(const std::string& prefix, Part part, const Table<S>& inner) {
  Table<T> out;
  for (const Field<S>& field : inner) {
    Field<T> f;
    f.spec = field.spec;
    f.spec.path = prefix + field.spec.path;
    f.entries = field.entries;
    f.fill = [part, fill = field.fill](T& target, nlohmann::json& value, const std::string& key,
                                       const ConfigSource& source) { fill(part(target), value, key, source); };
    if (field.read) f.read = [part, read = field.read](const T& target) { return read(part(target)); };
    out.push_back(std::move(f));
  }
  return out;
}

/// The same fields with their defaults taken from elsewhere, null in the schema and `shown`
/// in the reference: a template's, the models.* keys' for a rock layer, the motion's.
template <class T>
Table<T> defaulted_elsewhere(Table<T> table, const std::string& shown) {
  for (Field<T>& f : table) {
    f.spec.default_value = nullptr;
    f.spec.default_text = shown;
  }
  return table;
}

/// Appends `more` to `table`.
template <class T>
void append(Table<T>& table, Table<T> more) {
  for (Field<T>& f : more) table.push_back(std::move(f));
}

/// Fills `target` from `values` (an object holding every key of `table` under its path),
/// field by field in table order; `prefix` is the dotted key of `values` for messages.
template <class T>
void fill_from(T& target, const Table<T>& table, nlohmann::json& values, const std::string& prefix,
               const ConfigSource& source) {
  for (const Field<T>& f : table) {
    nlohmann::json* node = &values;
    std::string path = f.spec.path;
    for (std::size_t dot; (dot = path.find('.')) != std::string::npos; path = path.substr(dot + 1))
      node = &node->at(path.substr(0, dot));
    f.fill(target, node->at(path), prefix + f.spec.path, source);
  }
}

}  // namespace bitsim::core::config_fields
