#pragma once
/// @file voxel_engine.hpp
/// @brief The fast geometric engine: the rock is a narrow-band level set (OpenVDB); cutters
/// carve their swept volumes out of it, contact parts are measured against it
/// (docs/design.md, "The path of a run"). No OpenVDB type appears in this header.
///
/// Accuracy is about the voxel size: chip volumes come from a smoothed Heaviside of the signed
/// distance and contact areas from points on the parts' meshes, so both are good below it, and
/// every measure that could change within a few voxels is flagged (core::Flag) for the exact
/// engine to re-check.

#include <memory>
#include <string>
#include <vector>

#include "core/run/engine.hpp"
#include "core/config/engine_options.hpp"

namespace bitsim::voxel {

class VoxelEngine final : public core::Engine {
public:
  explicit VoxelEngine(const core::VoxelOptions& options);
  ~VoxelEngine() override;
  VoxelEngine(const VoxelEngine&) = delete;
  VoxelEngine& operator=(const VoxelEngine&) = delete;

  std::string name() const override { return "voxel"; }
  /// A tenth of a voxel: finer than the level set can tell apart.
  double sagitta_tolerance_mm() const override;
  double estimated_memory_bytes(const core::Bit& bit, const core::RunReach& reach) const override;
  /// @throw InputError for a rock mesh that is not closed, or a cutting part the engine cannot
  ///        sweep (it sweeps the chamfered cylinders of generated cutters).
  void start(const core::Bit& bit, const core::RockOptions& rock, const core::Motion& motion,
             const core::RunReach& reach) override;
  core::StepInteractions advance(const core::StepSpan& span) override;
  core::EngineWork work() const override;
  core::TriangleMesh rock_surface() const override;
  /// ".vdb": the rock level set, closed where the rock was cut off at the bit's reach.
  std::vector<std::string> rock_file_extensions() const override { return {".vdb"}; }
  /// Writes the rock level set to an OpenVDB file.
  void write_rock_file(const std::string& path) const override;

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace bitsim::voxel
