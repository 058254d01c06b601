#pragma once
// GlfwInput: GLFW's callbacks turned into the session's input events. The cursor comes in
// window coordinates and goes out in framebuffer pixels (HiDPI displays have more of them).
#include <functional>

#include "viewer/input.h"

struct GLFWwindow;

namespace ambient::window {

class GlfwInput {
 public:
  using Send = std::function<void(const viewer::InputEvent&)>;
  // Installs the callbacks on `window` (which must outlive this object).
  GlfwInput(GLFWwindow* window, Send send);
  ~GlfwInput();
  GlfwInput(const GlfwInput&) = delete;
  GlfwInput& operator=(const GlfwInput&) = delete;

  // the framebuffer's size and the display's content scale now
  viewer::Resize currentSize() const;

 private:
  static GlfwInput& of(GLFWwindow* w);
  static void onCursor(GLFWwindow* w, double x, double y);
  static void onButton(GLFWwindow* w, int button, int action, int mods);
  static void onScroll(GLFWwindow* w, double dx, double dy);
  static void onKey(GLFWwindow* w, int key, int scancode, int action, int mods);
  static void onChar(GLFWwindow* w, unsigned codepoint);
  static void onFramebuffer(GLFWwindow* w, int width, int height);
  void modifiers(int mods);

  GLFWwindow* window_;
  Send send_;
};

}  // namespace ambient::window
