// parallelFor: a shared atomic counter over std::thread workers.
#include "sim/parallel.h"
#include "sim/stop.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace ambient::sim {

void parallelFor(int n, int jobs, const std::function<void(int)>& fn,
                 const std::function<void(int done, int total)>& progress) {
  if (n <= 0) return;
  if (jobs <= 0) jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  jobs = std::min(jobs, n);

  std::atomic<int> next{0};
  std::atomic<bool> failed{false};
  std::mutex mutex;  // guards done, the first error and the progress callback
  int done = 0;
  int error_index = n;
  std::exception_ptr error;

  // each worker takes the next index until none are left or one has failed
  auto worker = [&] {
    for (;;) {
      const int i = next.fetch_add(1);
      if (i >= n || failed.load()) return;
      try {
        throwIfStopRequested();  // a signal: no new index starts (stop.h)
        fn(i);
        std::lock_guard<std::mutex> lock(mutex);
        ++done;
        if (progress) progress(done, n);
      } catch (...) {
        std::lock_guard<std::mutex> lock(mutex);
        if (i < error_index) {
          error_index = i;
          error = std::current_exception();
        }
        failed = true;
      }
    }
  };

  // the calling thread works too
  std::vector<std::thread> threads;
  threads.reserve(jobs - 1);
  for (int k = 1; k < jobs; ++k) threads.emplace_back(worker);
  worker();
  for (std::thread& t : threads) t.join();
  if (error) std::rethrow_exception(error);
}

}  // namespace ambient::sim
