#pragma once
/// @file measures.hpp
/// @brief Internal to bitsim::brep: what the exact engine measures on the solids its booleans
/// give (core/physics/interaction.hpp), from their labelled surfaces (face_labels.hpp). Plain
/// arithmetic in double on the surface rounded to double, which the exact one is within an ulp of.

#include <array>
#include <memory>
#include <vector>

#include "brep/exact_solid.hpp"
#include "core/physics/interaction.hpp"
#include "core/base/pose.hpp"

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
/// step's volume each cutter region swept.
struct ChipFront {
  std::array<double, core::cutter_region_count> region_weight{};  ///< Σ area · advance along the normal
};

/// The front of `chip` at the end of a step whose start pose is `from` and end pose `to`.
ChipFront chip_front(const LabelledMesh& chip, const core::Pose& from, const core::Pose& to);

/// A sweep's chip and, among its faces, the rock surface it was cut from (those labelled
/// face_label::rock), for the depth of cut of the pieces the chip is cut into.
class UncutSurface {
public:
  explicit UncutSurface(const LabelledMesh& chip);
  UncutSurface(UncutSurface&&) noexcept;
  ~UncutSurface();

  /// The depth of cut of `piece`, a piece of the chip: the largest separation of the surface
  /// the sweep leaves in the rock (the piece's faces labelled face_label::sweep_wall) and the
  /// uncut one, from each corner of each face of the new surface along the face's normal to
  /// where that line leaves the chip through the uncut surface. A faceted surface's normals
  /// lean by up to half its facets' angle, which adds up to 1 / cos of it (a table faceted to
  /// brep.tolerance = 0.05 mm: 0.6 %). 0 when no such line leaves it (a chip with no new
  /// surface yet, as where a table's front enters the rock).
  double depth(const LabelledMesh& piece) const;

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// The record of one step's chip, from its sums, the front it ends on and its depth
/// (UncutSurface::depth): centroid, rock normal, regions (the volume split as the front's
/// weights, all face when it has none) and depth.
core::CutRecord cut_record(const ChipSums& sums, const ChipFront& front, double depth_mm);

/// The record of a contact part's overlap with the rock (part ∩ rock), the part placed by
/// `part_to_world` (B -> W): the part's faces inside the rock give the area, normal, centroid and
/// patches, and, by their labels (face_label::part_facet), the area and its centre (in B) facet
/// by facet; the penetration is the largest distance to the rock's faces of their vertices and of
/// the feet of the rock's vertices on them.
core::ContactRecord contact_record(const LabelledMesh& overlap, const core::Pose& part_to_world);

}  // namespace bitsim::brep
