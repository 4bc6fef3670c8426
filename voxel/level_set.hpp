#pragma once
/// @file level_set.hpp
/// @brief Internal to bitsim::voxel: the grid type and reads of its leaves, the smoothed
/// Heaviside and delta that make volumes and areas accurate below the voxel size, and the voxel
/// index frame.
///
/// Sign convention: phi < 0 inside a solid (rock or part), phi > 0 outside, |grad phi| = 1 near
/// the surface. The narrow band holds |phi| < background = band x voxel; beyond it values are
/// clamped to +-background.

#include <algorithm>
#include <cmath>
#include <cstdint>

#include <openvdb/openvdb.h>

#include "core/base/pose.hpp"
#include "core/base/units.hpp"

namespace bitsim::voxel {

using Grid = openvdb::FloatGrid;
using Leaf = Grid::TreeType::LeafNodeType;
using openvdb::Coord;

/// A leaf's values, x-major: Leaf::buffer().data() without its out-of-line call (which would
/// load a buffer kept out of core, or allocate an empty one, neither of which the rock's leaves
/// ever are), too dear for the loops that reach a new leaf every few reads.
inline const float* leaf_values(const Leaf& leaf) { return &leaf.getValue(0); }

/// Whether any voxel of `leaf` within `voxels` (indices) is active. Bit 8 y + z of the value
/// mask's word x is voxel (x, y, z) of the leaf.
inline bool any_active_within(const Leaf& leaf, const openvdb::CoordBBox& voxels) {
  constexpr int last = static_cast<int>(Leaf::DIM) - 1;
  static_assert(Leaf::DIM == 8, "a row along z is a byte, a slab across x a word");
  const Coord& o = leaf.origin();
  int lo[3], hi[3];
  for (int axis = 0; axis < 3; ++axis) {
    lo[axis] = std::max(voxels.min()[axis] - o[axis], 0);
    hi[axis] = std::min(voxels.max()[axis] - o[axis], last);
    if (lo[axis] > hi[axis]) return false;
  }
  const std::uint64_t z_bits = (std::uint64_t(2) << hi[2]) - (std::uint64_t(1) << lo[2]);  // of one row along z
  std::uint64_t yz_bits = 0;
  for (int y = lo[1]; y <= hi[1]; ++y) yz_bits |= z_bits << (8 * y);
  const auto& mask = leaf.getValueMask();
  for (int x = lo[0]; x <= hi[0]; ++x)
    if (mask.getWord<std::uint64_t>(x) & yz_bits) return true;
  return false;
}

/// Asks for a leaf's values (its buffer's data) ahead of their reads. Reads that reach a leaf
/// the cache has not seen this step find its 32 cache lines one miss after another; fetched at
/// once, the lines arrive together (bench/README.md, "Choices measured").
inline void prefetch_values(const float* values) {
  constexpr std::size_t line = 64;
  for (std::size_t byte = 0; byte < Leaf::SIZE * sizeof(float); byte += line)
    __builtin_prefetch(reinterpret_cast<const char*>(values) + byte);
}

namespace smoothing {
// The smoothed indicator and delta between -eps and eps, at x = phi / eps, from the sine and
// cosine of pi x: one formula each for inside_fraction, surface_delta and smoothed_indicator.
inline double inside(double x, double sine) { return 0.5 * (1.0 - x - sine / core::pi); }
inline double delta(double eps, double cosine) { return 0.5 / eps * (1.0 + cosine); }
}  // namespace smoothing

/// Smoothed indicator of the solid: 1 deep inside (phi <= -eps), 0 outside (phi >= eps),
/// 0.5 (1 - phi/eps - sin(pi phi / eps) / pi) between. Summed over voxels times the voxel
/// volume it gives the solid's volume with an error far below the voxel size for smooth
/// surfaces (its derivative integrates to exactly one across the interface).
inline double inside_fraction(double phi, double eps) {
  if (phi <= -eps) return 1.0;
  if (phi >= eps) return 0.0;
  const double x = phi / eps;
  return smoothing::inside(x, std::sin(core::pi * x));
}

/// Smoothed surface delta, the derivative of inside_fraction's complement: summed over voxels
/// times the voxel volume it gives the surface area.
inline double surface_delta(double phi, double eps) {
  if (phi <= -eps || phi >= eps) return 0.0;
  return smoothing::delta(eps, std::cos(core::pi * phi / eps));
}

/// inside_fraction and surface_delta of one value at once, with one sincos call (the sweep
/// needs both for every voxel it changes).
struct SmoothedIndicator {
  double inside = 0;  ///< inside_fraction
  double delta = 0;   ///< surface_delta
};
inline SmoothedIndicator smoothed_indicator(double phi, double eps) {
  if (phi <= -eps) return {1.0, 0.0};
  if (phi >= eps) return {0.0, 0.0};
  const double x = phi / eps;
  double sine, cosine;
  ::sincos(core::pi * x, &sine, &cosine);
  return {smoothing::inside(x, sine), smoothing::delta(eps, cosine)};
}

/// Voxel index space: voxel (i, j, k) has its centre at (i, j, k) * h in the world frame.
struct VoxelFrame {
  double h = 0.25;       ///< voxel size, mm
  float background = 0;  ///< band half-width, mm

  core::Vec3 centre(const Coord& c) const { return {c.x() * h, c.y() * h, c.z() * h}; }
  Coord floor(const core::Vec3& p) const {
    return Coord(static_cast<int>(std::floor(p.x() / h)), static_cast<int>(std::floor(p.y() / h)),
                 static_cast<int>(std::floor(p.z() / h)));
  }
  Coord ceil(const core::Vec3& p) const {
    return Coord(static_cast<int>(std::ceil(p.x() / h)), static_cast<int>(std::ceil(p.y() / h)),
                 static_cast<int>(std::ceil(p.z() / h)));
  }
  /// Smoothing half-width of inside_fraction and surface_delta: 1.5 voxels.
  double eps() const { return 1.5 * h; }
};

}  // namespace bitsim::voxel
