// libFuzzer target: what a request's headers and target go through before `ambient serve`
// answers it (web/access.h, request_guard.h, url_text.h); the body and what it checks are in
// serve_request_input.h.
#include "serve_request_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  ambient::fuzz::checkServeRequest(data, size);
  return 0;
}
