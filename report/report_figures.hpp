#pragma once
/// @file report_figures.hpp
/// @brief The report's figures as PNG files (DIR/figures/<name>.png), each chart of the page as
/// headless Chromium draws it: for slides and documents. The page itself needs none of them.

#include <string>

namespace bitsim::report {

/// Opens DIR/index.html#figures in headless Chromium (the first of chromium, chromium-browser,
/// google-chrome on PATH; for root without its sandbox, which refuses root), which puts every
/// chart into the page as a PNG data URL, and writes them as DIR/figures/<name>.png, the PNGs an
/// earlier report left there removed first. Returns one line saying what it wrote, or why it
/// wrote nothing (no Chromium installed, Chromium failing or timing out): the page and
/// report.json are complete either way.
std::string write_figures(const std::string& out_dir);

/// Removes the PNGs of DIR/figures (an earlier report's), for a report written without figures.
void remove_figures(const std::string& out_dir);

}  // namespace bitsim::report
