// GLFW callbacks -> viewer::InputEvent.
#include "window/glfw_input.h"

#include <GLFW/glfw3.h>

#include <optional>

namespace ambient::window {
namespace {

// GLFW's key code -> the session's key, by the table's GLFW column (viewer/keys.h); the
// keypad's Enter is Enter too
std::optional<viewer::Key> keyOf(int glfw_key) {
  switch (glfw_key) {
#define AMBIENT_GLFW_CASE(name, glfw, dom) \
  case GLFW_KEY_##glfw: return viewer::Key::name;
    AMBIENT_KEYS(AMBIENT_GLFW_CASE)
#undef AMBIENT_GLFW_CASE
    case GLFW_KEY_KP_ENTER: return viewer::Key::Enter;
    default: return std::nullopt;
  }
}

}  // namespace

GlfwInput::GlfwInput(GLFWwindow* window, Send send) : window_(window), send_(std::move(send)) {
  glfwSetWindowUserPointer(window_, this);
  glfwSetCursorPosCallback(window_, onCursor);
  glfwSetMouseButtonCallback(window_, onButton);
  glfwSetScrollCallback(window_, onScroll);
  glfwSetKeyCallback(window_, onKey);
  glfwSetCharCallback(window_, onChar);
  glfwSetFramebufferSizeCallback(window_, onFramebuffer);
}

GlfwInput::~GlfwInput() {
  glfwSetCursorPosCallback(window_, nullptr);
  glfwSetMouseButtonCallback(window_, nullptr);
  glfwSetScrollCallback(window_, nullptr);
  glfwSetKeyCallback(window_, nullptr);
  glfwSetCharCallback(window_, nullptr);
  glfwSetFramebufferSizeCallback(window_, nullptr);
  glfwSetWindowUserPointer(window_, nullptr);
}

GlfwInput& GlfwInput::of(GLFWwindow* w) { return *static_cast<GlfwInput*>(glfwGetWindowUserPointer(w)); }

viewer::Resize GlfwInput::currentSize() const {
  int w = 0, h = 0;
  glfwGetFramebufferSize(window_, &w, &h);
  float sx = 1, sy = 1;
  glfwGetWindowContentScale(window_, &sx, &sy);
  return {w, h, sy > 0 ? sy : 1};
}

void GlfwInput::onCursor(GLFWwindow* w, double x, double y) {
  // window coordinates -> framebuffer pixels
  int ww = 0, wh = 0, fw = 0, fh = 0;
  glfwGetWindowSize(w, &ww, &wh);
  glfwGetFramebufferSize(w, &fw, &fh);
  const double sx = ww > 0 ? double(fw) / ww : 1, sy = wh > 0 ? double(fh) / wh : 1;
  of(w).send_(viewer::MouseMove{float(x * sx), float(y * sy)});
}

void GlfwInput::modifiers(int mods) {
  send_(viewer::Modifiers{(mods & GLFW_MOD_CONTROL) != 0, (mods & GLFW_MOD_SHIFT) != 0, (mods & GLFW_MOD_ALT) != 0,
                          (mods & GLFW_MOD_SUPER) != 0});
}

void GlfwInput::onButton(GLFWwindow* w, int button, int action, int mods) {
  of(w).modifiers(mods);
  if (button >= 0 && button < 3) of(w).send_(viewer::MouseButton{button == GLFW_MOUSE_BUTTON_RIGHT ? 1 : button == GLFW_MOUSE_BUTTON_MIDDLE ? 2 : 0, action == GLFW_PRESS});
}

void GlfwInput::onScroll(GLFWwindow* w, double dx, double dy) { of(w).send_(viewer::Wheel{float(dx), float(dy)}); }

void GlfwInput::onKey(GLFWwindow* w, int key, int, int action, int mods) {
  // the modifier keys themselves report the new state through mods only after the press
  const bool press = action != GLFW_RELEASE;
  int m = mods;
  if (key == GLFW_KEY_LEFT_CONTROL || key == GLFW_KEY_RIGHT_CONTROL) m = press ? (m | GLFW_MOD_CONTROL) : (m & ~GLFW_MOD_CONTROL);
  if (key == GLFW_KEY_LEFT_SHIFT || key == GLFW_KEY_RIGHT_SHIFT) m = press ? (m | GLFW_MOD_SHIFT) : (m & ~GLFW_MOD_SHIFT);
  if (key == GLFW_KEY_LEFT_ALT || key == GLFW_KEY_RIGHT_ALT) m = press ? (m | GLFW_MOD_ALT) : (m & ~GLFW_MOD_ALT);
  of(w).modifiers(m);
  if (const auto k = keyOf(key)) of(w).send_(viewer::KeyEvent{*k, press});
}

void GlfwInput::onChar(GLFWwindow* w, unsigned codepoint) { of(w).send_(viewer::TextInput{codepoint}); }

void GlfwInput::onFramebuffer(GLFWwindow* w, int width, int height) {
  GlfwInput& self = of(w);
  viewer::Resize r = self.currentSize();
  r.width = width;
  r.height = height;
  self.send_(r);
}

}  // namespace ambient::window
