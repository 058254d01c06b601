#pragma once
// SIGINT / SIGTERM during a render: the first asks the runner to stop (it then finalizes a
// shorter valid output or removes it); a second one removes every temporary file and exits.
namespace ambient::app {

void installStopHandlers();
bool stopRequested();
int stopSignal();  // the signal number received, 0 if none

}  // namespace ambient::app
