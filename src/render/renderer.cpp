// Renderer: executes a FrameBatch with the GL wrapper, then text, then reads back.
#include "render/renderer.h"

#include <chrono>
#include <string>

#include "render/axis_lines.h"
#include "render/frame_batch.h"
#include "render/gl_context.h"
#include "render/gl_wrap.h"
#include "render/shader_sources.h"
#include "render/text_layer.h"
#include "render/ui_layer.h"

namespace ambient::render {
namespace {

using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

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

}  // namespace

struct Renderer::Impl {
  RenderOptions options;
  GlContext context;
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
  std::unique_ptr<UiLayer> ui;  // a session's panels (attachUi), drawn over the frame
  double draw_ms = 0, readback_ms = 0;

  explicit Impl(const RenderOptions& o)
      : options(o), context(o.width, o.height, o.msaa), text(o.width, o.height) {
    raster_rect_loc = raster.program->uniform("u_rect");
    raster_texture_loc = raster.program->uniform("u_texture");
    batch.cpu_axis_lines = o.cpu_axis_lines && context.samples() == 0;
  }

  void drawBackground();

  void upload();
  void run(const Command& c);
  void use(Kind& kind, size_t first);
};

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
  // any GL geometry; a GL clear where the colour buffer is multisampled (it has no CPU strokes)
  const viz::Color& bg = batch.clear_color;
  if (context.samples() > 0) {
    gl::clear(bg.r * bg.a, bg.g * bg.a, bg.b * bg.a, bg.a);
    return;
  }
  background.draw(batch.axis_lines, bg, options.width, options.height);
  for (const RowRun& run : background.runs()) context.uploadRows(run.y, run.rows, run.pixels, run.repeated);
}

void Renderer::Impl::use(Kind& kind, size_t first) {
  kind.program->use();
  kind.program->set(kind.size_loc, static_cast<float>(options.width),
                    static_cast<float>(options.height));
  kind.vao.attach(kind.buffer, kind.layout, first, kind.instanced);
}

void Renderer::Impl::run(const Command& c) {
  // flat dispatch on the pass; instanced sub-ranges offset the attribute pointers
  if (c.pass == Pass::kClearStencil) {
    gl::clearStencil();
    return;
  }
  gl::scissor(c.scissor[0], c.scissor[1], c.scissor[2], c.scissor[3]);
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
      raster.program->set(raster.size_loc, static_cast<float>(options.width),
                          static_cast<float>(options.height));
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

Renderer::Renderer(const RenderOptions& options) : impl_(std::make_unique<Impl>(options)) {}

Renderer::~Renderer() {
  // the panels' backend deletes its GL objects, so its context must be current
  if (impl_->ui) impl_->context.makeCurrent();
  impl_->ui.reset();
}

void Renderer::submit(const viz::Frame& frame) {
  Impl& m = *impl_;
  if (frame.width != m.options.width || frame.height != m.options.height)
    throw RenderError("render: frame is " + std::to_string(frame.width) + "x" +
                      std::to_string(frame.height) + " but the renderer is " +
                      std::to_string(m.options.width) + "x" + std::to_string(m.options.height));

  // geometry in item order, then text and overlay on top
  const auto t0 = Clock::now();
  m.context.makeCurrent();
  gl::setDefaultState();
  m.batch.build(frame);
  m.drawBackground();
  m.upload();
  for (const Command& c : m.batch.commands) m.run(c);
  gl::stencil(gl::Stencil::kOff, 0);
  if (!m.batch.texts.empty() || frame.overlay.visible) m.text.draw(m.batch.texts, frame.overlay);
  m.draw_ms = msSince(t0);
}

void Renderer::draw(const viz::Frame& frame, image::Image& out) {
  submit(frame);
  if (out.width != frame.width || out.height != frame.height) out = image::Image(frame.width, frame.height);
  // read back (this waits for the rasterizer to finish)
  const auto t1 = Clock::now();
  impl_->context.readPixels(out.rgba.data());
  impl_->readback_ms = msSince(t1);
}

void Renderer::drawInBands(const viz::Frame& frame, int band_rows, const BandConsumer& consume) {
  if (band_rows < 1) throw RenderError("render: bands of " + std::to_string(band_rows) + " rows");
  if (impl_->context.samples() > 0)
    throw RenderError("render: banded read back needs a single-sampled renderer");
  submit(frame);
  // read back band by band (the first band waits for the rasterizer); the consumer's time
  // counts as read back too
  const auto t1 = Clock::now();
  impl_->context.readPixelBands(band_rows, consume);
  impl_->readback_ms = msSince(t1);
}

void Renderer::attachUi(ImGuiContext* ui) {
  impl_->context.makeCurrent();
  impl_->ui.reset();
  impl_->ui = std::make_unique<UiLayer>(ui);
}

void Renderer::drawWithUi(const viz::Frame& frame, image::Image& out) {
  if (!impl_->ui) throw RenderError("render: drawWithUi before attachUi");
  submit(frame);
  // the panels over everything the frame drew, on the same framebuffer
  gl::setDefaultState();
  impl_->ui->draw();
  if (out.width != frame.width || out.height != frame.height) out = image::Image(frame.width, frame.height);
  const auto t1 = Clock::now();
  impl_->context.readPixels(out.rgba.data());
  impl_->readback_ms = msSince(t1);
}

image::Image Renderer::draw(const viz::Frame& frame) {
  image::Image out(frame.width, frame.height);
  draw(frame, out);
  return out;
}

double Renderer::lastDrawMs() const { return impl_->draw_ms; }
double Renderer::lastReadbackMs() const { return impl_->readback_ms; }

}  // namespace ambient::render
