#pragma once
/// @file report_data.hpp
/// @brief What `bitsim report` shows, as one JSON document (report.json): read from results
/// folders (docs/results.md), every plotted series and every metric with the name of its formula,
/// so that tests check the numbers the page draws (docs/report.md).

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace bitsim::report {

/// The longest series the page draws: longer ones are reduced to this many points by taking,
/// per run of consecutive steps, the mean (loads) or the largest value (the load-swing map).
constexpr std::size_t max_series_points = 2000;
constexpr std::size_t max_swing_columns = 720;

/// The report of `folders`: results folders (shown side by side in that order) and sweep folders
/// (those holding sweep.json: their table and rubbing curves).
/// @throw core::InputError naming the folder or file that is not a complete result.
nlohmann::ordered_json report_data(const std::vector<std::string>& folders);

}  // namespace bitsim::report
