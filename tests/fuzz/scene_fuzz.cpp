// libFuzzer target: the scene loader with --set overrides (input format: scene_input.h).
#include <cstddef>
#include <cstdint>

#include "scene_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  ambient::fuzz::loadSceneInput({reinterpret_cast<const char*>(data), size});
  return 0;
}
