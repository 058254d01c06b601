#pragma once
// Figures of several plots: panel rectangles in a grid and a figure title.
#include <string>
#include <vector>

#include "viz/frame.h"

namespace ambient::viz {

// Pixel rects for n panels in `columns` columns (0 = one row), row by row from the top left,
// inside width × height, leaving room for a figure title of `title_px` at the top (0 = none);
// small gutters between panels (each plot keeps its own margins inside its rect). Rects are
// whole pixels, inside the image and disjoint. Returns an empty vector for n <= 0.
std::vector<PixelRect> layoutPanels(int width, int height, int n, int columns, float title_px);

// The font height (px) of a figure title: 12 pt.
float figureTitlePx(float px_per_pt);

// Adds a figure title text item (px) centred at the top, in its own unclipped panel over the
// whole frame (frame.width and frame.height must be set). Pass figureTitlePx(px_per_pt) as
// layoutPanels' title_px to leave room for it.
void addFigureTitle(Frame& frame, const std::string& title, float px_per_pt);

}  // namespace ambient::viz
