#pragma once
// paintFrame: a viz::Frame drawn into any cairo context (PDF, SVG or image surface) as the GL
// renderer draws it (render/frame_batch.cpp, shaders/): the same pixel geometry, as paths.
// The context's user space must be the frame's pixels (top-left origin, y down); a PDF or SVG
// writer scales points to pixels first. The heads-up overlay is not drawn (figures have none).
#include <cairo.h>

#include <vector>

#include "vector/text_placement.h"
#include "viz/frame.h"

namespace ambient::vector {

enum class TextMode {
  kGlyphs,     // text as cairo text (a PDF keeps it as text with the font embedded)
  kCollect,    // text only placed and returned, for a writer that emits it itself (SVG)
};

// Draws `frame`; returns every text item's placement (in drawing order) whatever the mode.
std::vector<TextPlacement> paintFrame(cairo_t* cr, const viz::Frame& frame, TextMode mode);

// Draws one placed text with the embedded font.
void paintText(cairo_t* cr, const TextPlacement& text);

}  // namespace ambient::vector
