#pragma once
// A thin wrapper over the few GL objects and states the drawing code needs (raylib's rlgl.h
// plays this role). Everything here requires the renderer's context to be current.
#include <cstddef>
#include <string>
#include <vector>

namespace ambient::render::gl {

// A linked vertex + fragment program; "#version 330 core" is prepended to both sources.
class Program {
 public:
  // Throws RenderError with the compile/link log, prefixed by `name`.
  Program(const std::string& name, const std::string& vert, const std::string& frag);
  ~Program();
  Program(const Program&) = delete;
  Program& operator=(const Program&) = delete;

  void use() const;
  int uniform(const char* name) const;   // location, -1 if unused
  void set(int loc, float v) const;
  void set(int loc, float x, float y) const;
  void set(int loc, float x, float y, float z, float w) const;
  void setInt(int loc, int v) const;

 private:
  unsigned id_ = 0;
};

// A vertex/instance buffer, grow-only: upload() reuses the storage unless the data grew.
class Buffer {
 public:
  Buffer();
  ~Buffer();
  Buffer(const Buffer&) = delete;
  Buffer& operator=(const Buffer&) = delete;

  void upload(const void* data, size_t bytes);
  unsigned id() const { return id_; }

 private:
  unsigned id_ = 0;
  size_t capacity_ = 0;   // bytes
};

// Float attributes interleaved in one buffer: component counts in order, locations 0, 1, ...
struct Layout {
  std::vector<int> components;
  int strideFloats() const;
};

// A vertex array whose attributes come from one buffer, per vertex or per instance.
class VertexArray {
 public:
  VertexArray();
  ~VertexArray();
  VertexArray(const VertexArray&) = delete;
  VertexArray& operator=(const VertexArray&) = delete;

  // Points the attributes of `layout` at `buffer`, starting at record `first`.
  void attach(const Buffer& buffer, const Layout& layout, size_t first, bool per_instance);
  void bind() const;

 private:
  unsigned id_ = 0;
};

// An RGBA8 2-D texture, texels row 0 = top.
class Texture {
 public:
  Texture();
  ~Texture();
  Texture(const Texture&) = delete;
  Texture& operator=(const Texture&) = delete;

  void upload(int width, int height, const unsigned char* rgba, bool linear);
  void bind(int unit) const;

 private:
  unsigned id_ = 0;
  int width_ = 0, height_ = 0;
};

// how a draw uses the stencil buffer (stroke/fill without double blending)
enum class Stencil {
  kOff,      // ignore the stencil
  kWrite,    // draw everywhere, mark drawn pixels with ref
  kOnce,     // draw only where not yet marked with ref, then mark
};

// pipeline state shared by every draw: premultiplied-alpha "over" blending, no depth
void setDefaultState();
// where clip space lands, GL pixels (bottom-left origin)
void viewport(int x, int y, int w, int h);
// scissor in GL pixels (bottom-left origin); w < 0 disables it
void scissor(int x, int y, int w, int h);
// the colour buffer only, inside the scissor box x, y, w, h (w < 0: the whole buffer):
// stencil marks are managed by FrameBatch::nextStencilRef
void clear(float r, float g, float b, float a, int x, int y, int w, int h);
// depth and stencil, inside the scissor box x, y, w, h (w < 0: the whole buffer)
void clearStencil(int x, int y, int w, int h);
void stencil(Stencil mode, int ref);
// a 4-vertex triangle strip per instance
void drawQuads(int instances);
void drawTriangles(int first, int count);

}  // namespace ambient::render::gl
