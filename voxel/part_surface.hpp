#pragma once
/// @file part_surface.hpp
/// @brief Internal to bitsim::voxel: a contact part's surface as quadrature points in frame B,
/// built once, grouped in blocks and the blocks in sub-blocks, so that a part away from the rock
/// is ruled out of contact with one test per block, and most of a block near it with one test
/// per sub-block.
///
/// The points lie on each triangle about `spacing` apart, each weighted by the area it stands
/// for, so the weights sum to the mesh's area exactly.

#include <array>
#include <cstdint>
#include <vector>

#include "core/mesh/mesh.hpp"

namespace bitsim::voxel {

struct SurfaceSample {
  core::Vec3 point;    ///< frame B, mm
  core::Vec3 normal;   ///< unit outward normal, frame B
  double area_mm2 = 0;
  std::uint32_t facet = 0;  ///< the triangle of the part's mesh it lies on
};

/// A sub-block: samples [begin, end) of PartSurface::samples; a block: sub-blocks [begin, end)
/// of PartSurface::sub_blocks. Everything it holds lies within `radius_mm` of `centre`, and
/// within `half_extent_mm` of it along each axis of frame B.
struct SampleBlock {
  core::Vec3 centre = core::Vec3::Zero();
  double radius_mm = 0;
  core::Vec3 half_extent_mm = core::Vec3::Zero();
  std::uint32_t begin = 0, end = 0;
};

struct PartSurface {
  std::vector<SurfaceSample> samples;  ///< ordered sub-block by sub-block
  std::vector<SampleBlock> sub_blocks; ///< ordered block by block
  std::vector<SampleBlock> blocks;
  double spacing_mm = 0;               ///< neighbouring samples are about this close
  /// The mesh's triangles (B), by SurfaceSample::facet: how far the surface runs on from a
  /// sample toward the rock (the near-miss test in contact.cpp).
  std::vector<std::array<core::Vec3, 3>> triangles;
};

/// Samples `mesh_b` about `spacing_mm` apart, in cubic sub-blocks of side `sub_block_mm`, and
/// those in cubic blocks of `per_side`^3 sub-blocks.
PartSurface make_part_surface(const core::TriangleMesh& mesh_b, double spacing_mm, double sub_block_mm,
                              int per_side);

/// The corners of a convex polygon in a triangle's plane: the triangle's 3, and one more for each
/// of the at most 9 neighbours nearest_region clips it by.
using Outline = std::array<core::Vec3, 12>;

/// The part of `sample`'s triangle nearer it than its neighbouring samples there (frame B, a
/// convex polygon of the returned number of corners): the surface it speaks for in the near-miss
/// test (contact.cpp). The regions of a triangle's samples cover it.
int nearest_region(const PartSurface& surface, const SurfaceSample& sample, Outline& corners);

}  // namespace bitsim::voxel
