#pragma once
// A request to stop a run early. `ppsbed run` installs StopOnSignals (SIGINT, SIGTERM): the
// handler only stores the signal in an atomic; the runner's loop calls throwIfStopRequested()
// once per control period, so a run stops at the next period with every destructor run (the
// worker threads joined, the *.partial files removed) and the command writes a summary that
// says "interrupted".
#include <csignal>
#include <stdexcept>

namespace ppsbed::scenarios {

// Thrown by the loop at the first control period after a stop request.
class RunInterrupted : public std::runtime_error {
 public:
  RunInterrupted(int signal, double t);
  int signal() const { return signal_; }
  double t() const { return t_; }  // the sim time at which the run stopped (s)

 private:
  int signal_;
  double t_;
};

void requestStop(int signal);  // async-signal-safe
int stopRequested();           // the signal of the request, or 0
void clearStopRequest();

inline void throwIfStopRequested(double t) {
  if (const int s = stopRequested()) throw RunInterrupted(s, t);
}

// SIGINT and SIGTERM request a stop while this lives; the previous handlers come back after.
// It starts with no request (an earlier one, of a finished command, is cleared).
class StopOnSignals {
 public:
  StopOnSignals();
  ~StopOnSignals();
  StopOnSignals(const StopOnSignals&) = delete;
  StopOnSignals& operator=(const StopOnSignals&) = delete;

 private:
  struct sigaction old_int_ {};
  struct sigaction old_term_ {};
};

}  // namespace ppsbed::scenarios
