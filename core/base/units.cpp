#include "core/base/units.hpp"

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <utility>

#include "core/base/error.hpp"

namespace bitsim::core {
namespace {


struct UnitFactor {
  const char* name;
  double to_config;  ///< one of this unit, expressed in the quantity's config unit
};

// Conversion factors: 1 in = 25.4 mm, 1 ft = 0.3048 m (exact, international yard and pound);
// 1 psi = 6894.757293168 Pa; 1 lbf = 4.4482216152605 N (NIST SP 811, appendix B).
constexpr double psi_in_MPa = 6.894757293168e-3;
constexpr double lbf_in_N = 4.4482216152605;

const std::vector<UnitFactor>& units_of(Quantity q) {
  static const std::vector<UnitFactor> length{
      {"mm", 1.0}, {"cm", 10.0}, {"m", 1000.0}, {"in", 25.4}, {"ft", 304.8}};
  static const std::vector<UnitFactor> area{
      {"mm2", 1.0}, {"mm^2", 1.0}, {"mm²", 1.0}, {"cm2", 100.0}, {"cm^2", 100.0},
      {"in2", 645.16}, {"in^2", 645.16}};
  static const std::vector<UnitFactor> speed{
      {"mm/s", 1.0}, {"m/s", 1000.0}, {"cm/s", 10.0}, {"in/s", 25.4}, {"m/min", 1000.0 / 60.0},
      {"m/h", 1000.0 / 3600.0}, {"ft/h", 304.8 / 3600.0}, {"ft/s", 304.8}};
  static const std::vector<UnitFactor> rop{
      {"m/h", 1.0}, {"ft/h", 0.3048}, {"m/min", 60.0}, {"mm/s", 3.6}, {"m/s", 3600.0}};
  static const std::vector<UnitFactor> rotation_rate{
      {"rpm", 1.0}, {"rev/min", 1.0}, {"rad/s", 60.0 / (2.0 * pi)}, {"rev/s", 60.0}, {"Hz", 60.0}};
  static const std::vector<UnitFactor> angle{
      {"deg", 1.0}, {"°", 1.0}, {"rad", 180.0 / pi}};
  static const std::vector<UnitFactor> stress{
      {"MPa", 1.0}, {"GPa", 1000.0}, {"kPa", 1e-3}, {"Pa", 1e-6}, {"psi", psi_in_MPa},
      {"ksi", 1000.0 * psi_in_MPa}};
  // A build rate is an angle per length of hole; 100 ft = 30.48 m.
  static const std::vector<UnitFactor> curvature{
      {"deg/30m", 1.0}, {"deg/100ft", 30.0 / 30.48}, {"deg/10m", 3.0}, {"deg/m", 30.0},
      {"rad/m", 30.0 * 180.0 / pi}};
  static const std::vector<UnitFactor> force{
      {"N", 1.0}, {"kN", 1000.0}, {"lbf", lbf_in_N}, {"klbf", 1000.0 * lbf_in_N},
      {"kgf", 9.80665}, {"tf", 9806.65}};
  static const std::vector<UnitFactor> moment{
      {"N·m", 1.0}, {"N.m", 1.0}, {"Nm", 1.0}, {"N*m", 1.0}, {"kN·m", 1000.0}, {"kN.m", 1000.0},
      {"kNm", 1000.0}, {"N·mm", 1e-3}, {"N.mm", 1e-3}, {"Nmm", 1e-3},
      {"ft·lbf", 0.3048 * lbf_in_N}, {"ft.lbf", 0.3048 * lbf_in_N}, {"ft-lbf", 0.3048 * lbf_in_N},
      {"ft*lbf", 0.3048 * lbf_in_N}, {"lbf·ft", 0.3048 * lbf_in_N}, {"lbf.ft", 0.3048 * lbf_in_N}};
  static const std::vector<UnitFactor> time{
      {"s", 1.0}, {"ms", 1e-3}, {"min", 60.0}, {"h", 3600.0}};
  static const std::vector<UnitFactor> memory{
      {"GB", 1.0}, {"MB", 1e-3}, {"TB", 1e3}, {"GiB", 1.073741824}, {"MiB", 1.048576e-3}, {"TiB", 1099.511627776}};
  switch (q) {
    case Quantity::length: return length;
    case Quantity::area: return area;
    case Quantity::speed: return speed;
    case Quantity::rop: return rop;
    case Quantity::rotation_rate: return rotation_rate;
    case Quantity::angle: return angle;
    case Quantity::stress: return stress;
    case Quantity::curvature: return curvature;
    case Quantity::force: return force;
    case Quantity::moment: return moment;
    case Quantity::time: return time;
    case Quantity::memory: return memory;
  }
  return length;  // unreachable: every enumerator is handled above
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

std::string list_units(Quantity q) {
  std::string out;
  for (const auto& u : units_of(q)) {
    if (!out.empty()) out += ", ";
    out += u.name;
  }
  return out;
}

}  // namespace

const std::vector<Quantity>& all_quantities() {
  static const std::vector<Quantity> all{Quantity::length,        Quantity::area,  Quantity::speed,
                                         Quantity::rop,           Quantity::rotation_rate, Quantity::angle,
                                         Quantity::stress,        Quantity::curvature,     Quantity::force,
                                         Quantity::moment,        Quantity::time,          Quantity::memory};
  return all;
}

const char* to_string(Quantity q) {
  switch (q) {
    case Quantity::length: return "length";
    case Quantity::area: return "area";
    case Quantity::speed: return "cutting speed";
    case Quantity::rop: return "rate of penetration";
    case Quantity::rotation_rate: return "rotation rate";
    case Quantity::angle: return "angle";
    case Quantity::stress: return "stress";
    case Quantity::curvature: return "build rate";
    case Quantity::force: return "force";
    case Quantity::moment: return "moment";
    case Quantity::time: return "time";
    case Quantity::memory: return "memory";
  }
  return "?";
}

const char* config_unit(Quantity q) { return units_of(q).front().name; }

std::vector<std::string> known_units(Quantity q) {
  std::vector<std::string> names;
  for (const auto& u : units_of(q)) names.emplace_back(u.name);
  return names;
}

double parse_quantity(std::string_view text, Quantity q, std::string_view field) {
  const std::string whole(trim(text));
  const char* begin = whole.c_str();
  char* end = nullptr;
  const double value = std::strtod(begin, &end);
  if (end == begin || !std::isfinite(value)) {
    throw InputError(std::string(field) + ": '" + whole + "' is not a number with a unit (e.g. '12 " +
                     config_unit(q) + "')");
  }
  const std::string_view unit = trim(std::string_view(end));
  if (unit.empty()) return value;
  for (const auto& u : units_of(q)) {
    if (unit == u.name) return value * u.to_config;
  }
  throw InputError(std::string(field) + ": unknown unit '" + std::string(unit) + "' in '" + whole +
                   "' (known: " + list_units(q) + ")");
}

double config_to_internal(Quantity q) {
  switch (q) {
    case Quantity::rop: return mm_s_per_m_h;
    case Quantity::rotation_rate: return rad_s_per_rpm;
    case Quantity::angle: return pi / 180.0;              // deg -> rad
    case Quantity::curvature: return pi / 180.0 / 30000.0;  // deg/30m -> rad/mm
    case Quantity::moment: return 1000.0;                 // N·m -> N·mm
    default: return 1.0;
  }
}

}  // namespace bitsim::core
