// The stop request: one atomic int, written from a signal handler, read by the long loops.
#include "sim/stop.h"

#include <atomic>

namespace ambient::sim {
namespace {

std::atomic<int> g_signal{0};
static_assert(std::atomic<int>::is_always_lock_free, "a signal handler may only use lock-free atomics");

}  // namespace

int requestStop(int signal) noexcept {
  int expected = 0;
  g_signal.compare_exchange_strong(expected, signal, std::memory_order_relaxed);
  return expected;
}
bool stopRequested() noexcept { return g_signal.load(std::memory_order_relaxed) != 0; }
int stopSignal() noexcept { return g_signal.load(std::memory_order_relaxed); }
void clearStopRequest() noexcept { g_signal.store(0, std::memory_order_relaxed); }

}  // namespace ambient::sim
