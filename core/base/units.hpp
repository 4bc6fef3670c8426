#pragma once
/// @file units.hpp
/// @brief Physical quantities in configs: a plain number in the quantity's config unit, or a
/// string with a unit ("8.5 in", "60 ft/h", "120 rpm", "3 deg/30m"), converted where it is
/// read (docs/conventions.md).
///
/// Two unit systems meet here:
/// - the config unit of each quantity (what a bare number in a config or a result means:
///   mm, mm/s, m/h, rpm, deg, MPa, deg/30m, N, N·m, s, mm²), and
/// - the internal unit the code computes in (mm, mm/s, mm/s, rad/s, rad, MPa, rad/mm, N, N·mm,
///   s, mm²).

#include <string>
#include <string_view>
#include <vector>

namespace bitsim::core {

constexpr double pi = 3.14159265358979323846;
constexpr double deg = pi / 180.0;  ///< one degree, rad
constexpr double rad_s_per_rpm = pi / 30.0;           ///< one revolution per minute, rad/s
constexpr double mm_s_per_m_h = 1000.0 / 3600.0;      ///< one metre per hour, mm/s

enum class Quantity {
  length,         ///< config mm,      internal mm
  area,           ///< config mm²,     internal mm²
  speed,          ///< config mm/s,    internal mm/s (cutting speed of lab tests)
  rop,            ///< config m/h,     internal mm/s (rate of penetration)
  rotation_rate,  ///< config rpm,     internal rad/s
  angle,          ///< config deg,     internal rad
  stress,         ///< config MPa,     internal MPa
  curvature,      ///< config deg/30m, internal rad/mm (build rate)
  force,          ///< config N,       internal N
  moment,         ///< config N·m,     internal N·mm
  time,           ///< config s,       internal s
  memory,         ///< config GB,      internal GB (10^9 bytes)
};

/// Every quantity, in the order of the enum.
const std::vector<Quantity>& all_quantities();

/// "length", "rate of penetration", ...: what a quantity is, for references and messages.
const char* to_string(Quantity q);

/// The unit a bare number of quantity `q` is in, in configs and results ("mm", "m/h", ...).
const char* config_unit(Quantity q);

/// The unit names accepted for `q`, config unit first.
std::vector<std::string> known_units(Quantity q);

/// Converts `text` ("8.5 in", "8.5in", "-3 deg") to the config unit of `q`. A bare number is
/// taken to be in the config unit already.
/// @throw InputError "<field>: ..." when the text is not a number followed by a known unit;
///        an unknown unit's message lists the known ones for that quantity.
double parse_quantity(std::string_view text, Quantity q, std::string_view field);

/// Factor from the config unit of `q` to its internal unit (rpm -> rad/s: 2 pi / 60).
double config_to_internal(Quantity q);

}  // namespace bitsim::core
