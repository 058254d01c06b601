// libFuzzer target: the parser of the messages `ambient serve`'s page sends (input: one
// WebSocket message's bytes).
#include "serve_messages_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  ambient::fuzz::parseServeMessage(data, size);
  return 0;
}
