// Signal handling: the stop request for the loops, temp-file cleanup on a second signal.
#include "app/signals.h"

#include <csignal>
#include <unistd.h>

#include "image/atomic_file.h"
#include "sim/stop.h"

namespace ambient::app {
namespace {

extern "C" void onStop(int sig) {
  // only async-signal-safe calls here
  if (sim::requestStop(sig) != 0) {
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

bool stopRequested() { return sim::stopRequested(); }
int stopSignal() { return sim::stopSignal(); }

}  // namespace ambient::app
