#pragma once
// CurrentImGui: makes an ImGui context current for its lifetime, then the one current before
// again (the text layer's and a session's panels share one ImGui library, whose current
// context is a single global), holding the ImGui lock (imgui_lock.h) all the while.
#include <imgui.h>

#include <mutex>

#include "render/imgui_lock.h"

namespace ambient::render {

class CurrentImGui {
 public:
  explicit CurrentImGui(ImGuiContext* ctx) : lock_(imguiLock()), previous_(ImGui::GetCurrentContext()) {
    ImGui::SetCurrentContext(ctx);
  }
  ~CurrentImGui() { ImGui::SetCurrentContext(previous_); }
  CurrentImGui(const CurrentImGui&) = delete;
  CurrentImGui& operator=(const CurrentImGui&) = delete;

 private:
  std::lock_guard<std::recursive_mutex> lock_;  // first in, last out: around the switch and back
  ImGuiContext* previous_;
};

}  // namespace ambient::render
