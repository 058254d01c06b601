#pragma once
// OffscreenRenderer: a Renderer and the OffscreenTarget it draws into, for batch work (stills,
// videos, benchmarks, tests): each draw fills the whole target and reads it back. A viewer that composes its own UI over the scene uses the two parts itself.
#include <cstdint>
#include <functional>

#include "image/image.h"
#include "render/offscreen_target.h"
#include "render/renderer.h"

namespace ambient::render {

struct RenderOptions {
  int width = 1280;   // px: the target's size until resize()
  int height = 720;   // px
  int msaa = 0;       // samples; 0 = analytic anti-aliasing only
  // opaque axis-aligned strokes on the CPU (single-sampled only): see RendererOptions
  bool cpu_axis_lines = true;
  int rasterizer_threads = -1;  // LP_NUM_THREADS: see OffscreenOptions
};

class OffscreenRenderer {
 public:
  // Creates the OSMesa context and framebuffer, then the renderer in it. Throws RenderError.
  explicit OffscreenRenderer(const RenderOptions& options);
  ~OffscreenRenderer();
  OffscreenRenderer(const OffscreenRenderer&) = delete;
  OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;

  // A new target size (a viewer's window resized); the next frames must have it.
  void resize(int width, int height) { target_.resize(width, height); }

  // Draws `frame` (its size must be the target's) and reads it back, top row first.
  void draw(const viz::Frame& frame, image::Image& out);
  image::Image draw(const viz::Frame& frame);

  // Draws `frame` and hands the picture over in bands of `band_rows` rows, top band first:
  // consume(rgba, y0, rows) gets rows [y0, y0 + rows) of the image, top-down, valid only during
  // the call. A consumer that converts each band while it is in cache (the MP4 sink) saves
  // writing and re-reading a whole frame (8 MB at 1080p). Single-sampled renderers only.
  using BandConsumer = std::function<void(const uint8_t* rgba, int y0, int rows)>;
  void drawInBands(const viz::Frame& frame, int band_rows, const BandConsumer& consume);

  // Milliseconds spent in the last draw: submitting + rasterizing, and reading back.
  double lastDrawMs() const { return draw_ms_; }
  double lastReadbackMs() const { return readback_ms_; }

  OffscreenTarget& target() { return target_; }
  Renderer& renderer() { return renderer_; }

 private:
  void submit(const viz::Frame& frame);  // everything up to the read back

  OffscreenTarget target_;   // first: the renderer's GL objects live in its context
  Renderer renderer_;
  double draw_ms_ = 0, readback_ms_ = 0;
};

}  // namespace ambient::render
