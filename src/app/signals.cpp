// Signal handling: a flag for the runner, temp-file cleanup on a second signal.
#include "app/signals.h"

#include <csignal>
#include <unistd.h>

#include <atomic>

#include "image/atomic_file.h"

namespace ambient::app {
namespace {

std::atomic<int> g_signal{0};

extern "C" void onStop(int sig) {
  // only async-signal-safe calls here
  if (g_signal.exchange(sig) != 0) {
    image::removeAllTempFiles();
    _exit(128 + sig);
  }
}

}  // namespace

void installStopHandlers() {
  struct sigaction sa {};
  sa.sa_handler = onStop;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

bool stopRequested() { return g_signal.load() != 0; }
int stopSignal() { return g_signal.load(); }

}  // namespace ambient::app
