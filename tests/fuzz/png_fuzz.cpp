// libFuzzer target: the PNG reader behind `ambient compare` (input: the file's bytes).
#include "png_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  ambient::fuzz::decodePngInput(data, size);
  return 0;
}
