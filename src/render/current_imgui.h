#pragma once
// CurrentImGui: makes an ImGui context current for its lifetime, then the one current before
// again (the text layer's and a session's panels share one ImGui library, whose current
// context is a single global).
#include <imgui.h>

namespace ambient::render {

class CurrentImGui {
 public:
  explicit CurrentImGui(ImGuiContext* ctx) : previous_(ImGui::GetCurrentContext()) {
    ImGui::SetCurrentContext(ctx);
  }
  ~CurrentImGui() { ImGui::SetCurrentContext(previous_); }
  CurrentImGui(const CurrentImGui&) = delete;
  CurrentImGui& operator=(const CurrentImGui&) = delete;

 private:
  ImGuiContext* previous_;
};

}  // namespace ambient::render
