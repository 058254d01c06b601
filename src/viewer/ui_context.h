#pragma once
// UiContext: the session's own Dear ImGui context (no window, no ini file), its fonts, and the
// translation of input events into ImGui 1.86's io state (io.MousePos, io.MouseDown[],
// io.KeysDown[] with io.KeyMap, io.AddInputCharacter). A press and release that arrive
// between two frames still reach ImGui: presses are latched for one frame.
#include <array>

#include "viewer/input.h"

struct ImGuiContext;

namespace ambient::viewer {

class UiContext {
 public:
  explicit UiContext(float ui_scale);
  ~UiContext();
  UiContext(const UiContext&) = delete;
  UiContext& operator=(const UiContext&) = delete;

  ImGuiContext* context() const { return ctx_; }
  // Feeds one event to ImGui's io (mouse, wheel, keys, modifiers, text).
  void handle(const InputEvent& event);
  // Starts a frame of width × height px that took dt_s seconds; makes the context current.
  void newFrame(int width, int height, double dt_s);
  // Ends the frame (ImGui::Render); its draw data is what the renderer draws.
  void endFrame();
  // Whether the last frame's panels took the mouse (a drag on a panel is no pan).
  bool wantsMouse() const;
  // Whether a widget holds the keyboard as the last frame ended (a field being typed into or
  // still dragged). Not ImGui's WantCaptureKeyboard: that is computed as a frame begins, so
  // the frame that lets go of a dragged field still says it is held.
  bool wantsKeyboard() const;
  // Whether a mouse button was released since the last frame. Then wantsKeyboard() is stale:
  // it may still say a field is held by the mouse, and a key that arrives with the release,
  // before the next frame (a busy machine, a browser's batch), is no typing.
  bool releasedSinceFrame() const { return released_since_frame_; }
  void makeCurrent() const;

 private:
  ImGuiContext* ctx_ = nullptr;
  std::array<bool, 3> mouse_down_{}, mouse_latch_{};
  bool released_since_frame_ = false;
  std::array<bool, static_cast<int>(Key::Count)> key_down_{}, key_latch_{};
};

}  // namespace ambient::viewer
