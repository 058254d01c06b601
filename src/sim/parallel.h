#pragma once
// A minimal parallel loop for independent runs (sweeps).
#include <functional>

namespace ambient::sim {

// Runs fn(i) for every i in [0, n) on `jobs` threads (0 = hardware concurrency; never more
// threads than n). Indices are handed out in increasing order, each exactly once; results are
// deterministic as long as fn(i) depends on i only. If any fn throws, the remaining indices are
// skipped and the exception of the lowest failing index is rethrown after all threads joined.
// A stop request (stop.h) is such an exception: no index starts after it, and Stopped is rethrown.
// `progress(done, total)`, if given, is called under a mutex after every finished index.
void parallelFor(int n, int jobs, const std::function<void(int)>& fn,
                 const std::function<void(int done, int total)>& progress = {});

}  // namespace ambient::sim
