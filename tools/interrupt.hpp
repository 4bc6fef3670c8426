#pragma once
/// @file interrupt.hpp
/// @brief Ctrl-C (SIGINT) as a request to stop a run rather than the end of the process, for
/// the command line's progress bar and the Python module alike.

namespace bitsim::tools {

/// From construction to destruction, SIGINT sets a process-wide flag instead of its usual
/// action, and requested() returns true once it is set; the previous action is restored on
/// destruction. A second Ctrl-C goes to the previous action (which ends the process, or makes
/// Python raise KeyboardInterrupt), should a single step take too long. A process that started
/// with SIGINT ignored (a background job of a script) is left ignoring it. Only one
/// InterruptRequest may exist at a time.
class InterruptRequest {
public:
  InterruptRequest();
  ~InterruptRequest();
  InterruptRequest(const InterruptRequest&) = delete;
  InterruptRequest& operator=(const InterruptRequest&) = delete;

  /// Whether SIGINT arrived since construction. Safe from any thread.
  bool requested() const;

private:
  bool handler_installed_ = false;
};

}  // namespace bitsim::tools
