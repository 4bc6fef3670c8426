#pragma once
/// @file refinement.hpp
/// @brief What `refine` made of a result's flags, for the report: a refine folder (refined.json
/// and its refined/ results, docs/screening.md) read as the refined result plus each flag's
/// verdict (docs/report.md).

#include <filesystem>

#include <nlohmann/json.hpp>

namespace bitsim::report {

/// True for a folder `refine` wrote (it holds refined.json).
bool is_refine_folder(const std::filesystem::path& folder);

/// The refined results folder of refine folder `folder` (refined.json's refined_folder).
/// @throw core::InputError naming refined.json when it does not read as refine's.
std::filesystem::path refined_results(const std::filesystem::path& folder);

/// {flags, refined_flags, real_flags, by_reason [{reason, flags, refined, real}], rows [{part,
/// reason, t0_s, t1_s, value, real, voxel, exact, effect}] (voxel and exact: the window's removed
/// volume, largest contact volume, area and penetration; exact and real null for a flag `refine
/// --top` left out), loads {voxel, refined} (mean WOB, TOB, side force, MSE)} from `folder`'s
/// refined.json.
/// @throw core::InputError naming refined.json when it does not read as refine's.
nlohmann::ordered_json refinement(const std::filesystem::path& folder);

}  // namespace bitsim::report
