// The thin GL wrapper: programs, buffers, vertex arrays, textures and the few states we use.
#include "render/gl_wrap.h"

#include <GL/gl.h>
#include <GL/glext.h>

#include <vector>

#include "render/renderer.h"

namespace ambient::render::gl {
namespace {

// compiles one stage; the #version line lives here so shader files stay version-free
GLuint compile(const std::string& name, GLenum type, const std::string& body) {
  const std::string text = "#version 330 core\n" + body;
  const char* src = text.c_str();
  GLuint s = glCreateShader(type);
  glShaderSource(s, 1, &src, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[4096] = {};
    glGetShaderInfoLog(s, sizeof log, nullptr, log);
    glDeleteShader(s);
    throw RenderError("render: shader " + name + (type == GL_VERTEX_SHADER ? ".vert" : ".frag") +
                      " failed to compile: " + log);
  }
  return s;
}

}  // namespace

Program::Program(const std::string& name, const std::string& vert, const std::string& frag) {
  GLuint vs = compile(name, GL_VERTEX_SHADER, vert);
  GLuint fs = compile(name, GL_FRAGMENT_SHADER, frag);
  id_ = glCreateProgram();
  glAttachShader(id_, vs);
  glAttachShader(id_, fs);
  glLinkProgram(id_);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint ok = 0;
  glGetProgramiv(id_, GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[4096] = {};
    glGetProgramInfoLog(id_, sizeof log, nullptr, log);
    glDeleteProgram(id_);
    throw RenderError("render: program " + name + " failed to link: " + log);
  }
}

Program::~Program() { glDeleteProgram(id_); }
void Program::use() const { glUseProgram(id_); }
int Program::uniform(const char* name) const { return glGetUniformLocation(id_, name); }
void Program::set(int loc, float v) const { glUniform1f(loc, v); }
void Program::set(int loc, float x, float y) const { glUniform2f(loc, x, y); }
void Program::set(int loc, float x, float y, float z, float w) const {
  glUniform4f(loc, x, y, z, w);
}
void Program::setInt(int loc, int v) const { glUniform1i(loc, v); }

Buffer::Buffer() { glGenBuffers(1, &id_); }
Buffer::~Buffer() { glDeleteBuffers(1, &id_); }

void Buffer::upload(const void* data, size_t bytes) {
  // grow-only storage; the sub-data path avoids reallocating every frame
  glBindBuffer(GL_ARRAY_BUFFER, id_);
  if (bytes > capacity_) {
    capacity_ = bytes + bytes / 2;
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(capacity_), nullptr, GL_STREAM_DRAW);
  }
  if (bytes > 0) glBufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(bytes), data);
}

int Layout::strideFloats() const {
  int n = 0;
  for (int c : components) n += c;
  return n;
}

VertexArray::VertexArray() { glGenVertexArrays(1, &id_); }
VertexArray::~VertexArray() { glDeleteVertexArrays(1, &id_); }
void VertexArray::bind() const { glBindVertexArray(id_); }

void VertexArray::attach(const Buffer& buffer, const Layout& layout, size_t first,
                         bool per_instance) {
  // GL 3.3 has no base instance, so a sub-range is drawn by offsetting the pointers
  glBindVertexArray(id_);
  glBindBuffer(GL_ARRAY_BUFFER, buffer.id());
  const size_t stride = sizeof(float) * layout.strideFloats();
  size_t offset = first * stride;
  GLuint loc = 0;
  for (int c : layout.components) {
    glEnableVertexAttribArray(loc);
    glVertexAttribPointer(loc, c, GL_FLOAT, GL_FALSE, static_cast<GLsizei>(stride),
                          reinterpret_cast<const void*>(offset));
    glVertexAttribDivisor(loc, per_instance ? 1 : 0);
    offset += sizeof(float) * c;
    ++loc;
  }
}

Texture::Texture() { glGenTextures(1, &id_); }
Texture::~Texture() { glDeleteTextures(1, &id_); }
void Texture::bind(int unit) const {
  glActiveTexture(GL_TEXTURE0 + unit);
  glBindTexture(GL_TEXTURE_2D, id_);
}

void Texture::upload(int width, int height, const unsigned char* rgba, bool linear) {
  // reallocate only when the size changes
  bind(0);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  if (width != width_ || height != height_) {
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
    width_ = width;
    height_ = height;
  } else {
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
  }
  const GLint filter = linear ? GL_LINEAR : GL_NEAREST;
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filter);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, filter);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
}

void setDefaultState() {
  // shaders output premultiplied colour; "over" for colour and alpha alike
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
  glEnable(GL_BLEND);
  glBlendEquation(GL_FUNC_ADD);
  glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glStencilMask(0xff);
}

void viewport(int x, int y, int w, int h) { glViewport(x, y, w, h); }

void clear(float r, float g, float b, float a, int x, int y, int w, int h) {
  scissor(x, y, w, h);
  glClearColor(r, g, b, a);
  glClear(GL_COLOR_BUFFER_BIT);
}

void clearStencil(int x, int y, int w, int h) {
  // depth goes too: a whole depth-stencil clear is a memset in llvmpipe, a stencil-only
  // clear of a packed Z24S8 buffer a slower read-modify-write (depth is never used)
  scissor(x, y, w, h);
  glClearStencil(0);
  glClearDepth(1.0);
  glClear(GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
}

void scissor(int x, int y, int w, int h) {
  if (w < 0) {
    glDisable(GL_SCISSOR_TEST);
    return;
  }
  glEnable(GL_SCISSOR_TEST);
  glScissor(x, y, w, h);
}

void stencil(Stencil mode, int ref) {
  if (mode == Stencil::kOff) {
    glDisable(GL_STENCIL_TEST);
    return;
  }
  glEnable(GL_STENCIL_TEST);
  glStencilFunc(mode == Stencil::kWrite ? GL_ALWAYS : GL_NOTEQUAL, ref, 0xff);
  glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
}

void drawQuads(int instances) {
  if (instances > 0) glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, instances);
}

void drawTriangles(int first, int count) {
  if (count > 0) glDrawArrays(GL_TRIANGLES, first, count);
}

}  // namespace ambient::render::gl
