// Opaque axis-aligned strokes on the CPU: see axis_lines.h.
#include "render/axis_lines.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>

namespace ambient::render {
namespace {

// pixels are RGBA8 words whose byte k (bits 8k..8k+7) is channel k: R first in memory
static_assert(std::endian::native == std::endian::little, "AxisLineRaster packs RGBA little-endian");

// float [0, 1] -> unorm8 as llvmpipe converts shader outputs: scaled by 255/256 and added to
// 2^15, so the float addition rounds to nearest and the low 8 mantissa bits are the result
uint32_t toUnorm8(float x) {
  volatile float scaled = x * (255.0f / 256.0f);  // two roundings, as the JIT code does
  const float biased = scaled + 32768.0f;
  uint32_t bits;
  std::memcpy(&bits, &biased, sizeof bits);
  return bits & 0xffu;
}

// a * b / 255 as llvmpipe's 8-bit blend computes it (lp_build_mul_norm)
uint32_t mulNorm8(uint32_t a, uint32_t b) {
  uint32_t ab = a * b;
  ab += ab >> 8;
  return (ab + 128) >> 8;
}

using Source = AxisLineRaster::Source;

Source sourceOf(const viz::Color& c, float cov) {
  // the shader: alpha = c.a * coverage, frag = (c.rgb * alpha, alpha)
  const float alpha = c.a * cov;
  Source s{{toUnorm8(c.r * alpha), toUnorm8(c.g * alpha), toUnorm8(c.b * alpha), toUnorm8(alpha)}, 0};
  s.inverse_alpha = 255 - s.rgba[3];
  return s;
}

// "over" with GL_ONE, GL_ONE_MINUS_SRC_ALPHA on one RGBA8 word (bytes in memory order)
uint32_t over(uint32_t dst, const Source& s) {
  uint32_t out = 0;
  for (int k = 0; k < 4; ++k) {
    const uint32_t d = (dst >> (8 * k)) & 0xffu;
    out |= std::min<uint32_t>(255, s.rgba[k] + mulNorm8(d, s.inverse_alpha)) << (8 * k);
  }
  return out;
}

// the capsule shader's coverage: a 1 px ramp centred on the edge, half_width + 0.5 - distance
float coverage(float grow, float along_out, float across) {
  const float d = std::sqrt(along_out * along_out + across * across);
  return std::clamp(grow - d, 0.0f, 1.0f);
}

// a line in its own axes: u along it, v across it (x, y for horizontal lines; y, x for vertical)
struct LineAxes {
  bool horizontal;
  float u0, u1, c;  // px: the segment [u0, u1] on the line v = c
};

LineAxes axesOf(const AxisLine& l) {
  if (l.a.y == l.b.y) return {true, std::min(l.a.x, l.b.x), std::max(l.a.x, l.b.x), l.a.y};
  return {false, std::min(l.a.y, l.b.y), std::max(l.a.y, l.b.y), l.a.x};
}

// a pixel index from a float position, held to [-2, 2^24] first: far off-frame ends (or a
// coordinate gone wild) must not overflow the conversion
int pixelIndex(float v) { return static_cast<int>(std::clamp(v, -2.0f, 16777216.0f)); }

// distance from the pixel centre at u to the segment, along the line (0 beside it)
float alongOutside(const LineAxes& ax, int i) {
  const float u = static_cast<float>(i) + 0.5f;
  return std::max({ax.u0 - u, 0.0f, u - ax.u1});
}

}  // namespace

uint32_t packClear(const viz::Color& c) {
  // as the renderer clears: premultiplied, each channel to unorm8 with rounding
  const float rgba[4] = {c.r * c.a, c.g * c.a, c.b * c.a, c.a};
  uint32_t word = 0;
  for (int k = 0; k < 4; ++k)
    word |= static_cast<uint32_t>(std::lround(std::clamp(rgba[k], 0.0f, 1.0f) * 255)) << (8 * k);
  return word;
}

PixelBox axisLineBox(const AxisLine& line, int width, int height) {
  // pixel centres strictly inside the quad the shader would be run on (grown by half width +
  // 0.5 px): outside it the coverage is zero
  const LineAxes ax = axesOf(line);
  const float grow = line.half_width + 0.5f;
  const int u_lo = pixelIndex(std::ceil(ax.u0 - grow - 0.5f));
  const int u_hi = pixelIndex(std::floor(ax.u1 + grow - 0.5f));
  const int v_lo = pixelIndex(std::ceil(ax.c - grow - 0.5f));
  const int v_hi = pixelIndex(std::floor(ax.c + grow - 0.5f));
  int x0 = ax.horizontal ? u_lo : v_lo, x1 = ax.horizontal ? u_hi : v_hi;
  int y0 = ax.horizontal ? v_lo : u_lo, y1 = ax.horizontal ? v_hi : u_hi;

  // clip to the frame and the scissor box
  x0 = std::max(x0, 0), y0 = std::max(y0, 0);
  x1 = std::min(x1, width - 1), y1 = std::min(y1, height - 1);
  if (line.scissor[2] >= 0) {
    x0 = std::max(x0, line.scissor[0]), y0 = std::max(y0, line.scissor[1]);
    x1 = std::min(x1, line.scissor[0] + line.scissor[2] - 1);
    y1 = std::min(y1, line.scissor[1] + line.scissor[3] - 1);
  }
  if (x1 < x0 || y1 < y0) return {x0, y0, 0, 0};
  return {x0, y0, x1 - x0 + 1, y1 - y0 + 1};
}

void AxisLineRaster::draw(const std::vector<AxisLine>& lines, const viz::Color& clear, int width,
                          int height) {
  if (width != width_ || height != height_) {
    width_ = width;
    height_ = height;
    pixels_.assign(static_cast<size_t>(width) * height, 0);
  }

  // every box starts as the clear colour, then the lines go on in order (crossings overlap
  // boxes, so all are cleared before any is drawn)
  const uint32_t background = packClear(clear);
  boxes_.clear();
  for (const AxisLine& l : lines) boxes_.push_back(axisLineBox(l, width, height));
  for (const PixelBox& b : boxes_)
    for (int y = b.y; y < b.y + b.h; ++y) {
      uint32_t* row = pixels_.data() + static_cast<size_t>(y) * width_;
      std::fill(row + b.x, row + b.x + b.w, background);
    }
  for (size_t i = 0; i < lines.size(); ++i)
    if (boxes_[i].w > 0) drawLine(lines[i], boxes_[i], background);

  boxes_.erase(std::remove_if(boxes_.begin(), boxes_.end(), [](const PixelBox& b) { return b.w == 0; }),
               boxes_.end());
}

void AxisLineRaster::drawLine(const AxisLine& line, const PixelBox& box, uint32_t clear) {
  const LineAxes ax = axesOf(line);
  const float grow = line.half_width + 0.5f;

  // across the line: one coverage per row (horizontal) or column (vertical) beside the
  // segment, and the result it gives over the clear colour
  const int v_first = ax.horizontal ? box.y : box.x, v_count = ax.horizontal ? box.h : box.w;
  const int u_first = ax.horizontal ? box.x : box.y, u_count = ax.horizontal ? box.w : box.h;
  across_.resize(v_count);
  for (int j = 0; j < v_count; ++j) {
    Across& a = across_[j];
    a.v = static_cast<float>(v_first + j) + 0.5f - ax.c;
    a.cov = coverage(grow, 0, a.v);
    a.source = sourceOf(line.color, a.cov);
    a.over_clear = over(clear, a.source);
  }

  // along the line: pixel centres on the segment share their row's (column's) coverage; past
  // its ends, in the round caps, each pixel has its own
  const size_t along_step = ax.horizontal ? 1 : width_, across_step = ax.horizontal ? width_ : 1;
  uint32_t* origin = pixels_.data() + static_cast<size_t>(box.y) * width_ + box.x;
  auto pixel = [&](int i, int j) -> uint32_t& { return origin[i * along_step + j * across_step]; };
  const int side_lo = std::clamp(pixelIndex(std::ceil(ax.u0 - 0.5f)) - u_first, 0, u_count);
  const int side_hi = std::clamp(pixelIndex(std::floor(ax.u1 - 0.5f)) - u_first + 1, side_lo, u_count);
  auto cap = [&](int i) {
    const float out = alongOutside(ax, u_first + i);
    for (int j = 0; j < v_count; ++j)
      if (const float cov = coverage(grow, out, across_[j].v); cov > 0) {
        uint32_t& p = pixel(i, j);
        p = over(p, sourceOf(line.color, cov));
      }
  };
  for (int i = 0; i < side_lo; ++i) cap(i);
  for (int i = side_hi; i < u_count; ++i) cap(i);

  // beside the segment: the shared result where only the clear colour lies under the pixel
  // (all but the crossings), else the blend. Rows of a horizontal line run along memory,
  // so its loop is across-then-along; a vertical line's the other way round.
  auto side = [&](int i, int j) {
    uint32_t& p = pixel(i, j);
    p = p == clear ? across_[j].over_clear : over(p, across_[j].source);
  };
  if (ax.horizontal) {
    for (int j = 0; j < v_count; ++j)
      if (across_[j].cov > 0)
        for (int i = side_lo; i < side_hi; ++i) side(i, j);
  } else {
    for (int i = side_lo; i < side_hi; ++i)
      for (int j = 0; j < v_count; ++j)
        if (across_[j].cov > 0) side(i, j);
  }
}

}  // namespace ambient::render
