#pragma once
/// @file report_page.hpp
/// @brief `bitsim report`'s output folder: index.html, one self-contained page that opens
/// offline (Chart.js, three.js and the page's own script and style inside it, a Content-Security-Policy
/// that forbids every request), and report.json, the data it draws (report_data.hpp).

#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

namespace bitsim::report {

/// The page for `data` (report_data's document).
std::string report_page(const nlohmann::ordered_json& data);

/// Writes DIR/report.json and DIR/index.html for `folders`, each file written whole or not at
/// all. @throw core::InputError for a folder that is not a complete result, core::RunError when
/// a file cannot be written.
void write_report(const std::vector<std::string>& folders, const std::string& out_dir);

// The page's assets, in the binary (embed_assets.cmake).
std::string_view asset_chartjs();
std::string_view asset_threejs();
std::string_view asset_orbit();
std::string_view asset_page_html();
std::string_view asset_page_js();
std::string_view asset_page_css();

}  // namespace bitsim::report
