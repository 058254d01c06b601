// A texture and one quad in the window's compatibility-profile context.
#include "window/window_gl.h"

#include <GLFW/glfw3.h>

#include <stdexcept>
#include <string>

namespace ambient::window {

// GL enums used here (values from the OpenGL specification)
namespace {
constexpr unsigned kTexture2D = 0x0DE1, kRgba = 0x1908, kUnsignedByte = 0x1401, kNearest = 0x2600;
constexpr unsigned kMinFilter = 0x2801, kMagFilter = 0x2800, kColorBufferBit = 0x4000, kQuads = 0x0007;
constexpr unsigned kUnpackAlignment = 0x0CF5, kBlend = 0x0BE2;
}  // namespace

struct WindowGl::Table {
  void (*GenTextures)(int, unsigned*);
  void (*BindTexture)(unsigned, unsigned);
  void (*TexParameteri)(unsigned, unsigned, int);
  void (*TexImage2D)(unsigned, int, int, int, int, int, unsigned, unsigned, const void*);
  void (*TexSubImage2D)(unsigned, int, int, int, int, int, unsigned, unsigned, const void*);
  void (*PixelStorei)(unsigned, int);
  void (*Viewport)(int, int, int, int);
  void (*ClearColor)(float, float, float, float);
  void (*Clear)(unsigned);
  void (*Enable)(unsigned);
  void (*Disable)(unsigned);
  void (*Begin)(unsigned);
  void (*End)();
  void (*TexCoord2f)(float, float);
  void (*Vertex2f)(float, float);
};

namespace {
template <class F>
void load(F& f, const char* name) {
  f = reinterpret_cast<F>(glfwGetProcAddress(name));
  if (!f) throw std::runtime_error(std::string("the window's OpenGL has no ") + name);
}
}  // namespace

WindowGl::WindowGl() : gl_(std::make_unique<Table>()) {
  Table& t = *gl_;
  load(t.GenTextures, "glGenTextures");
  load(t.BindTexture, "glBindTexture");
  load(t.TexParameteri, "glTexParameteri");
  load(t.TexImage2D, "glTexImage2D");
  load(t.TexSubImage2D, "glTexSubImage2D");
  load(t.PixelStorei, "glPixelStorei");
  load(t.Viewport, "glViewport");
  load(t.ClearColor, "glClearColor");
  load(t.Clear, "glClear");
  load(t.Enable, "glEnable");
  load(t.Disable, "glDisable");
  load(t.Begin, "glBegin");
  load(t.End, "glEnd");
  load(t.TexCoord2f, "glTexCoord2f");
  load(t.Vertex2f, "glVertex2f");
  t.GenTextures(1, &texture_);
  t.BindTexture(kTexture2D, texture_);
  // the image is drawn at its own size: nearest keeps every pixel as the session made it
  t.TexParameteri(kTexture2D, kMinFilter, kNearest);
  t.TexParameteri(kTexture2D, kMagFilter, kNearest);
  t.PixelStorei(kUnpackAlignment, 1);
}

WindowGl::~WindowGl() = default;

void WindowGl::show(const uint8_t* rgba, int width, int height, int fb_w, int fb_h) {
  Table& t = *gl_;
  t.Viewport(0, 0, fb_w, fb_h);
  t.ClearColor(0, 0, 0, 1);
  t.Clear(kColorBufferBit);
  if (!rgba || width <= 0 || height <= 0) return;
  t.BindTexture(kTexture2D, texture_);
  if (width != tex_w_ || height != tex_h_) {
    t.TexImage2D(kTexture2D, 0, static_cast<int>(kRgba), width, height, 0, kRgba, kUnsignedByte, rgba);
    tex_w_ = width;
    tex_h_ = height;
  } else {
    t.TexSubImage2D(kTexture2D, 0, 0, 0, width, height, kRgba, kUnsignedByte, rgba);
  }
  // one quad at the image's size from the top-left corner; texture row 0 (the image's top) at the top
  const float x1 = -1 + 2.0f * width / fb_w, y1 = 1 - 2.0f * height / fb_h;
  t.Disable(kBlend);
  t.Enable(kTexture2D);
  t.Begin(kQuads);
  t.TexCoord2f(0, 0);
  t.Vertex2f(-1, 1);
  t.TexCoord2f(1, 0);
  t.Vertex2f(x1, 1);
  t.TexCoord2f(1, 1);
  t.Vertex2f(x1, y1);
  t.TexCoord2f(0, 1);
  t.Vertex2f(-1, y1);
  t.End();
  t.Disable(kTexture2D);
}

}  // namespace ambient::window
