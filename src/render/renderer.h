#pragma once
// Renderer: draws a viz::Frame with OpenGL 3.3 core into a target it is given (render_target.h),
// at a viewport given on each draw. It owns shaders, buffers and the text layer's ImGui
// context, not the GL context: create it with the context current that its targets draw in
// (an OffscreenTarget makes its own current), use it and destroy it there, on one thread.
// OffscreenRenderer (offscreen_renderer.h) pairs one with an OffscreenTarget for batch work.
#include <memory>
#include <stdexcept>

#include "render/render_target.h"
#include "viz/frame.h"

namespace ambient::render {

class RenderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct RendererOptions {
  // opaque axis-aligned strokes first on a covering panel drawn on the CPU (AxisLineRaster)
  // where the target takes row uploads. Off draws them as capsules, the reference its tests
  // compare with.
  bool cpu_axis_lines = true;
};

class Renderer {
 public:
  // Compiles the shaders and sets up the text layer in the current GL context. Throws
  // RenderError (also when no context is current).
  explicit Renderer(const RendererOptions& options = {});
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Draws `frame` into `viewport` of `target` (binding the target first): the frame's pixel
  // (0, 0), its top-left, lands on the viewport's top-left pixel, and nothing outside the
  // viewport changes. The viewport's size must equal the frame's and lie inside the target;
  // the target's context must be the one the renderer was created in. Leaves the target
  // bound and GL state (blend, scissor, stencil, viewport, programs) changed; the caller's
  // ImGui context is current again afterwards. Throws RenderError.
  void draw(const viz::Frame& frame, RenderTarget& target, const Viewport& viewport);
  // the same over the whole target (its size must equal the frame's)
  void draw(const viz::Frame& frame, RenderTarget& target);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ambient::render
