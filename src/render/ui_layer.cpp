// A caller's ImGui context drawn through the OpenGL 3 backend (one backend per context).
#include "render/ui_layer.h"

#include <imgui.h>
#include <imgui_impl_opengl3.h>

#include "render/current_imgui.h"
#include "render/renderer.h"

namespace ambient::render {

UiLayer::UiLayer(ImGuiContext* ui) : ui_(ui) {
  CurrentImGui scope(ui_);
  if (!ImGui_ImplOpenGL3_Init("#version 330 core"))
    throw RenderError("render: ImGui OpenGL 3 backend failed to initialise for the panels");
  // NewFrame of the backend creates the shader, buffers and font texture when missing
  ImGui_ImplOpenGL3_NewFrame();
}

UiLayer::~UiLayer() {
  CurrentImGui scope(ui_);
  ImGui_ImplOpenGL3_Shutdown();
}

void UiLayer::draw() {
  CurrentImGui scope(ui_);
  if (ImDrawData* data = ImGui::GetDrawData()) ImGui_ImplOpenGL3_RenderDrawData(data);
}

}  // namespace ambient::render
