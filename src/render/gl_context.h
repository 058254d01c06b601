#pragma once
// GlContext: the OSMesa offscreen OpenGL 3.3 core context and the framebuffers drawn into.
// Together with gl_wrap.h this is where raw GL lives; the drawing code sees neither.
#include <cstdint>
#include <vector>

namespace ambient::render {

class GlContext {
 public:
  // Creates a core-profile 3.3 context and an RGBA8 + depth/stencil framebuffer of the given
  // size, multisampled with `msaa` samples when msaa > 0 (resolved before read back).
  // Throws RenderError.
  GlContext(int width, int height, int msaa);
  ~GlContext();
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;

  // Makes the context current on this thread and binds the draw framebuffer.
  void makeCurrent();

  // Copies `rows` rows of RGBA8 words (byte k = channel k), `width` a row, into the colour
  // buffer from GL row y (row 0 = bottom) up: the rows at `pixels` one after another, or,
  // when `repeated`, the one row at `pixels` in each of them. Single-sampled framebuffers
  // only; throws RenderError for rows outside the framebuffer.
  // Why repeated rows: a background is mostly one row over and over (a plain colour, or the
  // vertical lines of a grid). That row goes into a small band that stays in cache, and the
  // band is uploaded again and again: at 1080p a plain fill takes 0.12-0.18 ms this way, where
  // llvmpipe's glClear (which fills each 64 x 64 tile 256 bytes at a time) takes 0.44 ms.
  void uploadRows(int y, int rows, const uint32_t* pixels, bool repeated);

  // Resolves (if multisampled) and reads the colour buffer into `rgba`, top row first.
  void readPixels(uint8_t* rgba);

  // Reads the colour buffer in bands of `band_rows` rows, top band first, each into a small
  // buffer that stays in cache, and hands each to `consume(rgba, y0, rows)` (y0: the band's
  // first image row, counted from the top; rows top-down). Single-sampled framebuffers only.
  template <class Consume>
  void readPixelBands(int band_rows, Consume&& consume) {
    beginBands();
    for (int y0 = 0; y0 < height_; y0 += band_rows) {
      const int rows = y0 + band_rows <= height_ ? band_rows : height_ - y0;
      readBand(y0, rows);
      consume(static_cast<const uint8_t*>(band_.data()), y0, rows);
    }
    finishBands();
  }

  int width() const { return width_; }
  int height() const { return height_; }
  int samples() const { return msaa_; }

 private:
  void createFramebuffers();
  void beginBands();                // the read state for every band: once a frame
  void readBand(int y0, int rows);  // image rows [y0, y0 + rows) into band_, top row first
  void finishBands();               // restores the pack state and the draw framebuffer,
                                    // checks for GL errors

  int width_, height_, msaa_;
  void* osmesa_ = nullptr;                // OSMesaContext
  std::vector<uint8_t> osmesa_buffer_;    // the default framebuffer OSMesa insists on (1x1)
  unsigned draw_fbo_ = 0, draw_color_ = 0, draw_depth_ = 0;
  unsigned draw_texture_ = 0;             // the colour buffer when single-sampled
  unsigned resolve_fbo_ = 0, resolve_color_ = 0;
  std::vector<uint8_t> scratch_;          // bottom-up rows from glReadPixels
  std::vector<uint8_t> band_;             // one band of readPixelBands, top row first
  std::vector<uint32_t> fill_band_;       // kFillRows copies of the last repeated row
  bool pack_invert_ = false;              // GL_MESA_pack_invert: read rows top-down
};

}  // namespace ambient::render
