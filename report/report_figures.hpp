#pragma once
/// @file report_figures.hpp
/// @brief The report's figures as PNG files (DIR/figures/<name>.png), each chart of the page as
/// headless Chromium draws it: for slides and documents. The page itself needs none of them.

#include <string>

namespace bitsim::report {

/// Opens DIR/index.html#figures in headless Chromium (the first of chromium, chromium-browser,
/// google-chrome on PATH; as root it runs without its sandbox), which puts every chart into the
/// page as a PNG data URL, and writes them as DIR/figures/<name>.png. Returns one line saying
/// what it wrote, or why it wrote nothing (no Chromium installed, Chromium failing): the page
/// and report.json are complete either way.
std::string write_figures(const std::string& out_dir);

}  // namespace bitsim::report
