#pragma once
/// @file measures.hpp
/// @brief Internal to bitsim::brep: what the exact engine measures on the solids its booleans
/// give (core/interaction.hpp), from their labelled surfaces (face_labels.hpp). Plain
/// arithmetic in double on the surface rounded to double, which the exact one is within an ulp of.

#include <array>
#include <vector>

#include "brep/exact_solid.hpp"
#include "core/interaction.hpp"
#include "core/pose.hpp"

namespace bitsim::brep {

/// Sums over a piece of removed rock (rock ∩ a sweep up to some pose) that add up over the
/// pieces it is cut into: a later piece's are the whole's less the earlier one's.
struct ChipSums {
  double volume_mm3 = 0;
  core::Vec3 moment = core::Vec3::Zero();       ///< ∫ x dV, mm^4
  core::Vec3 rock_area = core::Vec3::Zero();    ///< Σ area · outward normal over the rock's faces, mm^2

  ChipSums operator-(const ChipSums& earlier) const;
  ChipSums& operator+=(const ChipSums& other);
};

/// The additive sums of `chip`. From its surface rounded to double: each coordinate within an
/// ulp of the exact one, the volume within about 1e-15 of itself.
ChipSums chip_sums(const LabelledMesh& chip);

/// The part's front where a chip ends (the faces labelled face_label::front): how much of the
/// step's volume each cutter region swept, and the depth of cut.
struct ChipFront {
  std::array<double, core::cutter_region_count> region_weight{};  ///< Σ area · advance along the normal
  std::vector<core::Vec3> points;  ///< the front's vertices
};

/// The front of `chip` at the end of a step whose start pose is `from` and end pose `to`.
ChipFront chip_front(const LabelledMesh& chip, const core::Pose& from, const core::Pose& to);

/// The record of one step's chip, from its sums and the front it ends on: centroid, rock
/// normal, regions (the volume split as the front's weights, all face when it has none) and
/// depth (the front's extent along the rock normal).
core::CutRecord cut_record(const ChipSums& sums, const ChipFront& front);

/// The record of a contact part's overlap with the rock (part ∩ rock):
/// the part's faces inside the rock give the area, normal, centroid and patches; the depth of
/// their vertices below the rock's faces the penetration.
core::ContactRecord contact_record(const LabelledMesh& overlap);

}  // namespace bitsim::brep
