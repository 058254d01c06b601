#pragma once
// Renderer: draws a viz::Frame into an RGBA image with OpenGL 3.3 core through OSMesa.
// Owns the GL context; create, use and destroy it on one thread.
#include <cstdint>
#include <functional>
#include <memory>
#include <stdexcept>

#include "image/image.h"
#include "viz/frame.h"

struct ImGuiContext;

namespace ambient::render {

class RenderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct RenderOptions {
  int width = 1280;   // px
  int height = 720;   // px
  int msaa = 0;       // samples; 0 = analytic anti-aliasing only
  // opaque axis-aligned strokes first on a covering panel drawn on the CPU (AxisLineRaster;
  // single-sampled only). Off draws them as capsules, the reference its tests compare with.
  bool cpu_axis_lines = true;
};

class Renderer {
 public:
  // Creates the offscreen context and compiles the shaders. Throws RenderError.
  explicit Renderer(const RenderOptions& options);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Draws `frame` (its width/height must equal the options') and reads it back, top row first.
  void draw(const viz::Frame& frame, image::Image& out);
  image::Image draw(const viz::Frame& frame);

  // Panels of an interactive session over the frame. attachUi sets up ImGui's OpenGL 3 backend
  // in `ui` (a context whose fonts are added; its font texture is created now, so build its
  // frames after this call); the backend is shut down with the renderer or the next attachUi.
  // drawWithUi draws `frame`, then the draw data of the attached context's last
  // ImGui::Render(), and reads back. ImGui's current context is restored. Throws RenderError.
  void attachUi(ImGuiContext* ui);
  void drawWithUi(const viz::Frame& frame, image::Image& out);

  // Draws `frame` and hands the picture over in bands of `band_rows` rows, top band first:
  // consume(rgba, y0, rows) gets rows [y0, y0 + rows) of the image, top-down, valid only during
  // the call. A consumer that converts each band while it is in cache (the MP4 sink) saves
  // writing and re-reading a whole frame (8 MB at 1080p). Single-sampled renderers only.
  using BandConsumer = std::function<void(const uint8_t* rgba, int y0, int rows)>;
  void drawInBands(const viz::Frame& frame, int band_rows, const BandConsumer& consume);

  // Milliseconds spent in the last draw: submitting + rasterizing, and reading back.
  double lastDrawMs() const;
  double lastReadbackMs() const;

 private:
  void submit(const viz::Frame& frame);  // everything up to the read back

  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ambient::render
