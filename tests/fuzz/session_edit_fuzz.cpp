// libFuzzer target: a live session's edits as `ambient serve`'s page sends them, then a frame
// (input format and what counts as a bug: session_edit_input.h).
#include <cstddef>
#include <cstdint>

#include "session_edit_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  ambient::fuzz::runSessionEdits({reinterpret_cast<const char*>(data), size});
  return 0;
}
