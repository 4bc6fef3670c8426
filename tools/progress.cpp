// The progress bar of TerminalProgress (progress.hpp).
#include "tools/progress.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdio>
#include <unistd.h>

namespace bitsim::tools {
namespace {

constexpr int bar_cells = 24;

double seconds_between(std::chrono::steady_clock::time_point from, std::chrono::steady_clock::time_point to) {
  return std::chrono::duration<double>(to - from).count();
}

}  // namespace

std::string clock_text(double seconds) {
  const long total = static_cast<long>(std::max(0.0, seconds));
  char text[32];
  if (total >= 3600)
    std::snprintf(text, sizeof text, "%ld:%02ld:%02ld", total / 3600, total / 60 % 60, total % 60);
  else
    std::snprintf(text, sizeof text, "%ld:%02ld", total / 60, total % 60);
  return text;
}

TerminalProgress::TerminalProgress(ProgressOptions options)
    : options_(std::move(options)),
      drawing_(options_.show && ::isatty(STDERR_FILENO) == 1),
      logging_(options_.show && !drawing_),
      next_log_pct_(std::max(1, options_.log_every_pct)),
      created_(Clock::now()),
      first_poll_(created_),
      last_draw_(created_ - std::chrono::hours(1)) {}

TerminalProgress::~TerminalProgress() { finish(); }

bool TerminalProgress::cancelled() const {
  if (!polled_) {
    polled_ = true;
    first_poll_ = Clock::now();
  }
  return interrupt_.requested();
}

void TerminalProgress::on_step(std::size_t done, std::size_t total) {
  on_progress(static_cast<double>(done), total);
}

void TerminalProgress::on_progress(double done, std::size_t total) {
  if (logging_) log(done, total, Clock::now());
  if (!drawing_) return;
  const Clock::time_point now = Clock::now();
  const bool last = done >= static_cast<double>(total);
  if (!last && seconds_between(last_draw_, now) < options_.redraw_interval_s) return;
  draw(done, total, now);
  last_draw_ = now;
  if (last) finish();
}

std::string TerminalProgress::eta_text(double done, std::size_t total, Clock::time_point now) const {
  if (!(done > 0)) return "--:--";
  const double per_unit = seconds_between(first_poll_, now) / done;
  return clock_text(per_unit * std::max(0.0, static_cast<double>(total) - done));
}

void TerminalProgress::log(double done, std::size_t total, Clock::time_point now) {
  const double fraction = total > 0 ? std::min(1.0, done / static_cast<double>(total)) : 1.0;
  const int pct = static_cast<int>(fraction * 100);
  if (pct < next_log_pct_) return;
  const int every = std::max(1, options_.log_every_pct);
  next_log_pct_ = pct >= 100 ? 101 : std::min(100, (pct / every + 1) * every);  // 101: the end is logged
  std::fprintf(stderr, "%s%s%d%% (%zu/%zu %s), %s elapsed, ETA %s\n", options_.label.c_str(),
               options_.label.empty() ? "" : ": ", pct, static_cast<std::size_t>(done), total, options_.unit.c_str(),
               clock_text(seconds_between(created_, now)).c_str(), eta_text(done, total, now).c_str());
  std::fflush(stderr);
}

void TerminalProgress::draw(double done, std::size_t total, Clock::time_point now) {
  const double fraction = total > 0 ? std::min(1.0, done / static_cast<double>(total)) : 1.0;
  const int filled = static_cast<int>(fraction * bar_cells);
  std::string bar(static_cast<std::size_t>(filled), '#');
  bar.resize(bar_cells, '-');
  const double elapsed = seconds_between(created_, now);
  const std::string eta = eta_text(done, total, now);
  char text[256];
  std::snprintf(text, sizeof text, "%s%s[%s] %3d%%  %zu/%zu %s  %s elapsed  ETA %s", options_.label.c_str(),
                options_.label.empty() ? "" : " ", bar.c_str(), static_cast<int>(fraction * 100),
                static_cast<std::size_t>(done), total, options_.unit.c_str(), clock_text(elapsed).c_str(), eta.c_str());
  std::string line = text;
  const std::size_t width = line.size();
  if (width < last_width_) line.append(last_width_ - width, ' ');  // cover a longer previous bar
  std::fprintf(stderr, "\r%s", line.c_str());
  std::fflush(stderr);
  last_width_ = width;
  line_open_ = true;
}

void TerminalProgress::finish() {
  if (!line_open_) return;
  std::fputc('\n', stderr);
  std::fflush(stderr);
  line_open_ = false;
  last_width_ = 0;
}

}  // namespace bitsim::tools
