#pragma once
/// @file engine_options.hpp
/// @brief The settings of each geometric engine that a config carries (`voxel.*`, `brep.*`).

namespace bitsim::core {

struct VoxelOptions {
  double size_mm = 0.25;   ///< voxel edge length
  int band_voxels = 3;     ///< half-width of the narrow band, in voxels
  /// As BrepOptions::measure_warmup: the warm-up's steps measured, or only their rock taken out.
  bool measure_warmup = false;
};

struct BrepOptions {
  double tolerance_mm = 0.01;  ///< largest sagitta of a rotating sweep's facets
  /// Whether the steps of a warm-up are measured, or only the rock they remove is taken out
  /// (they build the steady hole the measured revolutions cut; no result sums over them).
  bool measure_warmup = false;
};

}  // namespace bitsim::core
