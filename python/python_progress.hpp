#pragma once
/// @file python_progress.hpp
/// @brief The Python module's core::ProgressHook: a Python callable told the work done, and
/// Ctrl-C (or an exception the callable raised) as a request to stop the run.

#include <atomic>
#include <cstddef>
#include <optional>

#include <pybind11/pybind11.h>

#include "core/run/simulation.hpp"
#include "tools/interrupt.hpp"

namespace bitsim::python {

/// Made, and destroyed, with the GIL held; a run then goes on with the GIL released, and each
/// report takes it to call `callback(done, total)`: whole steps from on_step, fractions of sets
/// from on_progress. Reports may come from the run's threads (a sweep's sets), one at a time.
/// An exception the callback raises stops the run; rethrow() raises it again once the run has
/// unwound or ended. Ctrl-C is taken over (InterruptRequest) only when made on Python's main
/// thread, the one Python gives signals to: runs on other threads leave it to Python.
class PythonProgress final : public core::ProgressHook {
public:
  /// `callback` None: nothing is told, Ctrl-C still stops the run.
  explicit PythonProgress(pybind11::object callback);
  ~PythonProgress() override;
  PythonProgress(const PythonProgress&) = delete;
  PythonProgress& operator=(const PythonProgress&) = delete;

  void on_step(std::size_t done, std::size_t total) override;
  void on_progress(double done, std::size_t total) override;
  bool cancelled() const override;

  /// With the GIL held, after the run ended: raises the callback's exception, if it raised one.
  void rethrow();

private:
  void call(const pybind11::object& done, std::size_t total);

  pybind11::object callback_;
  std::optional<tools::InterruptRequest> interrupt_;
  std::atomic<bool> failed_{false};
  std::optional<pybind11::error_already_set> error_;
};

}  // namespace bitsim::python
