#pragma once
// AxisLineRaster: opaque axis-aligned strokes (a platform's grid, a border) drawn on the CPU,
// with the capsule shader's coverage and llvmpipe's 8-bit "over" blend, into the rows of the
// background; the renderer uploads those rows as the frame's background.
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

// A run of background rows for the upload: `rows` rows from GL row `y` (row 0 = bottom).
// `repeated`: every one of them is the single row at `pixels`; otherwise `pixels` holds the
// `rows` rows one after another. RGBA8 premultiplied words, `width` a row.
struct RowRun {
  int y = 0, rows = 0;
  const uint32_t* pixels = nullptr;
  bool repeated = false;
};

class AxisLineRaster {
 public:
  // Composes the background: the clear colour (straight sRGB, premultiplied like the GL
  // clear) with `lines` drawn over it in order. Afterwards runs() covers every row of the
  // frame once, bottom to top.
  // Why rows: a grid's vertical lines look the same in every row they cross, so all the rows
  // between two horizontal lines are one row repeated; only rows a horizontal line or a round
  // cap touches are composed one by one. The upload then copies a band that stays in cache,
  // as a plain fill does.
  void draw(const std::vector<AxisLine>& lines, const viz::Color& clear, int width, int height);

  const std::vector<RowRun>& runs() const { return runs_; }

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
  // a line ready to be drawn row by row
  struct Prepared {
    const AxisLine* line = nullptr;
    bool horizontal = false;
    float u0 = 0, u1 = 0, grow = 0;        // px: the segment along the line; half width + 0.5
    PixelBox box;                          // the pixels it can touch
    int side_lo = 0, side_hi = 0;          // pixel index along the line: [lo, hi) beside the
                                           // segment, the rest in the round caps
    std::vector<Across> across;            // one per row (horizontal) or column (vertical) of box
  };

  void prepare(const std::vector<AxisLine>& lines);
  // the lines touching row y, in order; true when any touches it other than beside a
  // vertical segment (a horizontal line, a cap), so that the row is not a repeat
  bool linesOnRow(int y, std::vector<int>& on_row) const;
  // row y with the lines on it, composed into `row`
  void composeRow(int y, const std::vector<int>& on_row, uint32_t* row) const;
  // a new row at the end of rows_, composed; its offset
  size_t appendRow(int y, const std::vector<int>& on_row);
  // the first row of each stretch the same lines cross in the same way, and the frame's height
  std::vector<int> stretchEnds() const;
  // composed row y (at `offset` in rows_) into the runs
  void addComposedRow(size_t offset, int y);

  int width_ = 0, height_ = 0;
  uint32_t background_ = 0;
  std::vector<Prepared> prepared_;
  std::vector<uint32_t> rows_;             // the composed rows, `width_` words each
  struct Pattern {
    std::vector<int> lines;                // the vertical lines of a repeated row
    size_t offset;                         // its pixels in rows_
  };
  std::vector<Pattern> patterns_;
  std::vector<RowRun> runs_;
  std::vector<size_t> run_offsets_;        // each run's pixels in rows_ (rows_ may grow)
};

// The pixels `line` can touch (where its coverage may be above zero), clipped to its scissor
// and the frame; w or h is 0 when nothing shows.
PixelBox axisLineBox(const AxisLine& line, int width, int height);

}  // namespace ambient::render
