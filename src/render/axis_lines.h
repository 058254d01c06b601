#pragma once
// AxisLineRaster: opaque axis-aligned strokes (a platform's grid, a border) drawn on the CPU,
// with the capsule shader's coverage and llvmpipe's 8-bit "over" blend, into the strips of
// the frame they touch; the renderer uploads those strips over the clear.
//
// Why: llvmpipe shades every 4x4 block a thin stroke crosses, so the 31 lines of a 1080p grid
// cost it ~1.3 ms a frame. On the CPU each row of a horizontal stroke (each column of a
// vertical one) has one coverage and, away from crossings, one result: ~0.1 ms. The pixels
// are those of the GL path to within one level (tested against it).
#include <cstdint>
#include <vector>

#include "viz/frame.h"

namespace ambient::render {

// The colour the frame is cleared to as one RGBA8 word (byte k = channel k, R first in memory):
// premultiplied, each channel rounded to unorm8 as glClear converts it.
uint32_t packClear(const viz::Color& c);

// An opaque segment with round caps along x or y. GL pixels: x right, y up from the bottom.
struct AxisLine {
  viz::Vec2 a, b;                          // px; a.x == b.x or a.y == b.y
  float half_width = 0.5f;                 // px
  viz::Color color;                        // straight sRGB, alpha 1
  int scissor[4] = {0, 0, -1, -1};         // GL px x, y, w, h; w < 0 = whole frame
};

// A rectangle of pixels, GL px (x, y = bottom-left corner)
struct PixelBox {
  int x = 0, y = 0, w = 0, h = 0;
};

class AxisLineRaster {
 public:
  // Draws `lines` in order over a frame of width x height cleared to `clear` (straight sRGB,
  // drawn premultiplied like the GL clear). Afterwards boxes() lists the rectangles the lines
  // touched and pixels() holds their contents; pixels outside the boxes are stale.
  void draw(const std::vector<AxisLine>& lines, const viz::Color& clear, int width, int height);

  const std::vector<PixelBox>& boxes() const { return boxes_; }
  // RGBA8 premultiplied, GL row order (row 0 = bottom), `width` pixels a row
  const uint8_t* pixels() const { return reinterpret_cast<const uint8_t*>(pixels_.data()); }

  // the premultiplied source a stroke gives at one coverage, a byte a channel
  struct Source {
    uint32_t rgba[4];
    uint32_t inverse_alpha;
  };

 private:
  // one row (horizontal line) or column (vertical) of a line beside its segment
  struct Across {
    float v = 0;                           // px: pixel centre minus the line's centre
    float cov = 0;                         // coverage there
    Source source{};
    uint32_t over_clear = 0;               // the result over the clear colour
  };

  void drawLine(const AxisLine& line, const PixelBox& box, uint32_t clear);

  int width_ = 0, height_ = 0;
  std::vector<uint32_t> pixels_;           // one RGBA8 word a pixel, bytes in memory order
  std::vector<PixelBox> boxes_;
  std::vector<Across> across_;
};

// The pixels `line` can touch (where its coverage may be above zero), clipped to its scissor
// and the frame; w or h is 0 when nothing shows.
PixelBox axisLineBox(const AxisLine& line, int width, int height);

}  // namespace ambient::render
