#pragma once
/// @file progress.hpp
/// @brief The command line's core::ProgressHook: a one-line progress bar on stderr, and Ctrl-C
/// (SIGINT) as a request to stop the run.

#include <chrono>
#include <cstddef>
#include <string>
#include <utility>

#include "core/run/simulation.hpp"
#include "tools/interrupt.hpp"

namespace bitsim::tools {

/// "m:ss", or "h:mm:ss" from an hour on; whole seconds, truncated.
std::string clock_text(double seconds);

struct ProgressOptions {
  bool show = true;                ///< false (--quiet): never draw; SIGINT still cancels
  double redraw_interval_s = 0.1;  ///< the bar is redrawn at most this often (and at the end)
  int log_every_pct = 5;           ///< without a terminal: a line each time this much more is done
  std::string label;               ///< printed before the bar, e.g. "simulate"
  std::string unit = "steps";      ///< what is counted, after "151/360"

  /// The options of a command's bar: labelled `label`, drawn unless `quiet`.
  static ProgressOptions of(std::string label, bool quiet, std::string unit = "steps") {
    ProgressOptions options;
    options.show = !quiet;
    options.label = std::move(label);
    options.unit = std::move(unit);
    return options;
  }
};

/// Draws "<label> [####----]  42%  151/360 steps  0:12 elapsed  ETA 0:17" on stderr, redrawn
/// in place, when options.show and stderr is a terminal. When stderr is a file or a pipe (a
/// batch job's log) it prints instead a plain line each time another `log_every_pct` of the
/// work is done, "<label>: 40% (144/360 steps), 0:12 elapsed, ETA 0:17", and one at the end;
/// nothing at all with show false. The last step's bar ends its line. The ETA extrapolates the time per step since the
/// first step began, so the engine's set-up before it does not distort it.
///
/// Cancellation: from construction to destruction, Ctrl-C is a request to stop (InterruptRequest),
/// and cancelled() returns true once it came; run_simulation then stops before its next step
/// with Cancelled("cancelled at step N"). Only one TerminalProgress may exist at a time.
class TerminalProgress final : public core::ProgressHook {
public:
  explicit TerminalProgress(ProgressOptions options);
  /// Ends the bar's line (finish); Ctrl-C acts as before again.
  ~TerminalProgress() override;
  TerminalProgress(const TerminalProgress&) = delete;
  TerminalProgress& operator=(const TerminalProgress&) = delete;

  void on_step(std::size_t done, std::size_t total) override;
  /// The same with a fractional count (a sweep: whole sets done plus the running sets' parts);
  /// the count shown is its whole part. Not thread-safe: callers from several threads must
  /// serialise their calls, and their cancelled() polls.
  void on_progress(double done, std::size_t total) override;
  bool cancelled() const override;

  /// Ends the bar's line, if one was drawn, so that later output starts on a fresh line.
  /// Drawing resumes on a new line if on_step is called again.
  void finish();

private:
  using Clock = std::chrono::steady_clock;

  void draw(double done, std::size_t total, Clock::time_point now);
  void log(double done, std::size_t total, Clock::time_point now);
  std::string eta_text(double done, std::size_t total, Clock::time_point now) const;

  ProgressOptions options_;
  bool drawing_;                          // options_.show and stderr is a terminal
  bool logging_;                          // options_.show and stderr is not a terminal
  int next_log_pct_;                      // the share of the work (%) the next logged line waits for
  Clock::time_point created_;
  mutable Clock::time_point first_poll_;  // the first cancelled() poll: just before step 0
  mutable bool polled_ = false;
  Clock::time_point last_draw_;
  bool line_open_ = false;                // a bar is on the current line
  std::size_t last_width_ = 0;            // characters of the bar last drawn
  InterruptRequest interrupt_;
};

}  // namespace bitsim::tools
