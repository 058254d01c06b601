// The process-wide ImGui lock.
#include "render/imgui_lock.h"

namespace ambient::render {

std::recursive_mutex& imguiLock() {
  static std::recursive_mutex lock;
  return lock;
}

}  // namespace ambient::render
