#pragma once
// OffscreenTarget: an OSMesa OpenGL 3.3 core context and the framebuffer drawn into, read back
// to memory. The llvmpipe-specific devices live here: the rasterizer's thread count, the
// colour buffer as a texture that background rows are uploaded into (see AxisLineRaster),
// and a read back in bands that stay in cache. Together with gl_wrap.h, texture_rows.h and
// framebuffer_target.h this is where raw GL lives; the drawing code sees none of it.
#include <cstdint>
#include <vector>

#include "render/render_target.h"
#include "render/texture_rows.h"

namespace ambient::render {

struct OffscreenOptions {
  int width = 1280;  // px
  int height = 720;  // px
  int msaa = 0;      // samples; 0 = single-sampled (fewer if the driver offers fewer)
  // llvmpipe's rasterizer threads (LP_NUM_THREADS): -1 = the driver's default (one per core),
  // 0 = rasterize on the drawing thread (the cheapest while an encoder keeps the cores busy).
  // A user's LP_NUM_THREADS wins. llvmpipe reads it once, when the process creates its first
  // OSMesa context, so only the first target's value counts.
  int rasterizer_threads = -1;
};

class OffscreenTarget : public RenderTarget {
 public:
  // Creates a core-profile 3.3 context and an RGBA8 + depth/stencil framebuffer of the given
  // size, multisampled with `msaa` samples when msaa > 0 (resolved before read back), and
  // leaves the context current. Throws RenderError.
  explicit OffscreenTarget(const OffscreenOptions& options);
  ~OffscreenTarget() override;
  OffscreenTarget(const OffscreenTarget&) = delete;
  OffscreenTarget& operator=(const OffscreenTarget&) = delete;

  // New framebuffers of `width` x `height` (their contents undefined until drawn); nothing
  // happens when the size is unchanged. Throws RenderError.
  void resize(int width, int height);

  int width() const override { return width_; }
  int height() const override { return height_; }
  int samples() const override { return msaa_; }
  // makes the context current on this thread and binds the draw framebuffer
  void bind() override;
  bool uploadsRows() const override { return draw_texture_ != 0; }
  void uploadRows(int x, int y, int width, int rows, const uint32_t* pixels, bool repeated) override;
  uint64_t stencilEpoch() const override { return epoch_; }

  // Resolves (if multisampled) and reads the whole colour buffer into `rgba` (width x height
  // x 4 bytes), top row first. Binds the context first.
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

 private:
  void createFramebuffers();
  void deleteFramebuffers();
  void beginBands();                // the read state for every band: once a frame
  void readBand(int y0, int rows);  // image rows [y0, y0 + rows) into band_, top row first
  void finishBands();               // restores the pack state and the draw framebuffer,
                                    // checks for GL errors

  int width_, height_, msaa_;
  uint64_t epoch_ = newEpoch();
  void* osmesa_ = nullptr;                // OSMesaContext
  std::vector<uint8_t> osmesa_buffer_;    // the default framebuffer OSMesa insists on (4x4)
  unsigned draw_fbo_ = 0, draw_color_ = 0, draw_depth_ = 0;
  unsigned draw_texture_ = 0;             // the colour buffer when single-sampled
  unsigned resolve_fbo_ = 0, resolve_color_ = 0;
  std::vector<uint8_t> scratch_;          // bottom-up rows from glReadPixels
  std::vector<uint8_t> band_;             // one band of readPixelBands, top row first
  TextureRows rows_;                      // background row uploads into draw_texture_
  bool pack_invert_ = false;              // GL_MESA_pack_invert: read rows top-down
};

}  // namespace ambient::render
