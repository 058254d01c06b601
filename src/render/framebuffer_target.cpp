// The caller's bound framebuffer as a render target: see framebuffer_target.h. Raw GL.
#include "render/framebuffer_target.h"

#include <GL/gl.h>
#include <GL/glext.h>

#include "render/renderer.h"

namespace ambient::render {
namespace {

// the bound draw framebuffer's colour attachment 0 when it is level 0 of a single-sampled
// RGBA8 2-D texture (what row uploads can write into), else 0
unsigned uploadableColourTexture() {
  GLint fbo = 0;
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &fbo);
  if (fbo == 0) return 0;  // a default framebuffer has no texture
  GLint type = GL_NONE, name = 0, level = -1;
  glGetFramebufferAttachmentParameteriv(GL_DRAW_FRAMEBUFFER, GL_COLOR_ATTACHMENT0,
                                        GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE, &type);
  if (type != GL_TEXTURE) return 0;
  glGetFramebufferAttachmentParameteriv(GL_DRAW_FRAMEBUFFER, GL_COLOR_ATTACHMENT0,
                                        GL_FRAMEBUFFER_ATTACHMENT_OBJECT_NAME, &name);
  glGetFramebufferAttachmentParameteriv(GL_DRAW_FRAMEBUFFER, GL_COLOR_ATTACHMENT0,
                                        GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_LEVEL, &level);
  if (level != 0 || glIsTexture(static_cast<GLuint>(name)) != GL_TRUE) return 0;
  // a 2-D RGBA8 texture: binding it to GL_TEXTURE_2D fails for other kinds (a GL error,
  // cleared here), and its internal format says the rest
  GLint previous = 0;
  glGetIntegerv(GL_TEXTURE_BINDING_2D, &previous);
  while (glGetError() != GL_NO_ERROR) {}
  glBindTexture(GL_TEXTURE_2D, static_cast<GLuint>(name));
  GLint format = 0;
  const bool bound = glGetError() == GL_NO_ERROR;
  if (bound) glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_INTERNAL_FORMAT, &format);
  glBindTexture(GL_TEXTURE_2D, static_cast<GLuint>(previous));
  return bound && format == GL_RGBA8 ? static_cast<unsigned>(name) : 0;
}

}  // namespace

FramebufferTarget::FramebufferTarget(int width, int height) : width_(width), height_(height) {
  if (width <= 0 || height <= 0) throw RenderError("render: target size must be positive");
}

void FramebufferTarget::resize(int width, int height) {
  if (width <= 0 || height <= 0) throw RenderError("render: target size must be positive");
  width_ = width;
  height_ = height;
}

void FramebufferTarget::bind() {
  GLint samples = 0;
  glGetIntegerv(GL_SAMPLES, &samples);
  samples_ = samples;
  texture_ = samples_ == 0 ? uploadableColourTexture() : 0;
  epoch_ = newEpoch();  // the caller may have drawn into the stencil since the last frame
}

void FramebufferTarget::uploadRows(int x, int y, int width, int rows, const uint32_t* pixels,
                                   bool repeated) {
  if (!texture_)
    throw RenderError("render: the bound framebuffer's colour is not a single-sampled RGBA8 texture");
  checkRowsInside(x, y, width, rows, width_, height_);
  rows_.upload(texture_, x, y, width, rows, pixels, repeated);
}

}  // namespace ambient::render
