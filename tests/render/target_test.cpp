// Render targets: one renderer drawing at several sizes into one resizable OffscreenTarget,
// into a viewport of a larger target (and nothing outside it), and into a framebuffer the
// caller binds (FramebufferTarget). Every picture is compared with a whole-target render of
// the same frame by an OffscreenRenderer of its own.
#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES
#endif
#include <GL/gl.h>
#include <GL/glext.h>
#include <gtest/gtest.h>

#include <cstring>
#include <utility>
#include <vector>

#include "render/framebuffer_target.h"
#include "render/offscreen_renderer.h"
#include "render/offscreen_target.h"
#include "render/renderer.h"

namespace ambient::render {
namespace {

// a w x h frame touching every path: a covering panel (the clear colour) with a grid first
// (CPU strokes), a translucent trail (stencil), a polygon with its outline (feather
// dropped), an unclipped panel whose disc and text reach past the frame's edges, the overlay
viz::Frame sceneFrame(int w, int h) {
  viz::Frame f;
  f.width = w;
  f.height = h;
  viz::Panel back;
  back.viewport = {0, 0, static_cast<float>(w), static_cast<float>(h)};
  back.world = {0, static_cast<double>(w), 0, static_cast<double>(h)};
  back.background = {0.95f, 0.94f, 0.9f, 1};
  for (int x = 4; x < w; x += 9) {
    viz::Polyline grid;
    grid.points = {{x + 0.5f, 0}, {x + 0.5f, static_cast<float>(h)}};
    grid.color = {0.7f, 0.7f, 0.75f, 1};
    grid.width_px = 1;
    back.items.push_back(grid);
  }
  viz::Polyline trail;
  for (int i = 0; i < 40; ++i)
    trail.points.push_back({w * (0.1f + 0.02f * i), h * (0.5f + 0.3f * ((i % 7) / 7.0f))});
  trail.color = {0.1f, 0.3f, 0.9f, 0.5f};
  trail.width_px = 3;
  back.items.push_back(trail);
  const std::vector<viz::Vec2> body = {{w * 0.2f, h * 0.2f}, {w * 0.45f, h * 0.25f}, {w * 0.3f, h * 0.45f}};
  back.items.push_back(viz::Polygon{body, {0.8f, 0.3f, 0.2f, 1}});
  viz::Polyline outline;
  outline.points = body;
  outline.closed = true;
  outline.width_px = 2.5f;
  outline.color = {0.1f, 0.1f, 0.1f, 1};
  back.items.push_back(outline);
  f.panels.push_back(back);

  viz::Panel inset;
  inset.viewport = {w * 0.5f, h * 0.1f, w * 0.4f, h * 0.4f};
  inset.world = {0, 1, 0, 1};
  inset.background = {1, 1, 1, 0.8f};
  inset.clip = false;
  inset.items.push_back(viz::Disc{{1.2f, 0.5f}, 9, true, {0.2f, 0.7f, 0.2f, 1}, {0, 0, 0, 1}, 1.5f});
  viz::Text label;
  label.text = "a label far too long for its frame";
  label.pos = {0.6f, 0.9f};
  label.size_px = 14;
  inset.items.push_back(label);
  viz::Text side = label;
  side.vertical = true;
  side.pos = {0.1f, 0.8f};
  inset.items.push_back(side);
  f.panels.push_back(inset);
  f.overlay = {true, "state", {"t = 1.25 s"}, {1, 1}, 13};
  return f;
}

// the frame drawn alone, over a whole target of its size
image::Image alone(const viz::Frame& f, int msaa = 0, bool cpu_axis_lines = true) {
  RenderOptions o{f.width, f.height, msaa};
  o.cpu_axis_lines = cpu_axis_lines;
  OffscreenRenderer r(o);
  return r.draw(f);
}

image::Image readBack(OffscreenTarget& t) {
  image::Image img(t.width(), t.height());
  t.readPixels(img.rgba.data());
  return img;
}

// `inner` pasted at (x, top) over `outer`, as a picture drawn into that viewport should be
image::Image pasted(image::Image outer, const image::Image& inner, int x, int top) {
  for (int y = 0; y < inner.height; ++y)
    std::memcpy(outer.pixel(x, top + y), inner.pixel(0, y), static_cast<size_t>(inner.width) * 4);
  return outer;
}

// the pixels that differ between two images of one size
int differingPixels(const image::Image& a, const image::Image& b) {
  int n = 0;
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x) {
      n += std::memcmp(a.pixel(x, y), b.pixel(x, y), 4) != 0;
    }
  return n;
}

// The renderers below live in their target's context; the pictures they are compared with
// come from OffscreenRenderers with contexts of their own, so those are drawn first.

TEST(Target, OneTargetResizedDrawsEachSizeAsAFreshOne) {
  const std::vector<std::pair<int, int>> sizes = {{64, 48}, {97, 33}, {40, 70}, {64, 48}};
  std::vector<image::Image> want;
  for (const auto& [w, h] : sizes) want.push_back(alone(sceneFrame(w, h)));

  OffscreenTarget target({64, 48, 0});
  Renderer renderer;
  for (size_t i = 0; i < sizes.size(); ++i) {
    const auto [w, h] = sizes[i];
    target.resize(w, h);
    ASSERT_EQ(target.width(), w);
    ASSERT_EQ(target.height(), h);
    renderer.draw(sceneFrame(w, h), target);
    EXPECT_EQ(differingPixels(readBack(target), want[i]), 0) << w << "x" << h;
  }
  // a frame of another size than the target's is refused
  EXPECT_THROW(renderer.draw(sceneFrame(41, 70), target), RenderError);
}

TEST(Target, ViewportDrawLeavesEveryPixelOutsideItAlone) {
  constexpr int kTW = 120, kTH = 90, kX = 23, kTop = 17, kW = 64, kH = 48;
  for (const int msaa : {0, 4}) {
    // the overlay is wider than this frame: in its bottom-right corner it leaves the
    // viewport through its left edge, where only the scissor holds it. llvmpipe's
    // multisampled rasterizer lets it touch the column left of that scissor (Mesa 22), so
    // there the overlay sits bottom-left and leaves through the right edge
    viz::Frame f = sceneFrame(kW, kH);
    if (msaa > 0) f.overlay.corner = {0, 1};
    const image::Image inside = alone(f, msaa);
    OffscreenTarget target({kTW, kTH, msaa});
    Renderer renderer;
    // the caller's picture first: a frame of the target's size
    viz::Frame under = sceneFrame(kTW, kTH);
    under.panels[0].background = {0.2f, 0.25f, 0.3f, 1};
    renderer.draw(under, target);
    const image::Image before = readBack(target);
    // then the scene into a sub-rectangle, twice (the second reuses its stencil marks)
    const Viewport vp = Viewport::fromTop(kX, kTop, kW, kH, kTH);
    EXPECT_EQ(vp.y, kTH - kTop - kH);
    for (int pass = 0; pass < 2; ++pass) {
      renderer.draw(f, target, vp);
      EXPECT_EQ(differingPixels(readBack(target), pasted(before, inside, kX, kTop)), 0)
          << "msaa " << msaa << " pass " << pass;
    }
  }
}

TEST(Target, ViewportsOutsideTheTargetOrOfAnotherSizeAreRefused) {
  OffscreenTarget target({100, 80, 0});
  Renderer renderer;
  const viz::Frame f = sceneFrame(64, 48);
  EXPECT_THROW(renderer.draw(f, target, {40, 0, 64, 48}), RenderError);   // past the right edge
  EXPECT_THROW(renderer.draw(f, target, {0, -1, 64, 48}), RenderError);   // below the bottom
  EXPECT_THROW(renderer.draw(f, target, {0, 0, 64, 47}), RenderError);    // not the frame's size
  EXPECT_NO_THROW(renderer.draw(f, target, {36, 32, 64, 48}));            // the top-right corner
}

// A framebuffer the test owns in the offscreen target's context: colour (a texture or a
// renderbuffer) and depth/stencil, w x h
class OwnFramebuffer {
 public:
  OwnFramebuffer(int w, int h, bool texture) : w_(w), h_(h) {
    glGenFramebuffers(1, &fbo_);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
    if (texture) {
      glGenTextures(1, &texture_);
      glBindTexture(GL_TEXTURE_2D, texture_);
      glTexStorage2D(GL_TEXTURE_2D, 1, GL_RGBA8, w, h);
      glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, texture_, 0);
      glBindTexture(GL_TEXTURE_2D, 0);
    } else {
      glGenRenderbuffers(1, &color_);
      glBindRenderbuffer(GL_RENDERBUFFER, color_);
      glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, w, h);
      glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color_);
    }
    glGenRenderbuffers(1, &depth_);
    glBindRenderbuffer(GL_RENDERBUFFER, depth_);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH24_STENCIL8, w, h);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, depth_);
    complete_ = glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
  }
  ~OwnFramebuffer() {
    glDeleteFramebuffers(1, &fbo_);
    if (texture_) glDeleteTextures(1, &texture_);
    if (color_) glDeleteRenderbuffers(1, &color_);
    glDeleteRenderbuffers(1, &depth_);
  }
  bool complete() const { return complete_; }
  void bind() const { glBindFramebuffer(GL_FRAMEBUFFER, fbo_); }
  // the colour, top row first
  image::Image read() const {
    image::Image img(w_, h_);
    std::vector<uint8_t> rows(img.rgba.size());
    glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, w_, h_, GL_RGBA, GL_UNSIGNED_BYTE, rows.data());
    for (int y = 0; y < h_; ++y)
      std::memcpy(img.pixel(0, y), rows.data() + static_cast<size_t>(h_ - 1 - y) * w_ * 4,
                  static_cast<size_t>(w_) * 4);
    return img;
  }

 private:
  int w_, h_;
  unsigned fbo_ = 0, texture_ = 0, color_ = 0, depth_ = 0;
  bool complete_ = false;
};

TEST(Target, CallerBoundFramebufferGetsTheOffscreenPixels) {
  // a colour texture takes the background rows: the very pixels of an offscreen render,
  // over the whole of the caller's framebuffer and in a viewport of it
  constexpr int kTW = 100, kTH = 70, kW = 64, kH = 48;
  const image::Image want_whole = alone(sceneFrame(kTW, kTH));
  const image::Image want_inside = alone(sceneFrame(kW, kH));

  OffscreenTarget context({8, 8, 0});  // only for its GL context
  Renderer renderer;
  OwnFramebuffer own(kTW, kTH, true);
  ASSERT_TRUE(own.complete());
  FramebufferTarget target(kTW, kTH);
  own.bind();
  renderer.draw(sceneFrame(kTW, kTH), target);
  EXPECT_TRUE(target.uploadsRows());
  const image::Image whole = own.read();
  EXPECT_EQ(differingPixels(whole, want_whole), 0);

  own.bind();
  renderer.draw(sceneFrame(kW, kH), target, Viewport::fromTop(30, 5, kW, kH, kTH));
  EXPECT_EQ(differingPixels(own.read(), pasted(whole, want_inside, 30, 5)), 0);
}

TEST(Target, CallerBoundRenderbufferIsDrawnOnTheGpuAlone) {
  // a renderbuffer takes no rows: a GL clear and every stroke as a capsule, the pixels of an
  // offscreen render without CPU strokes
  constexpr int kW = 64, kH = 48;
  const image::Image want = alone(sceneFrame(kW, kH), 0, false);

  OffscreenTarget context({8, 8, 0});
  Renderer renderer;
  OwnFramebuffer own(kW, kH, false);
  ASSERT_TRUE(own.complete());
  FramebufferTarget target(kW, kH);
  own.bind();
  renderer.draw(sceneFrame(kW, kH), target);
  EXPECT_FALSE(target.uploadsRows());
  EXPECT_EQ(differingPixels(own.read(), want), 0);
  const std::vector<uint32_t> row(kW, 0);
  EXPECT_THROW(target.uploadRows(0, 0, kW, 1, row.data(), true), RenderError);
}

TEST(Target, RendererNeedsItsOwnContext) {
  // a renderer made in one target's context refuses a target of another context
  OffscreenTarget first({16, 16, 0});
  Renderer renderer;
  {
    OffscreenTarget second({16, 16, 0});
    EXPECT_THROW(renderer.draw(sceneFrame(16, 16), second), RenderError);
  }
  first.bind();  // the renderer's GL objects go with their own context
}

}  // namespace
}  // namespace ambient::render
