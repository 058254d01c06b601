#pragma once
// Exit codes and the errors the CLI maps onto them.
#include <stdexcept>
#include <string>

namespace ambient::app {

// a render stopped by a signal exits with 128 + the signal (130 for SIGINT, 143 for SIGTERM);
// a valid shorter output may remain
enum ExitCode : int {
  kOk = 0,
  kMismatch = 1,        // compare: images differ beyond the tolerance
  kBadInput = 2,        // bad scene file, option or input image
  kSimulationFailed = 3,
  kOutputFailed = 4,    // rendering or encoding failed
};

// A bad command-line option (exit 2).
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Writing an output file failed part-way (a full disk, an I/O error): exit 4.
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The simulation stopped (non-finite state, vortex inside the body...): says when and why.
class SimulationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace ambient::app
