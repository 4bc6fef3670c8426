// The SIGINT flag behind InterruptRequest (interrupt.hpp).
#include "tools/interrupt.hpp"

#include <atomic>
#include <csignal>

namespace bitsim::tools {
namespace {

// Written by the signal handler, read by the stepping loop: a lock-free atomic is the one
// kind of shared object a handler may touch.
std::atomic<bool> interrupted{false};
static_assert(std::atomic<bool>::is_always_lock_free, "the SIGINT flag must be lock-free");

// The action before ours: the handler hands a second Ctrl-C to it, and the destructor puts it
// back. Set before our handler is installed and not changed while it is (one InterruptRequest
// at a time).
struct sigaction previous_action {};

extern "C" void on_interrupt(int signal) {
  if (!interrupted.exchange(true, std::memory_order_relaxed)) return;
  // The second: the previous action takes it (the process ends, or Python raises
  // KeyboardInterrupt). sigaction and raise are async-signal-safe.
  ::sigaction(SIGINT, &previous_action, nullptr);
  ::raise(signal);
}

}  // namespace

InterruptRequest::InterruptRequest() {
  interrupted.store(false, std::memory_order_relaxed);
  // A process started with SIGINT ignored keeps ignoring it, as the shell intended: Ctrl-C at
  // the terminal is not meant for it.
  if (::sigaction(SIGINT, nullptr, &previous_action) != 0 || previous_action.sa_handler == SIG_IGN) return;
  struct sigaction action {};
  action.sa_handler = on_interrupt;
  sigemptyset(&action.sa_mask);
  handler_installed_ = ::sigaction(SIGINT, &action, nullptr) == 0;
}

InterruptRequest::~InterruptRequest() {
  if (handler_installed_) ::sigaction(SIGINT, &previous_action, nullptr);
}

bool InterruptRequest::requested() const { return interrupted.load(std::memory_order_relaxed); }

}  // namespace bitsim::tools
