#pragma once
/// @file voxel_test_support.hpp
/// @brief What the voxel engine's internal tests share: OpenVDB initialised once, and a voxel
/// frame with the default band (3 voxels).

#include <openvdb/openvdb.h>

#include "voxel/level_set.hpp"

namespace bitsim::voxel {

inline VoxelFrame test_frame(double h) {
  static const bool initialised = (openvdb::initialize(), true);
  (void)initialised;
  VoxelFrame f;
  f.h = h;
  f.background = static_cast<float>(3 * h);
  return f;
}

}  // namespace bitsim::voxel
