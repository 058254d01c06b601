// Grid layout of plot panels and the figure title.
#include "viz/figure_layout.h"

#include <algorithm>
#include <cmath>

#include "viz/plot.h"
#include "viz/plot_text.h"
#include "viz/style.h"

namespace ambient::viz {
namespace {

// room above the panels for a title of height title_px: the text and half of it below
float titleBand(float title_px) { return title_px > 0 ? std::ceil(1.6f * title_px) : 0; }

}  // namespace

std::vector<PixelRect> layoutPanels(int width, int height, int n, int columns, float title_px) {
  std::vector<PixelRect> out;
  if (n <= 0 || width <= 0 || height <= 0) return out;
  const int cols = columns <= 0 ? n : std::min(columns, n);
  const int rows = (n + cols - 1) / cols;

  // gutters: 1 % of the smaller side, at least 2 px
  const float gutter = std::max(2.0f, std::round(0.01f * std::min(width, height)));
  const float top = std::min(titleBand(title_px), 0.5f * height);
  const float cell_w = (width - gutter * (cols - 1)) / cols;
  const float cell_h = (height - top - gutter * (rows - 1)) / rows;

  // whole-pixel edges from the cell grid, so neighbours never overlap
  for (int i = 0; i < n; ++i) {
    const int r = i / cols, c = i % cols;
    const float x0 = std::round(c * (cell_w + gutter)), x1 = std::round(c * (cell_w + gutter) + cell_w);
    const float y0 = std::round(top + r * (cell_h + gutter));
    const float y1 = std::round(top + r * (cell_h + gutter) + cell_h);
    out.push_back({x0, y0, std::max(0.0f, x1 - x0), std::max(0.0f, y1 - y0)});
  }
  return out;
}

float figureTitlePx(float px_per_pt) { return plotTextPx(12, px_per_pt); }

void addFigureTitle(Frame& frame, const std::string& title, float px_per_pt) {
  if (title.empty()) return;
  const float size = figureTitlePx(px_per_pt);
  Panel p;
  p.viewport = {0, 0, float(frame.width), float(frame.height)};
  p.world = {0, double(frame.width), double(frame.height), 0};   // image px, y down
  p.clip = false;
  addRichText(p.items, title, {0.5f * frame.width, std::round(0.3f * size)}, size, palette::kInk, {0.5f, 0});
  frame.panels.push_back(std::move(p));
}

}  // namespace ambient::viz
