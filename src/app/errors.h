#pragma once
// Exit codes, and the errors the CLI maps onto them (the study layer's and its own).
#include "study/errors.h"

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

using study::OutputError;
using study::SimulationError;
using study::UsageError;

}  // namespace ambient::app
