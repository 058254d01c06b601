#pragma once
// Renderer: draws a viz::Frame into an RGBA image with OpenGL 3.3 core through OSMesa.
// Owns the GL context; create, use and destroy it on one thread.
#include <memory>
#include <stdexcept>

#include "image/image.h"
#include "viz/frame.h"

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

  // Milliseconds spent in the last draw: submitting + rasterizing, and reading back.
  double lastDrawMs() const;
  double lastReadbackMs() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ambient::render
