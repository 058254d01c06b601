// Row uploads into a colour texture: see texture_rows.h.
#include "render/texture_rows.h"

#include <GL/gl.h>
#include <GL/glext.h>

#include <algorithm>
#include <cstring>
#include <string>

#include "render/renderer.h"

namespace ambient::render {
namespace {
constexpr int kFillRows = 16;  // 120 KB at 1920 px: the fastest band size measured
}  // namespace

void TextureRows::upload(unsigned texture, int x, int y, int width, int rows, const uint32_t* pixels,
                         bool repeated) {
  glBindTexture(GL_TEXTURE_2D, texture);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  if (!repeated) {
    glTexSubImage2D(GL_TEXTURE_2D, 0, x, y, width, rows, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
  } else {
    // one row copied into a band of kFillRows (kept while the row stays the same), the band
    // uploaded as often as it takes
    const size_t row_bytes = static_cast<size_t>(width) * 4;
    if (fill_width_ != width || std::memcmp(fill_band_.data(), pixels, row_bytes) != 0) {
      fill_band_.resize(static_cast<size_t>(width) * kFillRows);
      fill_width_ = width;
      for (int r = 0; r < kFillRows; ++r)
        std::memcpy(fill_band_.data() + static_cast<size_t>(r) * width, pixels, row_bytes);
    }
    for (int y0 = y; y0 < y + rows; y0 += kFillRows)
      glTexSubImage2D(GL_TEXTURE_2D, 0, x, y0, width, std::min(kFillRows, y + rows - y0), GL_RGBA,
                      GL_UNSIGNED_BYTE, fill_band_.data());
  }
  glBindTexture(GL_TEXTURE_2D, 0);
}

void checkRowsInside(int x, int y, int width, int rows, int target_width, int target_height) {
  if (x < 0 || y < 0 || width < 0 || rows < 0 || x + width > target_width || y + rows > target_height)
    throw RenderError("render: rows " + std::to_string(y) + " to " + std::to_string(y + rows) +
                      " of columns " + std::to_string(x) + " to " + std::to_string(x + width) +
                      " lie outside the " + std::to_string(target_width) + "x" +
                      std::to_string(target_height) + " framebuffer");
}

}  // namespace ambient::render
