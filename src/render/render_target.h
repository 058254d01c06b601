#pragma once
// RenderTarget: where a Renderer draws. The renderer is given a target and a viewport on each
// draw; the target says which framebuffer that is and what it can do beyond plain GL.
//
// Two implementations:
//   OffscreenTarget (offscreen_target.h): owns an OSMesa context and a framebuffer, resizable,
//     reads the picture back; the batch renders and the viewer use it.
//   FramebufferTarget (framebuffer_target.h): the framebuffer the caller has bound in the
//     current context, e.g. an FBO the viewer composes its UI into.
//
// In this process every gl* symbol resolves to libOSMesa, so these calls can never draw into
// a GLX/GLFW window's default framebuffer. A window therefore renders everything off-screen
// and shows the result as a texture:
//   1. renderer.draw(frame, target, scene_viewport)   the scene into a sub-rectangle
//   2. the caller draws its own ImGui UI on top, with its own ImGui context, in the same
//      (OSMesa) context and framebuffer; the renderer restores the caller's ImGui context
//   3. target.read(...) reads the whole composed picture back; the window uploads it.
// The renderer touches nothing outside the viewport (colour, depth or stencil); one known
// exception: in a multisampled target, llvmpipe (Mesa 22) lets ImGui text that leaves the
// viewport through its left edge touch the one column left of it, despite the scissor.
#include <cstdint>

namespace ambient::render {

// A rectangle of the target in GL pixels: x right, y up from the target's bottom row.
struct Viewport {
  int x = 0, y = 0, width = 0, height = 0;  // px

  // the rectangle `width` x `height` whose top-left pixel is (x, top) counted from the
  // target's top row (as images and windows count), in a target `target_height` rows high
  static Viewport fromTop(int x, int top, int width, int height, int target_height) {
    return {x, target_height - top - height, width, height};
  }
  bool operator==(const Viewport&) const = default;
};

class RenderTarget {
 public:
  virtual ~RenderTarget() = default;

  virtual int width() const = 0;   // px
  virtual int height() const = 0;  // px
  virtual int samples() const = 0; // colour samples; 0 = single-sampled

  // Makes the target's GL context current (where it owns one) and binds its framebuffer as
  // the draw framebuffer. The renderer calls it at the start of every draw.
  virtual void bind() = 0;

  // Whether uploadRows can write into the colour buffer (after bind): only a single-sampled
  // RGBA8 colour texture can be. Without it the renderer clears with GL and draws every
  // stroke on the GPU (the pixels of axis-aligned strokes may then differ by one level).
  virtual bool uploadsRows() const = 0;

  // Copies `rows` rows of RGBA8 words (byte k = channel k), `width` a row, into the colour
  // buffer at GL pixel (x, y) upward: the rows at `pixels` one after another, or, when
  // `repeated`, the one row at `pixels` in each of them. Throws RenderError when the rows
  // leave the target or uploadsRows() is false.
  virtual void uploadRows(int x, int y, int width, int rows, const uint32_t* pixels,
                          bool repeated) = 0;

  // Changes whenever the depth/stencil contents may no longer be what the last draw left
  // (a new or resized buffer, or a framebuffer the caller owns). The renderer then clears
  // the stencil inside its viewport before its first mark instead of trusting old marks.
  virtual uint64_t stencilEpoch() const = 0;

 protected:
  // a number no target has used as its epoch yet (process-wide)
  static uint64_t newEpoch();
};

}  // namespace ambient::render
