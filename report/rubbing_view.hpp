#pragma once
/// @file rubbing_view.hpp
/// @brief The report's 3D view of where the bit rubbed: a results folder's bit_rubbing.vtp
/// (core/results/rubbing_map.hpp) as the page draws it with three.js (docs/report.md).

#include <filesystem>

#include <nlohmann/json.hpp>

namespace bitsim::report {

/// Coordinates go to the page rounded to this, mm: the drawing needs no more, and the page
/// stays a few megabytes for a whole bit.
constexpr double view_rounding_mm = 0.01;

/// The bit of `folder`'s bit_rubbing.vtp: {positions [x, y, z, ...] (mm, bit frame, rounded to
/// view_rounding_mm), triangles [a, b, c, ...] (into positions), part (per triangle), parts
/// [{name, contact_part}], contact_share_pct and rubbing_work_J (per triangle), colour_scale
/// [{share_pct, rgb}], never_in_contact_rgb}; null when the folder has no map (a sweep's set,
/// or a result of an older bitsim).
/// @throw core::InputError naming the file when it is there but does not read as a map.
nlohmann::ordered_json rubbing_view(const std::filesystem::path& folder);

}  // namespace bitsim::report
