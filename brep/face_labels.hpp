#pragma once
/// @file face_labels.hpp
/// @brief What the label of an exact solid's face says it is (ExactSolid carries one per face,
/// booleans hand it on): how the measures tell the rock's surface from a part's.

#include "core/bit/bit.hpp"

namespace bitsim::brep::face_label {

constexpr int rock = 0;        ///< the rock's surface (and anything built without labels)
constexpr int sweep_back = 2;  ///< a sweep's start: the part's back at its first pose
constexpr int sweep_wall = 3;  ///< a sweep's side: where the part's silhouette passed
constexpr int clip = 4;        ///< the box a region of interest is cut out with
/// Where a step's chip starts: the front that cut it off the chip of the steps before.
constexpr int step_back = 5;
/// A sweep's end, the part's front at its last pose: sweep_front + the face's CutterRegion.
constexpr int sweep_front = 8;
/// The same for the sweeps that cut a window's chip at the steps' ends (chip_split.hpp).
constexpr int step_front = 12;
/// The front of such a sweep while its cut is made, told from the fronts of the cuts before
/// it: the cut becomes step_front on the part before it and step_back on the part after.
constexpr int fresh_cut = 16;
/// A contact part's face: part_facet + the index of the triangle of the part's mesh it lies on,
/// so that an overlap says where on the part the rock is. Above every other label.
constexpr int part_facet = 1 << 24;
constexpr bool is_part(int label) { return label >= part_facet; }

constexpr int front(core::CutterRegion region, int base = sweep_front) { return base + static_cast<int>(region); }
constexpr bool in_range(int label, int base) { return label >= base && label < base + core::cutter_region_count; }
constexpr bool is_front(int label) { return in_range(label, sweep_front) || in_range(label, step_front); }
constexpr core::CutterRegion front_region(int label) {
  return static_cast<core::CutterRegion>(label - (in_range(label, sweep_front) ? sweep_front : step_front));
}

}  // namespace bitsim::brep::face_label
