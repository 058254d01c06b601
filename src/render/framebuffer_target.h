#pragma once
// FramebufferTarget: the framebuffer the caller has bound (GL_DRAW_FRAMEBUFFER) in the current
// context when the renderer draws, e.g. the FBO a viewer composes the scene and its own ImGui
// panels into. The caller owns the context and the framebuffer (which needs a stencil buffer
// for translucent strokes and polygons), and reads the picture back itself.
//
// When its colour attachment 0 is a single-sampled RGBA8 2-D texture, the background rows are
// uploaded into that texture as the OffscreenTarget does, so the pixels equal an offscreen
// render's; otherwise the renderer clears with GL and draws every stroke on the GPU.
// The stencil is cleared inside the viewport before each frame's first mark: the caller may
// use it between draws.
#include "render/render_target.h"
#include "render/texture_rows.h"

namespace ambient::render {

class FramebufferTarget : public RenderTarget {
 public:
  // A target `width` x `height` px: the size of the framebuffer the caller binds. Throws
  // RenderError for a size that is not positive.
  FramebufferTarget(int width, int height);

  // The bound framebuffer's size changed (a window resized).
  void resize(int width, int height);

  int width() const override { return width_; }
  int height() const override { return height_; }
  int samples() const override { return samples_; }
  // binds nothing: looks at what the caller bound (its samples, its colour attachment)
  void bind() override;
  bool uploadsRows() const override { return texture_ != 0; }
  void uploadRows(int x, int y, int width, int rows, const uint32_t* pixels, bool repeated) override;
  uint64_t stencilEpoch() const override { return epoch_; }

 private:
  int width_, height_;
  int samples_ = 0;
  unsigned texture_ = 0;  // colour attachment 0 when it takes row uploads, else 0
  uint64_t epoch_ = newEpoch();
  TextureRows rows_;
};

}  // namespace ambient::render
