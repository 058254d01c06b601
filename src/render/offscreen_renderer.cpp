// A Renderer with its own OffscreenTarget: see offscreen_renderer.h.
#include "render/offscreen_renderer.h"

#include <chrono>
#include <string>

namespace ambient::render {
namespace {

using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

}  // namespace

OffscreenRenderer::OffscreenRenderer(const RenderOptions& o)
    : target_({o.width, o.height, o.msaa, o.rasterizer_threads}), renderer_({o.cpu_axis_lines}) {}

OffscreenRenderer::~OffscreenRenderer() {
  // the renderer's GL objects are deleted in the target's context
  target_.bind();
}

void OffscreenRenderer::submit(const viz::Frame& frame) {
  const auto t0 = Clock::now();
  renderer_.draw(frame, target_);
  draw_ms_ = msSince(t0);
}

void OffscreenRenderer::draw(const viz::Frame& frame, image::Image& out) {
  submit(frame);
  if (out.width != frame.width || out.height != frame.height) out = image::Image(frame.width, frame.height);
  // read back (this waits for the rasterizer to finish)
  const auto t1 = Clock::now();
  target_.readPixels(out.rgba.data());
  readback_ms_ = msSince(t1);
}

image::Image OffscreenRenderer::draw(const viz::Frame& frame) {
  image::Image out(frame.width, frame.height);
  draw(frame, out);
  return out;
}

void OffscreenRenderer::drawInBands(const viz::Frame& frame, int band_rows, const BandConsumer& consume) {
  if (band_rows < 1) throw RenderError("render: bands of " + std::to_string(band_rows) + " rows");
  if (target_.samples() > 0) throw RenderError("render: banded read back needs a single-sampled renderer");
  submit(frame);
  // read back band by band (the first band waits for the rasterizer); the consumer's time
  // counts as read back too
  const auto t1 = Clock::now();
  target_.readPixelBands(band_rows, consume);
  readback_ms_ = msSince(t1);
}

}  // namespace ambient::render
