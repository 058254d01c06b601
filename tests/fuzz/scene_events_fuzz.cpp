// libFuzzer target: scenes with timed [[event]]s, loaded and run through their events (input
// format and budget: scene_events_input.h).
#include <cstddef>
#include <cstdint>

#include "scene_events_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  ambient::fuzz::runSceneEvents({reinterpret_cast<const char*>(data), size});
  return 0;
}
