// Renderer: executes a FrameBatch with the GL wrapper into a target's viewport, then text.
#include "render/renderer.h"

#include <GL/osmesa.h>

#include <algorithm>
#include <string>

#include "render/axis_lines.h"
#include "render/frame_batch.h"
#include "render/gl_wrap.h"
#include "render/shader_sources.h"
#include "render/text_layer.h"

namespace ambient::render {
namespace {

std::unique_ptr<gl::Program> loadProgram(const std::string& name) {
  const auto& table = shaderSources();
  auto vert = table.find(name + ".vert"), frag = table.find(name + ".frag");
  if (vert == table.end() || frag == table.end())
    throw RenderError("render: shader " + name + " is not embedded");
  return std::make_unique<gl::Program>(name, vert->second, frag->second);
}

// one program and its per-frame data for a kind of primitive
struct Kind {
  std::unique_ptr<gl::Program> program;
  gl::Buffer buffer;
  gl::VertexArray vao;
  gl::Layout layout;
  int size_loc = -1;
  bool instanced = true;

  Kind(const std::string& name, gl::Layout l, bool per_instance)
      : program(loadProgram(name)), layout(l), instanced(per_instance) {
    size_loc = program->uniform("u_size");
  }
};

std::string sizeText(int w, int h) { return std::to_string(w) + "x" + std::to_string(h); }

// the GL context current on this thread (every gl* call in this process goes to OSMesa)
void* currentContext() { return OSMesaGetCurrentContext(); }

// a command's scissor box (frame GL px; w < 0 = off) in target px, held to the viewport;
// stays off when the viewport is the whole target (nothing outside it to protect)
void scissorIn(const int box[4], const Viewport& vp, bool whole, int out[4]) {
  if (box[2] < 0) {
    const int all[4] = {vp.x, vp.y, whole ? -1 : vp.width, vp.height};
    std::copy(all, all + 4, out);
    return;
  }
  const int x0 = std::max(vp.x, vp.x + box[0]), y0 = std::max(vp.y, vp.y + box[1]);
  const int x1 = std::min(vp.x + vp.width, vp.x + box[0] + box[2]);
  const int y1 = std::min(vp.y + vp.height, vp.y + box[1] + box[3]);
  const int clipped[4] = {x0, y0, std::max(0, x1 - x0), std::max(0, y1 - y0)};
  std::copy(clipped, clipped + 4, out);
}

}  // namespace

struct Renderer::Impl {
  RendererOptions options;
  void* context;                                 // the GL context everything here lives in
  Kind capsule{"capsule", {{4, 4, 4, 4}}, true};
  Kind disc{"disc", {{4, 4, 4}}, true};
  Kind arrow{"arrow", {{4, 4, 4}}, true};
  Kind fill{"fill", {{2, 4}}, false};
  Kind raster{"raster", {}, true};
  gl::VertexArray empty_vao;                     // raster quads need no attributes
  std::vector<std::unique_ptr<gl::Texture>> textures;  // grow-only pool, one per raster item
  int raster_rect_loc, raster_texture_loc;
  TextLayer text;
  FrameBatch batch;
  AxisLineRaster background;  // the clear colour and the CPU strokes, as runs of rows

  // this draw: the target, where in it, the frame's size
  RenderTarget* target = nullptr;
  Viewport viewport;
  bool whole = true;          // the viewport covers the whole target
  int width = 0, height = 0;  // px
  // what the stencil marks were last left in: marks carry over only into the same place
  uint64_t stencil_epoch = 0;
  Viewport stencil_viewport;

  Impl(const RendererOptions& o, void* ctx) : options(o), context(ctx) {
    raster_rect_loc = raster.program->uniform("u_rect");
    raster_texture_loc = raster.program->uniform("u_texture");
  }

  void begin(const viz::Frame& frame, RenderTarget& t, const Viewport& vp);
  void drawBackground();
  void upload();
  void run(const Command& c);
  void use(Kind& kind, size_t first);
  void setSize(const gl::Program& program, int loc) const {
    program.set(loc, static_cast<float>(width), static_cast<float>(height));
  }
};

void Renderer::Impl::begin(const viz::Frame& frame, RenderTarget& t, const Viewport& vp) {
  if (frame.width != vp.width || frame.height != vp.height)
    throw RenderError("render: frame is " + sizeText(frame.width, frame.height) +
                      " but the viewport is " + sizeText(vp.width, vp.height));
  if (vp.x < 0 || vp.y < 0 || vp.width <= 0 || vp.height <= 0 || vp.x + vp.width > t.width() ||
      vp.y + vp.height > t.height())
    throw RenderError("render: viewport " + sizeText(vp.width, vp.height) + " at " +
                      std::to_string(vp.x) + "," + std::to_string(vp.y) + " is not inside the " +
                      sizeText(t.width(), t.height()) + " target");
  t.bind();
  if (currentContext() != context)
    throw RenderError("render: the target's GL context is not the renderer's");
  target = &t;
  viewport = vp;
  whole = vp == Viewport{0, 0, t.width(), t.height()};
  width = frame.width;
  height = frame.height;
  gl::setDefaultState();
  gl::viewport(vp.x, vp.y, vp.width, vp.height);

  // stencil marks from an earlier frame count only in the same buffer at the same place
  if (t.stencilEpoch() != stencil_epoch || vp != stencil_viewport) batch.forgetStencil();
  stencil_epoch = t.stencilEpoch();
  stencil_viewport = vp;
  batch.cpu_axis_lines = options.cpu_axis_lines && t.uploadsRows();
}

void Renderer::Impl::upload() {
  // one buffer per kind, whole frame at once
  capsule.buffer.upload(batch.capsules.data(), batch.capsules.size() * sizeof(float));
  disc.buffer.upload(batch.discs.data(), batch.discs.size() * sizeof(float));
  arrow.buffer.upload(batch.arrows.data(), batch.arrows.size() * sizeof(float));
  fill.buffer.upload(batch.fills.data(), batch.fills.size() * sizeof(float));
  while (textures.size() < batch.rasters.size()) textures.push_back(std::make_unique<gl::Texture>());
  for (size_t i = 0; i < batch.rasters.size(); ++i) {
    const RasterItem& r = batch.rasters[i];
    textures[i]->upload(r.width, r.height, r.rgba.data(), true);
  }
}

void Renderer::Impl::drawBackground() {
  // the clear colour and the CPU strokes over it, uploaded run of rows by run of rows before
  // any GL geometry; a GL clear where the target cannot take rows (multisampled, or a
  // caller's framebuffer without a colour texture: it has no CPU strokes)
  const viz::Color& bg = batch.clear_color;
  if (!target->uploadsRows()) {
    gl::clear(bg.r * bg.a, bg.g * bg.a, bg.b * bg.a, bg.a, viewport.x, viewport.y,
              whole ? -1 : viewport.width, viewport.height);
    return;
  }
  background.draw(batch.axis_lines, bg, width, height);
  for (const RowRun& run : background.runs())
    target->uploadRows(viewport.x, viewport.y + run.y, width, run.rows, run.pixels, run.repeated);
}

void Renderer::Impl::use(Kind& kind, size_t first) {
  kind.program->use();
  setSize(*kind.program, kind.size_loc);
  kind.vao.attach(kind.buffer, kind.layout, first, kind.instanced);
}

void Renderer::Impl::run(const Command& c) {
  // flat dispatch on the pass; instanced sub-ranges offset the attribute pointers. Scissor
  // boxes are in frame pixels: moved to the viewport and held inside it
  int box[4];
  scissorIn(c.scissor, viewport, whole, box);
  if (c.pass == Pass::kClearStencil) {
    gl::clearStencil(box[0], box[1], whole ? -1 : viewport.width, viewport.height);
    return;
  }
  gl::scissor(box[0], box[1], box[2], box[3]);
  gl::stencil(c.stencil, c.ref);
  switch (c.pass) {
    case Pass::kFill:
      use(fill, 0);
      gl::drawTriangles(c.first, c.count);
      break;
    case Pass::kCapsule:
      use(capsule, c.first);
      gl::drawQuads(c.count);
      break;
    case Pass::kDisc:
      use(disc, c.first);
      gl::drawQuads(c.count);
      break;
    case Pass::kArrow:
      use(arrow, c.first);
      gl::drawQuads(c.count);
      break;
    case Pass::kRaster: {
      const RasterItem& r = batch.rasters[c.raster];
      raster.program->use();
      setSize(*raster.program, raster.size_loc);
      raster.program->set(raster_rect_loc, r.rect[0], r.rect[1], r.rect[2], r.rect[3]);
      raster.program->setInt(raster_texture_loc, 0);
      textures[c.raster]->bind(0);
      empty_vao.bind();
      gl::drawQuads(1);
      break;
    }
    case Pass::kClearStencil:
      break;
  }
}

namespace {
// the current context, or a RenderError when there is none to compile the shaders in
void* requireContext() {
  void* ctx = currentContext();
  if (!ctx) throw RenderError("render: no GL context is current (create the target first)");
  return ctx;
}
}  // namespace

Renderer::Renderer(const RendererOptions& options)
    : impl_(std::make_unique<Impl>(options, requireContext())) {}
Renderer::~Renderer() = default;

void Renderer::draw(const viz::Frame& frame, RenderTarget& target) {
  draw(frame, target, Viewport{0, 0, target.width(), target.height()});
}

void Renderer::draw(const viz::Frame& frame, RenderTarget& target, const Viewport& viewport) {
  // geometry in item order, then text and overlay on top
  Impl& m = *impl_;
  m.begin(frame, target, viewport);
  m.batch.build(frame);
  m.drawBackground();
  m.upload();
  for (const Command& c : m.batch.commands) m.run(c);
  gl::stencil(gl::Stencil::kOff, 0);
  if (!m.batch.texts.empty() || frame.overlay.visible)
    m.text.draw(m.batch.texts, frame.overlay, {viewport, target.width(), target.height()});
}

}  // namespace ambient::render
