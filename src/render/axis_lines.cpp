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

// distance from the centre of pixel i along the line to the segment [u0, u1] (0 beside it)
float alongOutside(float u0, float u1, int i) {
  const float u = static_cast<float>(i) + 0.5f;
  return std::max({u0 - u, 0.0f, u - u1});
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

void AxisLineRaster::prepare(const std::vector<AxisLine>& lines) {
  // per line: its box, where its segment's side ends and its caps begin, and the coverage
  // and source of each row (horizontal) or column (vertical) beside the segment
  prepared_.resize(lines.size());
  for (size_t i = 0; i < lines.size(); ++i) {
    const AxisLine& line = lines[i];
    const LineAxes ax = axesOf(line);
    Prepared& p = prepared_[i];
    p.line = &line;
    p.horizontal = ax.horizontal;
    p.u0 = ax.u0, p.u1 = ax.u1;
    p.grow = line.half_width + 0.5f;
    p.box = axisLineBox(line, width_, height_);
    const int u_first = ax.horizontal ? p.box.x : p.box.y, u_count = ax.horizontal ? p.box.w : p.box.h;
    const int v_first = ax.horizontal ? p.box.y : p.box.x, v_count = ax.horizontal ? p.box.h : p.box.w;
    p.side_lo = u_first + std::clamp(pixelIndex(std::ceil(ax.u0 - 0.5f)) - u_first, 0, u_count);
    p.side_hi = u_first + std::clamp(pixelIndex(std::floor(ax.u1 - 0.5f)) - u_first + 1,
                                     p.side_lo - u_first, u_count);
    p.across.resize(p.box.w > 0 ? v_count : 0);
    for (size_t j = 0; j < p.across.size(); ++j) {
      Across& a = p.across[j];
      a.v = static_cast<float>(v_first + static_cast<int>(j)) + 0.5f - ax.c;
      a.cov = coverage(p.grow, 0, a.v);
      a.source = sourceOf(line.color, a.cov);
      a.over_clear = over(background_, a.source);
    }
  }
}

bool AxisLineRaster::linesOnRow(int y, std::vector<int>& on_row) const {
  on_row.clear();
  bool composed = false;
  for (size_t i = 0; i < prepared_.size(); ++i) {
    const Prepared& p = prepared_[i];
    if (p.box.w == 0 || y < p.box.y || y >= p.box.y + p.box.h) continue;
    on_row.push_back(static_cast<int>(i));
    composed = composed || p.horizontal || y < p.side_lo || y >= p.side_hi;
  }
  return composed;
}

void AxisLineRaster::composeRow(int y, const std::vector<int>& on_row, uint32_t* row) const {
  std::fill(row, row + width_, background_);
  // beside a segment: the shared result where only the clear colour lies under the pixel
  // (all but the crossings), else the blend
  auto side = [this](uint32_t& p, const Across& a) {
    if (a.cov > 0) p = p == background_ ? a.over_clear : over(p, a.source);
  };
  // in a round cap each pixel has its own coverage
  auto cap = [](uint32_t& p, const Prepared& l, float along_out, float across) {
    if (const float cov = coverage(l.grow, along_out, across); cov > 0)
      p = over(p, sourceOf(l.line->color, cov));
  };
  for (const int i : on_row) {
    const Prepared& l = prepared_[i];
    if (l.horizontal) {
      // this row is one row across the line: its pixels run along it
      const Across& a = l.across[y - l.box.y];
      const int end = l.box.x + l.box.w;
      const int side_lo = std::clamp(l.side_lo, l.box.x, end), side_hi = std::clamp(l.side_hi, side_lo, end);
      for (int x = l.box.x; x < side_lo; ++x) cap(row[x], l, alongOutside(l.u0, l.u1, x), a.v);
      for (int x = side_lo; x < side_hi; ++x) side(row[x], a);
      for (int x = side_hi; x < end; ++x) cap(row[x], l, alongOutside(l.u0, l.u1, x), a.v);
    } else if (y >= l.side_lo && y < l.side_hi) {
      // beside a vertical segment: each column its own across
      for (int x = l.box.x; x < l.box.x + l.box.w; ++x) side(row[x], l.across[x - l.box.x]);
    } else {
      const float out = alongOutside(l.u0, l.u1, y);
      for (int x = l.box.x; x < l.box.x + l.box.w; ++x) cap(row[x], l, out, l.across[x - l.box.x].v);
    }
  }
}

size_t AxisLineRaster::appendRow(int y, const std::vector<int>& on_row) {
  const size_t offset = rows_.size();
  rows_.resize(offset + static_cast<size_t>(width_));
  composeRow(y, on_row, rows_.data() + offset);
  return offset;
}

std::vector<int> AxisLineRaster::stretchEnds() const {
  // the rows where the lines crossing a row, or the way one crosses it, can change
  std::vector<int> ends = {0, height_};
  for (const Prepared& p : prepared_) {
    if (p.box.w == 0) continue;
    ends.push_back(p.box.y);
    ends.push_back(p.box.y + p.box.h);
    if (!p.horizontal) {
      ends.push_back(std::clamp(p.side_lo, p.box.y, p.box.y + p.box.h));
      ends.push_back(std::clamp(p.side_hi, p.box.y, p.box.y + p.box.h));
    }
  }
  std::sort(ends.begin(), ends.end());
  ends.erase(std::unique(ends.begin(), ends.end()), ends.end());
  return ends;
}

void AxisLineRaster::addComposedRow(size_t offset, int y) {
  const bool follows = !runs_.empty() && !runs_.back().repeated &&
                       run_offsets_.back() + static_cast<size_t>(runs_.back().rows) * width_ == offset;
  if (follows) {
    ++runs_.back().rows;
  } else {
    runs_.push_back({y, 1, nullptr, false});
    run_offsets_.push_back(offset);
  }
}

void AxisLineRaster::draw(const std::vector<AxisLine>& lines, const viz::Color& clear, int width,
                          int height) {
  width_ = width;
  height_ = height;
  background_ = packClear(clear);
  prepare(lines);
  rows_.clear();
  patterns_.clear();
  runs_.clear();
  run_offsets_.clear();

  // bottom to top, in stretches of rows that the same lines cross in the same way (between
  // consecutive ends of boxes, segments and caps). A stretch only vertical segments cross is
  // one row repeated: it extends the run below when that repeats the same row, and reuses an
  // earlier row crossed by the same lines. Any other row is composed on its own and joins
  // the run of composed rows just below it.
  std::vector<int> on_row;
  const std::vector<int> ends = stretchEnds();
  for (size_t k = 0; k + 1 < ends.size(); ++k) {
    const int y0 = ends[k], y1 = ends[k + 1];
    if (linesOnRow(y0, on_row)) {
      for (int y = y0; y < y1; ++y) addComposedRow(appendRow(y, on_row), y);
      continue;
    }
    auto pattern = std::find_if(patterns_.begin(), patterns_.end(),
                                [&](const Pattern& p) { return p.lines == on_row; });
    if (pattern == patterns_.end()) {
      patterns_.push_back({on_row, appendRow(y0, on_row)});
      pattern = patterns_.end() - 1;
    }
    if (!runs_.empty() && runs_.back().repeated && run_offsets_.back() == pattern->offset) {
      runs_.back().rows += y1 - y0;
    } else {
      runs_.push_back({y0, y1 - y0, nullptr, true});
      run_offsets_.push_back(pattern->offset);
    }
  }
  // rows_ has stopped growing: point the runs at their pixels
  for (size_t k = 0; k < runs_.size(); ++k) runs_[k].pixels = rows_.data() + run_offsets_[k];
}

}  // namespace ambient::render
