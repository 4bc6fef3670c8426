#pragma once
/// @file rock_sampler.hpp
/// @brief Internal to bitsim::voxel: trilinear interpolation of the rock's distance at world
/// points, the inner loop of the contact measures.
///
/// Same values as openvdb::tools::BoxSampler through an accessor, but when the eight corners
/// lie in one leaf-sized cell (7 times in 8 along each axis) they are read straight from the
/// leaf's buffer, or are the one value of the tile that covers the cell, instead of coming from
/// eight tree lookups. Leaves keep a meaningful value (+-background) in their inactive voxels,
/// so the buffer is read whole.

#include <cmath>

#include "voxel/level_set.hpp"

namespace bitsim::voxel {

class RockSampler {
public:
  RockSampler(const Grid& rock, const VoxelFrame& frame)
      : accessor_(rock.getConstAccessor()), inverse_h_(1.0 / frame.h) {}

  double operator()(const core::Vec3& world) {
    const double x = world.x() * inverse_h_, y = world.y() * inverse_h_, z = world.z() * inverse_h_;
    const double fx = std::floor(x), fy = std::floor(y), fz = std::floor(z);
    const int i = static_cast<int>(fx), j = static_cast<int>(fy), k = static_cast<int>(fz);
    const double u = x - fx, v = y - fy, w = z - fz;
    constexpr int last = static_cast<int>(Leaf::DIM) - 1;
    double c[8];
    const bool one_cell = (i & last) != last && (j & last) != last && (k & last) != last;
    const Leaf* leaf = one_cell ? accessor_.probeConstLeaf(Coord(i, j, k)) : nullptr;
    if (one_cell && !leaf) {
      // A leaf-sized cell without a leaf lies within one tile: one value throughout.
      return accessor_.getValue(Coord(i, j, k));
    }
    if (leaf) {
      // Leaf buffers are x-major: offset = (x << 2 log2 DIM) + (y << log2 DIM) + z.
      constexpr int log2 = static_cast<int>(Leaf::LOG2DIM);
      constexpr int dy = 1 << log2, dx = 1 << (2 * log2);
      const float* data = leaf->buffer().data();
      const int o = ((i & last) << (2 * log2)) + ((j & last) << log2) + (k & last);
      c[0] = data[o];          c[1] = data[o + 1];
      c[2] = data[o + dy];     c[3] = data[o + dy + 1];
      c[4] = data[o + dx];     c[5] = data[o + dx + 1];
      c[6] = data[o + dx + dy]; c[7] = data[o + dx + dy + 1];
    } else {
      for (int n = 0; n < 8; ++n) c[n] = accessor_.getValue(Coord(i + (n >> 2), j + ((n >> 1) & 1), k + (n & 1)));
    }
    const double c00 = c[0] + w * (c[1] - c[0]), c01 = c[2] + w * (c[3] - c[2]);
    const double c10 = c[4] + w * (c[5] - c[4]), c11 = c[6] + w * (c[7] - c[6]);
    const double c0 = c00 + v * (c01 - c00), c1 = c10 + v * (c11 - c10);
    return c0 + u * (c1 - c0);
  }

  const Grid::ConstAccessor& accessor() const { return accessor_; }

private:
  Grid::ConstAccessor accessor_;
  double inverse_h_;
};

}  // namespace bitsim::voxel
