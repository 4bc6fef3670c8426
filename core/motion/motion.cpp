/// @file motion.cpp
/// @brief make_motion: the concrete motion of motion_types.hpp for a case's MotionOptions; the
/// motion types' names.

#include "core/motion/motion.hpp"

#include <cmath>
#include <limits>
#include <sstream>
#include <type_traits>

#include "core/base/text.hpp"

#include "core/motion/motion_types.hpp"

namespace bitsim::core {
namespace {

// MotionOptions lists its alternatives in the order of MotionType, so that each type's name is
// read off its options struct.
template <std::size_t... I>
constexpr bool alternatives_in_type_order(std::index_sequence<I...>) {
  return ((static_cast<std::size_t>(std::variant_alternative_t<I, MotionOptions>::type) == I) && ...);
}
static_assert(alternatives_in_type_order(std::make_index_sequence<std::variant_size_v<MotionOptions>>{}));

template <std::size_t... I>
const char* name_of(MotionType type, std::index_sequence<I...>) {
  static constexpr const char* names[] = {std::variant_alternative_t<I, MotionOptions>::name...};
  return names[static_cast<std::size_t>(type)];
}

}  // namespace

const char* to_string(MotionType type) {
  return name_of(type, std::make_index_sequence<std::variant_size_v<MotionOptions>>{});
}

MotionType motion_type(const MotionOptions& options) { return static_cast<MotionType>(options.index()); }

bool has_steady_state(const MotionOptions& options) {
  return std::visit([](const auto& o) { return std::is_base_of_v<Penetration, std::decay_t<decltype(o)>>; }, options);
}

double walk_reference_rad(const MotionOptions& options) {
  if (const auto* build = std::get_if<BuildOptions>(&options)) return build->build_direction_rad;
  if (const auto* kickoff = std::get_if<KickoffOptions>(&options)) return kickoff->build_direction_rad;
  return 0;
}

double Motion::duration_s() const { return std::numeric_limits<double>::infinity(); }


std::unique_ptr<Motion> make_motion(const MotionOptions& options, const Bit& bit) {
  return std::visit(
      [&bit](const auto& o) -> std::unique_ptr<Motion> {
        using O = std::decay_t<decltype(o)>;
        if constexpr (std::is_same_v<O, HelixOptions>) return std::make_unique<HelixMotion>(o);
        else if constexpr (std::is_same_v<O, BuildOptions> || std::is_same_v<O, KickoffOptions>)
          return std::make_unique<CurvedHoleMotion>(o);
        else if constexpr (std::is_same_v<O, MotorOptions>) return std::make_unique<MotorMotion>(o);
        else if constexpr (std::is_same_v<O, WhirlOptions>) return std::make_unique<WhirlMotion>(o);
        else if constexpr (std::is_same_v<O, LinearOptions>) return std::make_unique<LinearMotion>(o, bit);
        else if constexpr (std::is_same_v<O, VtlOptions>) return std::make_unique<VtlMotion>(o, bit);
        else return std::make_unique<TableMotion>(o.samples);
      },
      options);
}

}  // namespace bitsim::core
