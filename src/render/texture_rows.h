#pragma once
// TextureRows: rows of pixels copied from the CPU into a colour texture (the background of a
// frame, see AxisLineRaster), shared by the targets that can take them. Raw GL.
#include <cstdint>
#include <vector>

namespace ambient::render {

class TextureRows {
 public:
  // Copies `rows` rows of RGBA8 words, `width` a row, into level 0 of 2-D texture `texture`
  // at texel (x, y) upward (y = 0: the bottom row): the rows at `pixels` one after another,
  // or, when `repeated`, the one row at `pixels` in each of them. The caller has checked the
  // rectangle against the texture's size. Leaves no texture bound to GL_TEXTURE_2D.
  // Why repeated rows: a background is mostly one row over and over (a plain colour, or the
  // vertical lines of a grid). That row goes into a small band that stays in cache, and the
  // band is uploaded again and again: at 1080p a plain fill takes 0.12-0.18 ms this way, where
  // llvmpipe's glClear (which fills each 64 x 64 tile 256 bytes at a time) takes 0.44 ms.
  void upload(unsigned texture, int x, int y, int width, int rows, const uint32_t* pixels,
              bool repeated);

 private:
  std::vector<uint32_t> fill_band_;  // kFillRows copies of the last repeated row
  int fill_width_ = 0;               // px: the width of a row in fill_band_
};

// Throws RenderError unless the `width` x `rows` rectangle at (x, y) lies inside a
// target_width x target_height target.
void checkRowsInside(int x, int y, int width, int rows, int target_width, int target_height);

}  // namespace ambient::render
