// The Python module's progress and cancellation (python_progress.hpp).
#include "python/python_progress.hpp"

#include <utility>

namespace bitsim::python {

namespace py = pybind11;

PythonProgress::PythonProgress(py::object callback) : callback_(std::move(callback)) {
  const py::module_ threading = py::module_::import("threading");
  if (threading.attr("current_thread")().is(threading.attr("main_thread")())) interrupt_.emplace();
}

PythonProgress::~PythonProgress() = default;

void PythonProgress::on_step(std::size_t done, std::size_t total) {
  if (callback_.is_none() || failed_.load()) return;
  py::gil_scoped_acquire gil;
  call(py::int_(done), total);
}

void PythonProgress::on_progress(double done, std::size_t total) {
  if (callback_.is_none() || failed_.load()) return;
  py::gil_scoped_acquire gil;
  call(py::float_(done), total);
}

void PythonProgress::call(const py::object& done, std::size_t total) {
  try {
    callback_(done, total);
  } catch (py::error_already_set& e) {
    error_.emplace(std::move(e));
    failed_.store(true);
  }
}

bool PythonProgress::cancelled() const { return failed_.load() || (interrupt_ && interrupt_->requested()); }

void PythonProgress::rethrow() {
  if (!error_) return;
  py::error_already_set error = std::move(*error_);
  error_.reset();
  throw error;
}

}  // namespace bitsim::python
