// The process-wide ImGui lock.
#include "viewer/imgui_lock.h"

namespace ambient::viewer {

std::recursive_mutex& imguiLock() {
  static std::recursive_mutex lock;
  return lock;
}

}  // namespace ambient::viewer
