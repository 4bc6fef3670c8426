#pragma once
/// @file series_export.hpp
/// @brief `simulate --export-series N`: the run as ParaView plays it. Every N-th step (for the
/// exact engine, which advances by windows, the first window end at or after it) the hole, the
/// bit placed at that step's pose and the contact parts touching the rock then, each a .vtp in
/// DIR/series/; at the end DIR/series/series.pvd indexes them by time, one dataset part each.

#include <string>
#include <vector>

#include "core/run/case.hpp"
#include "core/run/simulation.hpp"

namespace bitsim::tools {

class SeriesExport : public core::RockObserver {
public:
  /// Exports every `every_steps`-th step (>= 1) of a run of `c` into `folder`/series/.
  SeriesExport(const core::Case& c, std::size_t every_steps, const std::string& folder);

  void at_step_end(const core::StepResult& step, const core::Engine& engine) override;

  /// Writes series.pvd (last, so a series without it is not complete); returns what was written.
  /// @throw RunError when it cannot be written.
  std::string finish() const;

private:
  struct Frame {
    double t_s;
    std::string hole, bit, contacts;  ///< file names in the series folder; contacts "" when none touched
  };
  const core::Case& case_;
  std::size_t every_;
  std::string folder_;
  std::size_t next_ = 0;  ///< the next step index due
  std::vector<Frame> frames_;
};

}  // namespace bitsim::tools
