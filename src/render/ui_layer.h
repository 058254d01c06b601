#pragma once
// UiLayer: draws the panels of a caller's Dear ImGui context (an interactive session's) over a
// frame, with ImGui's OpenGL 3 backend set up inside that context. The renderer's GL context
// must be current whenever a UiLayer is created, drawn or destroyed.
struct ImGuiContext;

namespace ambient::render {

class UiLayer {
 public:
  // Initialises the backend in `ui` and creates its device objects and font texture now, so
  // draw data built after this refers to the texture that exists. Restores ImGui's current
  // context. Throws RenderError.
  explicit UiLayer(ImGuiContext* ui);
  ~UiLayer();
  UiLayer(const UiLayer&) = delete;
  UiLayer& operator=(const UiLayer&) = delete;

  ImGuiContext* context() const { return ui_; }

  // Draws the context's last ImGui::Render() output into the bound framebuffer. Changes GL
  // state; restores ImGui's current context.
  void draw();

 private:
  ImGuiContext* ui_;
};

}  // namespace ambient::render
