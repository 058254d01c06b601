#pragma once
// Worker processes for `ambient snapshot`: each picture is one `ambient render` of this very
// binary, several at once. Processes rather than threads: every render then has its own
// OSMesa context, llvmpipe state and signal handling, exactly as a user's `ambient render`.
#include <functional>
#include <string>
#include <vector>

namespace ambient::app {

struct WorkerResult {
  int exit_code = -1;   // the worker's exit code; 128 + N when killed by signal N
  std::string errors;   // what it wrote to stderr
  double seconds = 0;   // wall time, s
};

// Runs `ambient ARGS…` once per entry of `commands`, at most `jobs` at a time (0: one per
// core), and returns the results in the same order. When `stop()` turns true the running
// workers get SIGTERM (they remove their temporary files) and are waited for; the ones never
// started get exit_code -1. With more than one job, each worker's llvmpipe rasterizes on one
// thread (LP_NUM_THREADS=1) unless the environment sets it: the cores go to the workers.
std::vector<WorkerResult> runWorkers(const std::vector<std::vector<std::string>>& commands, int jobs,
                                     const std::function<bool()>& stop);

// The path of the running binary (/proc/self/exe).
std::string selfPath();

}  // namespace ambient::app
