// A caller's ImGui context drawn through the OpenGL 3 backend (one backend per context).
#include "render/ui_layer.h"

#include <imgui.h>
#include <imgui_impl_opengl3.h>

#include "render/renderer.h"

namespace ambient::render {
namespace {

// makes `ctx` current for the scope and puts the previous context back
class ContextScope {
 public:
  explicit ContextScope(ImGuiContext* ctx) : previous_(ImGui::GetCurrentContext()) {
    ImGui::SetCurrentContext(ctx);
  }
  ~ContextScope() { ImGui::SetCurrentContext(previous_); }
  ContextScope(const ContextScope&) = delete;
  ContextScope& operator=(const ContextScope&) = delete;

 private:
  ImGuiContext* previous_;
};

}  // namespace

UiLayer::UiLayer(ImGuiContext* ui) : ui_(ui) {
  ContextScope scope(ui_);
  if (!ImGui_ImplOpenGL3_Init("#version 330 core"))
    throw RenderError("render: ImGui OpenGL 3 backend failed to initialise for the panels");
  // NewFrame of the backend creates the shader, buffers and font texture when missing
  ImGui_ImplOpenGL3_NewFrame();
}

UiLayer::~UiLayer() {
  ContextScope scope(ui_);
  ImGui_ImplOpenGL3_Shutdown();
}

void UiLayer::draw() {
  ContextScope scope(ui_);
  if (ImDrawData* data = ImGui::GetDrawData()) ImGui_ImplOpenGL3_RenderDrawData(data);
}

}  // namespace ambient::render
