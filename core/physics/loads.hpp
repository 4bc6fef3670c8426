#pragma once
/// @file loads.hpp
/// @brief Bit-scale loads from per-part forces (docs/physics.md, "Bit loads") and run statistics.

#include <array>
#include <limits>
#include <string>
#include <vector>

#include "core/bit/bit.hpp"
#include "core/physics/forces.hpp"
#include "core/base/pose.hpp"

namespace bitsim::core {

/// What the bit-load integration needs to know besides the forces.
struct LoadContext {
  double bit_diameter_mm = 0;       ///< for A_bit = pi D^2 / 4 and aggressiveness; must be > 0
  double rop_mm_s = 0;              ///< for MSE and depth of cut per revolution
  double spin_rate_rad_s = 0;       ///< bit speed relative to the rock (>= 0; 2 pi N), for MSE and depth of cut
  double build_direction_rad = 0;   ///< azimuth (W, from +X toward +Y) the walk angle is measured from
};

/// The part of the bit's loads that some of its parts bear.
struct LoadShare {
  double wob_N = 0;         ///< axial force, as StepLoads::wob_N
  double tob_Nmm = 0;       ///< torque about the bit axis, as StepLoads::tob_Nmm
  double side_force_N = 0;  ///< magnitude of these parts' force normal to the bit axis
};

/// Loads on the bit over one step. Forces are those of the rock on the bit; moments are about
/// the bit face centre (B origin).
struct StepLoads {
  Vec3 force_bit_N = Vec3::Zero();      ///< resultant force, bit frame B
  Vec3 moment_bit_Nmm = Vec3::Zero();   ///< resultant moment about the face centre, bit frame B
  Vec3 force_world_N = Vec3::Zero();    ///< resultant force, world frame W
  Vec3 moment_world_Nmm = Vec3::Zero(); ///< resultant moment about the face centre, W
  double wob_N = 0;                     ///< axial force, positive in compression (rock pushes the bit up its axis)
  double tob_Nmm = 0;                   ///< torque about the bit axis, positive resisting the rotation
  double side_force_N = 0;              ///< magnitude of the force component normal to the bit axis
  double side_force_direction_rad = 0;  ///< its azimuth in B, from +x toward +y
  double imbalance = 0;                 ///< side force / WOB (0 when WOB <= 0)
  double bending_moment_Nmm = 0;        ///< magnitude of the moment component normal to the bit axis
  double mse_MPa = 0;                   ///< WOB/A + 2 pi N TOB / (A ROP); only WOB/A when ROP <= 0 (the rotary term has no finite value)
  double aggressiveness = 0;            ///< 3 TOB / (D WOB) (0 when WOB <= 0)
  /// Azimuth in W (from +X toward +Y) of the force component normal to the bit axis, projected
  /// on the horizontal plane, minus the build direction, wrapped to (-pi, pi]; 0 without one.
  double walk_angle_rad = 0;
  double doc_per_rev_mm = 0;            ///< ROP / N (0 when the bit does not spin)
  /// The shares of the parts of each role, indexed by PartRole: the cutters' tables cutting,
  /// and each kind of contact part rubbing. Their WOB and TOB add up to the bit's (as do the
  /// cutting's and the rubbing's); their side forces, magnitudes of vectors, do not.
  std::array<LoadShare, part_role_count> by_role{};
  LoadShare rubbing;                    ///< every contact part together
  const LoadShare& cutting() const { return by_role[static_cast<std::size_t>(PartRole::cutter)]; }
};

/// The shares results report, in this order: the cutting, the rubbing, then the rubbing of each
/// kind of contact part.
constexpr std::size_t reported_share_count = 6;
constexpr std::size_t rubbing_share_index = 1;
/// "cutting", "rubbing", "blade", "gauge", "substrate", "body".
const std::array<const char*, reported_share_count>& reported_share_names();
std::array<LoadShare, reported_share_count> reported_shares(const StepLoads& loads);
/// The names of the shares after the rubbing: each kind of contact part's ("blade", ... "body").
std::vector<std::string> contact_share_names();

/// Integrates the part forces of one step at bit pose `pose` (B -> W): sums forces and their
/// moments about the face centre pose.translation in W, then expresses both in B; the same for
/// the forces of each role (`roles`, one per force). The bit is taken to turn about its own -z
/// (clockwise seen from the surface, as drill strings turn).
StepLoads bit_loads(const std::vector<PartForce>& forces, const std::vector<PartRole>& roles, const Pose& pose,
                    const LoadContext& context);

/// Summary of a series (docs/results.md).
struct Statistics {
  double mean = 0, median = 0, min = 0, max = 0, p2p = 0;
  double std_dev = 0;  ///< population standard deviation
  /// Coefficient of variation std_dev / |mean|: how much a load swings; NaN for a zero mean.
  double cv = std::numeric_limits<double>::quiet_NaN();
  std::size_t count = 0;
};
/// Statistics of `values` (no NaN); median = mean of the two middle values for an even count;
/// all zero (count 0, cv NaN) for an empty series.
Statistics statistics(std::vector<double> values);

}  // namespace bitsim::core
