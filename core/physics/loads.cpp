#include "core/physics/loads.hpp"
#include "core/base/units.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <optional>

namespace bitsim::core {
namespace {

constexpr double two_pi = 2.0 * pi;

/// Wraps an angle to (-pi, pi].
double wrap_angle(double rad) {
  double r = std::remainder(rad, two_pi);  // in [-pi, pi]
  if (r <= -pi) r += two_pi;
  return r;
}

/// Azimuth (from +X toward +Y) in W of the part of `force_w` normal to the bit axis, projected
/// on the horizontal plane; none when that projection has no direction.
std::optional<double> lateral_azimuth_world(const Vec3& force_w, const Vec3& axis_w) {
  const Vec3 lateral = force_w - force_w.dot(axis_w) * axis_w;
  const double horizontal = std::hypot(lateral.x(), lateral.y());
  if (!(horizontal > 1e-12 * force_w.norm())) return std::nullopt;
  return std::atan2(lateral.y(), lateral.x());
}

}  // namespace

StepLoads bit_loads(const std::vector<PartForce>& forces, const std::vector<PartRole>& roles, const Pose& pose,
                    const LoadContext& context) {
  assert(context.bit_diameter_mm > 0 && roles.size() == forces.size());
  StepLoads loads;
  const Vec3& centre = pose.translation;
  std::array<Vec3, part_role_count> role_force, role_moment;
  role_force.fill(Vec3::Zero());
  role_moment.fill(Vec3::Zero());
  for (std::size_t i = 0; i < forces.size(); ++i) {
    const PartForce& f = forces[i];
    const Vec3 moment = (f.point - centre).cross(f.force_N);
    loads.force_world_N += f.force_N;
    loads.moment_world_Nmm += moment;
    role_force[static_cast<std::size_t>(roles[i])] += f.force_N;
    role_moment[static_cast<std::size_t>(roles[i])] += moment;
  }
  const Eigen::Quaterniond world_to_bit = pose.rotation.conjugate();
  const auto share = [&](const Vec3& force_w, const Vec3& moment_w) {
    const Vec3 f = world_to_bit * force_w, m = world_to_bit * moment_w;
    return LoadShare{f.z(), m.z(), std::hypot(f.x(), f.y())};
  };
  Vec3 rubbing_force = Vec3::Zero(), rubbing_moment = Vec3::Zero();
  for (std::size_t r = 0; r < part_role_count; ++r) {
    loads.by_role[r] = share(role_force[r], role_moment[r]);
    if (removes_rock(static_cast<PartRole>(r))) continue;
    rubbing_force += role_force[r];
    rubbing_moment += role_moment[r];
  }
  loads.rubbing = share(rubbing_force, rubbing_moment);
  loads.force_bit_N = world_to_bit * loads.force_world_N;
  loads.moment_bit_Nmm = world_to_bit * loads.moment_world_Nmm;

  const Vec3& F = loads.force_bit_N;
  const Vec3& M = loads.moment_bit_Nmm;
  // The rock pushes the bit up its own +z when it bears weight; the bit turns about -z, so a
  // moment along +z resists the rotation.
  loads.wob_N = F.z();
  loads.tob_Nmm = M.z();
  loads.side_force_N = std::hypot(F.x(), F.y());
  loads.side_force_direction_rad = std::atan2(F.y(), F.x());
  loads.bending_moment_Nmm = std::hypot(M.x(), M.y());

  const double D = context.bit_diameter_mm;
  const double area = pi * D * D / 4.0;
  if (loads.wob_N > 0) {
    loads.imbalance = loads.side_force_N / loads.wob_N;
    if (D > 0) loads.aggressiveness = 3.0 * loads.tob_Nmm / (D * loads.wob_N);
  }
  if (D > 0) {
    loads.mse_MPa = loads.wob_N / area;
    // 2 pi N with N in rev/s is the spin rate itself. Without penetration the rotary term has
    // no finite value, so MSE then keeps only the thrust term (documented on StepLoads).
    if (context.rop_mm_s > 0)
      loads.mse_MPa += context.spin_rate_rad_s * loads.tob_Nmm / (area * context.rop_mm_s);
  }
  if (context.spin_rate_rad_s > 0)
    loads.doc_per_rev_mm = context.rop_mm_s * two_pi / context.spin_rate_rad_s;

  const std::optional<double> azimuth =
      lateral_azimuth_world(loads.force_world_N, pose.rotate(Vec3::UnitZ()));
  if (azimuth) loads.walk_angle_rad = wrap_angle(*azimuth - context.build_direction_rad);
  return loads;
}

namespace {
constexpr std::array<PartRole, 4> rubbing_roles{PartRole::blade, PartRole::gauge, PartRole::substrate, PartRole::body};
static_assert(reported_share_count == 2 + rubbing_roles.size(), "the cutting, the rubbing, then each rubbing role");
static_assert(rubbing_roles.size() + 1 == part_role_count, "every role but the cutter's rubs");
}  // namespace

const std::array<const char*, reported_share_count>& reported_share_names() {
  static const std::array<const char*, reported_share_count> names{
      "cutting", "rubbing", to_string(rubbing_roles[0]), to_string(rubbing_roles[1]), to_string(rubbing_roles[2]),
      to_string(rubbing_roles[3])};
  return names;
}

std::vector<std::string> contact_share_names() {
  const auto& names = reported_share_names();
  return {names.begin() + rubbing_share_index + 1, names.end()};
}

std::array<LoadShare, reported_share_count> reported_shares(const StepLoads& loads) {
  std::array<LoadShare, reported_share_count> out{loads.cutting(), loads.rubbing};
  for (std::size_t i = 0; i < rubbing_roles.size(); ++i)
    out[2 + i] = loads.by_role[static_cast<std::size_t>(rubbing_roles[i])];
  return out;
}

Statistics statistics(std::vector<double> values) {
  Statistics s;
  s.count = values.size();
  if (values.empty()) return s;
  assert(std::none_of(values.begin(), values.end(), [](double v) { return std::isnan(v); }));
  std::sort(values.begin(), values.end());
  double sum = 0;
  for (double v : values) sum += v;
  const std::size_t n = values.size();
  s.mean = sum / static_cast<double>(n);
  s.median = n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
  s.min = values.front();
  s.max = values.back();
  s.p2p = s.max - s.min;
  double squares = 0;
  for (double v : values) squares += (v - s.mean) * (v - s.mean);
  s.std_dev = std::sqrt(squares / static_cast<double>(n));
  if (s.mean != 0) s.cv = s.std_dev / std::abs(s.mean);
  return s;
}

}  // namespace bitsim::core
