#pragma once
/// @file part_surface.hpp
/// @brief Internal to bitsim::voxel: a contact part's surface as quadrature points in frame B,
/// built once, grouped in blocks so that a part away from the rock is ruled out of contact with
/// one test per block.
///
/// The points lie on each triangle about `spacing` apart, each weighted by the area it stands
/// for, so the weights sum to the mesh's area exactly.

#include <cstdint>
#include <vector>

#include "core/mesh.hpp"

namespace bitsim::voxel {

struct SurfaceSample {
  core::Vec3 point;    ///< frame B, mm
  core::Vec3 normal;   ///< unit outward normal, frame B
  double area_mm2 = 0;
};

/// Samples [begin, end) of PartSurface::samples, all within `radius_mm` of `centre`.
struct SampleBlock {
  core::Vec3 centre;
  double radius_mm = 0;
  std::uint32_t begin = 0, end = 0;
};

struct PartSurface {
  std::vector<SurfaceSample> samples;  ///< ordered block by block
  std::vector<SampleBlock> blocks;
  double spacing_mm = 0;               ///< neighbouring samples are about this close
};

/// Samples `mesh_b` about `spacing_mm` apart, in cubic blocks of side `block_mm`.
PartSurface make_part_surface(const core::TriangleMesh& mesh_b, double spacing_mm, double block_mm);

}  // namespace bitsim::voxel
