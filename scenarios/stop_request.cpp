#include "scenarios/stop_request.hpp"

#include <fmt/format.h>

#include <atomic>
#include <csignal>
#include <cstring>

namespace ppsbed::scenarios {
namespace {
std::atomic<int> g_stop{0};
static_assert(std::atomic<int>::is_always_lock_free, "the signal handler needs a lock-free flag");

void onSignal(int signal) { requestStop(signal); }
}  // namespace

RunInterrupted::RunInterrupted(int signal, double t)
    : std::runtime_error(fmt::format("interrupted by {} at t = {:.3f} s", strsignal(signal), t)),
      signal_(signal),
      t_(t) {}

void requestStop(int signal) {
  int none = 0;
  g_stop.compare_exchange_strong(none, signal);  // the first signal is the one reported
}
int stopRequested() { return g_stop.load(std::memory_order_relaxed); }
void clearStopRequest() { g_stop.store(0); }

StopOnSignals::StopOnSignals() {
  clearStopRequest();
  struct sigaction sa {};
  sa.sa_handler = onSignal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, &old_int_);
  sigaction(SIGTERM, &sa, &old_term_);
}

StopOnSignals::~StopOnSignals() {
  sigaction(SIGINT, &old_int_, nullptr);
  sigaction(SIGTERM, &old_term_, nullptr);
}

}  // namespace ppsbed::scenarios
