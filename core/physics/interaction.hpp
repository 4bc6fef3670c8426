#pragma once
/// @file interaction.hpp
/// @brief What an engine returns for one part over one step (docs/design.md, "The path of a
/// run"). Plain data, world frame W, mm / mm^2 / mm^3, shared by both engines, the forces
/// layer and the writers.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/bit/bit.hpp"

namespace bitsim::core {

/// The voxel engine reads interference shallower than this many voxels as no contact: a part
/// flush with the rock reads a few hundredths of a voxel either way from interpolation alone.
constexpr double contact_resolution_voxels = 0.05;

/// A place where an engine is not sure of its answer.
struct Flag {
  int part = -1;               ///< index into Bit::parts
  std::string reason;          ///< "thin_chip", "thin_contact", "near_miss", "deep_contact" or "rock_sliver" (voxel engine)
  double t0_s = 0, t1_s = 0;   ///< time window
  Box box;                     ///< world-frame region concerned, mm
  double value = 0;            ///< what raised it, mm: chip depth, penetration, clearance (near_miss) or sliver thickness
};

/// Rock removed by a cutting part over one step.
struct CutRecord {
  double removed_volume_mm3 = 0;
  std::array<double, cutter_region_count> region_volume_mm3{};  ///< split by CutterRegion
  double section_mm2 = 0;      ///< removed_volume / (|v_c| dt)
  double depth_mm = 0;         ///< depth of cut: the chip's largest thickness along the normal of the surface the cutter leaves, which is square to the cutting direction
  Vec3 rock_normal = Vec3::Zero();   ///< unit mean outward rock normal over the removed region
  Vec3 centroid = Vec3::Zero();      ///< of the removed volume, mm
  Vec3 velocity_mm_s = Vec3::Zero(); ///< of the bit material point at the centroid
};

/// Where on a contact part the rock is: one facet of the part's mesh (its index in
/// Part::mesh.triangles), its area inside the rock and that area's centre.
struct FacetContact {
  std::uint32_t facet = 0;
  float area_mm2 = 0;
  std::array<float, 3> centre_b{};  ///< of the area in the rock, bit frame B, mm
};

/// Interference of a contact part with the current rock at the end of one step.
struct ContactRecord {
  double overlap_volume_mm3 = 0;
  double area_mm2 = 0;               ///< part surface inside the rock
  double max_penetration_mm = 0;
  double mean_penetration_mm = 0;    ///< overlap_volume / area
  Vec3 normal = Vec3::Zero();        ///< unit area-weighted mean outward normal of the part over the patch
  Vec3 centroid = Vec3::Zero();      ///< of the contact patch, mm, W
  Vec3 velocity_mm_s = Vec3::Zero(); ///< of the bit material point at the centroid
  int patches = 0;                   ///< connected contact patches
  /// The patch facet by facet, ascending by facet; the areas sum to area_mm2 (to float
  /// rounding). What the rubbing map (core/results/rubbing_map.hpp) accumulates.
  std::vector<FacetContact> facets;
};

/// One part over one step. Exactly one of cut / contact is meaningful, per the part's role.
struct Interaction {
  int part = -1;               ///< index into Bit::parts
  CutRecord cut;               ///< for cutting parts
  ContactRecord contact;       ///< for contact parts

  bool active() const { return cut.removed_volume_mm3 > 0 || contact.area_mm2 > 0; }
};

/// Everything an engine reports for one step.
struct StepInteractions {
  std::vector<Interaction> parts;  ///< one per bit part, indexed like Bit::parts
  std::vector<Flag> flags;
  /// False for a step the engine moved the bit through without measuring it (the exact engine
  /// in a warm-up, brep.warmup; or outside its region of interest's time window): its records
  /// are empty, not measured zeros, and the results files leave them blank.
  bool recorded = true;
};

}  // namespace bitsim::core
