#pragma once
// GlContext: the OSMesa offscreen OpenGL 3.3 core context and the framebuffers drawn into.
// Together with gl_wrap.h this is where raw GL lives; the drawing code sees neither.
#include <cstdint>
#include <vector>

namespace ambient::render {

class GlContext {
 public:
  // Creates a core-profile 3.3 context and an RGBA8 + depth/stencil framebuffer of the given
  // size, multisampled with `msaa` samples when msaa > 0 (resolved before read back).
  // Throws RenderError.
  GlContext(int width, int height, int msaa);
  ~GlContext();
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;

  // Makes the context current on this thread and binds the draw framebuffer.
  void makeCurrent();

  // Copies the rectangle x, y, w, h (GL px, bottom-left origin) of `rgba`, a bottom-up
  // width x height RGBA8 image, into the colour buffer. Single-sampled framebuffers only.
  void uploadPixels(int x, int y, int w, int h, const uint8_t* rgba);

  // Resolves (if multisampled) and reads the colour buffer into `rgba`, top row first.
  void readPixels(uint8_t* rgba);

  int width() const { return width_; }
  int height() const { return height_; }
  int samples() const { return msaa_; }

 private:
  void createFramebuffers();

  int width_, height_, msaa_;
  void* osmesa_ = nullptr;                // OSMesaContext
  std::vector<uint8_t> osmesa_buffer_;    // the default framebuffer OSMesa insists on (1x1)
  unsigned draw_fbo_ = 0, draw_color_ = 0, draw_depth_ = 0;
  unsigned draw_texture_ = 0;             // the colour buffer when single-sampled
  unsigned resolve_fbo_ = 0, resolve_color_ = 0;
  std::vector<uint8_t> scratch_;          // bottom-up rows from glReadPixels
  bool pack_invert_ = false;              // GL_MESA_pack_invert: read rows top-down
};

}  // namespace ambient::render
