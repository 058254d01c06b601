#pragma once
// One process-wide request to stop: set by the CLI's SIGINT/SIGTERM handler, checked by every
// long loop (each integrator step, each sweep point, each rendered frame), so any command stops
// within a fraction of a second in any phase. The loops deep inside throw Stopped, which
// unwinds through the layers (temporary files are removed on the way, see image/atomic_file.h)
// to main, which exits with 128 + the signal; a loop that can end with something complete
// (a shorter video) checks stopRequested() and finishes instead.
#include <exception>

namespace ambient::sim {

// Records the request; async-signal-safe (one lock-free atomic). Returns the previous signal
// (0 if this is the first request).
int requestStop(int signal) noexcept;
bool stopRequested() noexcept;
int stopSignal() noexcept;  // the signal number of the first request, 0 if none
// Forgets any request (tests only).
void clearStopRequest() noexcept;

// Thrown by throwIfStopRequested(): not a failure, the user asked.
class Stopped : public std::exception {
 public:
  explicit Stopped(int signal) : signal_(signal) {}
  int signal() const { return signal_; }
  const char* what() const noexcept override { return "stopped by a signal"; }

 private:
  int signal_;
};

inline void throwIfStopRequested() {
  if (stopRequested()) throw Stopped(stopSignal());
}

}  // namespace ambient::sim
