// OSMesa context, framebuffer objects and read back. Raw GL: see offscreen_target.h.
#include "render/offscreen_target.h"

#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glext.h>

#include <cstdlib>
#include <cstring>
#include <string>

#include "render/renderer.h"

namespace ambient::render {

namespace {
// `rows` rows of `row_bytes` each from bottom-up `src` into top-down `dst` (no GL_MESA_pack_invert)
void copyRowsFlipped(const uint8_t* src, uint8_t* dst, int rows, size_t row_bytes) {
  for (int y = 0; y < rows; ++y)
    std::memcpy(dst + y * row_bytes, src + static_cast<size_t>(rows - 1 - y) * row_bytes, row_bytes);
}

// a GL error left by drawing or reading back, as a RenderError
void checkGlError() {
  if (GLenum err = glGetError(); err != GL_NO_ERROR)
    throw RenderError("render: GL error " + std::to_string(err) + " during draw/read back");
}

// whether the current context offers GL_MESA_pack_invert (rows read back top-down)
bool hasPackInvert() {
  GLint extensions = 0;
  glGetIntegerv(GL_NUM_EXTENSIONS, &extensions);
  for (GLint i = 0; i < extensions; ++i) {
    const char* name = reinterpret_cast<const char*>(glGetStringi(GL_EXTENSIONS, static_cast<GLuint>(i)));
    if (name && std::strcmp(name, "GL_MESA_pack_invert") == 0) return true;
  }
  return false;
}
}  // namespace

OffscreenTarget::OffscreenTarget(const OffscreenOptions& o)
    : width_(o.width), height_(o.height), msaa_(o.msaa) {
  if (width_ <= 0 || height_ <= 0) throw RenderError("render: image size must be positive");
  // llvmpipe reads its thread count when OSMesa creates its screen (the first context);
  // a value the user set stays
  if (o.rasterizer_threads >= 0)
    setenv("LP_NUM_THREADS", std::to_string(o.rasterizer_threads).c_str(), 0);

  // core profile 3.3, no depth/stencil in OSMesa's own buffer: we draw into our FBO
  const int attribs[] = {OSMESA_FORMAT,          OSMESA_RGBA,
                         OSMESA_DEPTH_BITS,      0,
                         OSMESA_STENCIL_BITS,    0,
                         OSMESA_ACCUM_BITS,      0,
                         OSMESA_PROFILE,         OSMESA_CORE_PROFILE,
                         OSMESA_CONTEXT_MAJOR_VERSION, 3,
                         OSMESA_CONTEXT_MINOR_VERSION, 3,
                         0};
  OSMesaContext ctx = OSMesaCreateContextAttribs(attribs, nullptr);
  if (!ctx) throw RenderError("render: OSMesaCreateContextAttribs failed (OpenGL 3.3 core)");
  osmesa_ = ctx;

  // OSMesa needs a buffer to make the context current; a tiny one, never read
  osmesa_buffer_.assign(4 * 4 * 4, 0);
  if (!OSMesaMakeCurrent(ctx, osmesa_buffer_.data(), GL_UNSIGNED_BYTE, 4, 4)) {
    OSMesaDestroyContext(ctx);
    throw RenderError("render: OSMesaMakeCurrent failed");
  }
  GLint max_samples = 0;
  glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
  if (msaa_ > max_samples) msaa_ = max_samples;
  pack_invert_ = hasPackInvert();
  try {
    createFramebuffers();
  } catch (...) {
    deleteFramebuffers();
    OSMesaDestroyContext(ctx);
    throw;
  }
}

OffscreenTarget::~OffscreenTarget() {
  auto ctx = static_cast<OSMesaContext>(osmesa_);
  OSMesaMakeCurrent(ctx, osmesa_buffer_.data(), GL_UNSIGNED_BYTE, 4, 4);
  deleteFramebuffers();
  OSMesaDestroyContext(ctx);
}

void OffscreenTarget::resize(int width, int height) {
  if (width == width_ && height == height_) return;
  if (width <= 0 || height <= 0) throw RenderError("render: image size must be positive");
  bind();
  deleteFramebuffers();
  width_ = width;
  height_ = height;
  epoch_ = newEpoch();  // a new depth/stencil buffer holds none of the old marks
  createFramebuffers();
}

void OffscreenTarget::deleteFramebuffers() {
  if (draw_fbo_) glDeleteFramebuffers(1, &draw_fbo_);
  if (draw_color_) glDeleteRenderbuffers(1, &draw_color_);
  if (draw_texture_) glDeleteTextures(1, &draw_texture_);
  if (draw_depth_) glDeleteRenderbuffers(1, &draw_depth_);
  if (resolve_fbo_) glDeleteFramebuffers(1, &resolve_fbo_);
  if (resolve_color_) glDeleteRenderbuffers(1, &resolve_color_);
  draw_fbo_ = draw_color_ = draw_texture_ = draw_depth_ = resolve_fbo_ = resolve_color_ = 0;
}

void OffscreenTarget::createFramebuffers() {
  // draw target: colour + depth/stencil (stencil keeps translucent strokes from double blending)
  glGenFramebuffers(1, &draw_fbo_);
  glBindFramebuffer(GL_FRAMEBUFFER, draw_fbo_);
  if (msaa_ > 0) {
    glGenRenderbuffers(1, &draw_color_);
    glBindRenderbuffer(GL_RENDERBUFFER, draw_color_);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, msaa_, GL_RGBA8, width_, height_);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, draw_color_);
  } else {
    // single-sampled colour is a texture, so CPU-drawn pixels can be uploaded into it
    glGenTextures(1, &draw_texture_);
    glBindTexture(GL_TEXTURE_2D, draw_texture_);
    glTexStorage2D(GL_TEXTURE_2D, 1, GL_RGBA8, width_, height_);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, draw_texture_, 0);
    glBindTexture(GL_TEXTURE_2D, 0);
  }
  glGenRenderbuffers(1, &draw_depth_);
  glBindRenderbuffer(GL_RENDERBUFFER, draw_depth_);
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, msaa_, GL_DEPTH24_STENCIL8, width_, height_);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER,
                            draw_depth_);
  GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE)
    throw RenderError("render: framebuffer incomplete (status " + std::to_string(status) + ")");

  // resolve target for multisampling: single-sample colour only
  if (msaa_ > 0) {
    glGenFramebuffers(1, &resolve_fbo_);
    glBindFramebuffer(GL_FRAMEBUFFER, resolve_fbo_);
    glGenRenderbuffers(1, &resolve_color_);
    glBindRenderbuffer(GL_RENDERBUFFER, resolve_color_);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width_, height_);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER,
                              resolve_color_);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
      throw RenderError("render: resolve framebuffer incomplete");
  }
  glBindFramebuffer(GL_FRAMEBUFFER, draw_fbo_);

  // a scratch buffer for the row flip where Mesa cannot read rows top-down
  scratch_.assign(pack_invert_ ? 0 : static_cast<size_t>(width_) * height_ * 4, 0);
}

void OffscreenTarget::bind() {
  auto ctx = static_cast<OSMesaContext>(osmesa_);
  if (OSMesaGetCurrentContext() != ctx)
    OSMesaMakeCurrent(ctx, osmesa_buffer_.data(), GL_UNSIGNED_BYTE, 4, 4);
  // the viewport starts at the size of OSMesa's tiny buffer: the whole image until the
  // renderer sets its own
  glBindFramebuffer(GL_FRAMEBUFFER, draw_fbo_);
  glViewport(0, 0, width_, height_);
}

void OffscreenTarget::uploadRows(int x, int y, int width, int rows, const uint32_t* pixels,
                                 bool repeated) {
  if (!draw_texture_) throw RenderError("render: row upload needs a single-sampled framebuffer");
  checkRowsInside(x, y, width, rows, width_, height_);
  rows_.upload(draw_texture_, x, y, width, rows, pixels, repeated);
}

void OffscreenTarget::readPixels(uint8_t* rgba) {
  bind();
  // resolve samples into the single-sample target (scissor would limit the blit)
  GLuint source = draw_fbo_;
  glDisable(GL_SCISSOR_TEST);
  if (msaa_ > 0) {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, draw_fbo_);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, resolve_fbo_);
    glBlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT,
                      GL_NEAREST);
    source = resolve_fbo_;
  }

  // GL rows are bottom-up. Mesa's GL_MESA_pack_invert returns them top-down straight into
  // the image (saving an 8 MB copy per 1080p frame); elsewhere copy them reversed
  glBindFramebuffer(GL_READ_FRAMEBUFFER, source);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  if (pack_invert_) {
    glPixelStorei(GL_PACK_INVERT_MESA, GL_TRUE);
    glReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
    glPixelStorei(GL_PACK_INVERT_MESA, GL_FALSE);
  } else {
    glReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, scratch_.data());
    copyRowsFlipped(scratch_.data(), rgba, height_, static_cast<size_t>(width_) * 4);
  }
  glBindFramebuffer(GL_FRAMEBUFFER, draw_fbo_);
  checkGlError();
}

void OffscreenTarget::beginBands() {
  if (msaa_ > 0) throw RenderError("render: banded read back needs a single-sampled framebuffer");
  glDisable(GL_SCISSOR_TEST);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, draw_fbo_);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  if (pack_invert_) glPixelStorei(GL_PACK_INVERT_MESA, GL_TRUE);
}

void OffscreenTarget::readBand(int y0, int rows) {
  const size_t row = static_cast<size_t>(width_) * 4;
  if (band_.size() < row * rows) band_.resize(row * rows);
  // image row y is GL row height - 1 - y: the band is GL rows [height - y0 - rows, height - y0)
  const int gl_y = height_ - y0 - rows;
  if (pack_invert_) {
    glReadPixels(0, gl_y, width_, rows, GL_RGBA, GL_UNSIGNED_BYTE, band_.data());
  } else {
    if (scratch_.size() < row * rows) scratch_.resize(row * rows);
    glReadPixels(0, gl_y, width_, rows, GL_RGBA, GL_UNSIGNED_BYTE, scratch_.data());
    copyRowsFlipped(scratch_.data(), band_.data(), rows, row);
  }
}

void OffscreenTarget::finishBands() {
  if (pack_invert_) glPixelStorei(GL_PACK_INVERT_MESA, GL_FALSE);
  glBindFramebuffer(GL_FRAMEBUFFER, draw_fbo_);
  checkGlError();
}

}  // namespace ambient::render
