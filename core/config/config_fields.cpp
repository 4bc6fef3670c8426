#include "core/config/config_fields.hpp"

#include <cmath>

#include "core/base/error.hpp"

namespace bitsim::core::config_fields {

std::string ConfigSource::label(const std::string& key) const {
  return name + ": " + key + (overridden.count(key) ? " (from --set)" : "");
}

void ConfigSource::fail(const std::string& key, const std::string& problem) const {
  throw InputError(label(key) + ": " + problem);
}

std::string ConfigSource::file(const std::string& path) const {
  if (path.empty() || path.front() == '/') return path;
  return base_dir + "/" + path;
}

nlohmann::json in_config_units(double internal, Quantity q) {
  const double v = internal / config_to_internal(q);
  if (!std::isfinite(v)) return nullptr;  // a default that is unset (taken from elsewhere)
  if (v == 0.0) return 0.0;
  const double scale = std::pow(10.0, 12 - static_cast<int>(std::ceil(std::log10(std::abs(v)))));
  return std::round(v * scale) / scale;
}

}  // namespace bitsim::core::config_fields
