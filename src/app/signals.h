#pragma once
// SIGINT / SIGTERM for every command: the first one requests a stop (sim/stop.h), which every
// long loop checks, so the command ends within a second with exit 128 + the signal, its
// temporary files removed (a render finalizes the frames it has as a shorter valid output). A
// second signal removes every temporary file at once and exits, for anything that is stuck.
namespace ambient::app {

void installStopHandlers();
bool stopRequested();
int stopSignal();  // the signal number received, 0 if none

}  // namespace ambient::app
