#pragma once
// The few OpenGL calls the window makes to show an image, loaded from the window's own GL
// (glfwGetProcAddress). In this process the plain gl* symbols are libOSMesa's, which draw into
// the session's off-screen context, so the window must never call them.
#include <cstdint>
#include <memory>

namespace ambient::window {

class WindowGl {
 public:
  // Loads the entry points from the context current on this thread. Throws std::runtime_error
  // naming a missing one.
  WindowGl();
  ~WindowGl();
  // Shows an RGBA image (top row first) stretched over the framebuffer of fb_w × fb_h px.
  void show(const uint8_t* rgba, int width, int height, int fb_w, int fb_h);

 private:
  struct Table;
  std::unique_ptr<Table> gl_;
  unsigned texture_ = 0;
  int tex_w_ = 0, tex_h_ = 0;
};

}  // namespace ambient::window
