#pragma once
// Where a viz::Text goes, line by line, so that the vector figure's text boxes coincide with
// the PNG's. The PNG draws text with Dear ImGui (stb_truetype): size_px is the line height
// (ascent - descent of hhea), the box is the advance sum (no kerning) by size_px per line, its
// top-left corner is floored to whole pixels, and the baseline sits the loaded size's rounded
// ascent below the top. A vertical text is that box rotated 90° counter-clockwise about pos.
#include <cairo.h>

#include <string>
#include <vector>

#include "viz/frame.h"

namespace ambient::vector {

struct FontFace;

struct TextLine {
  std::string text;     // UTF-8
  viz::Vec2 origin;     // px, top-left origin: the start of the baseline, before rotation
  std::vector<float> char_x;  // px from origin.x: where each character (code point) starts
};

struct TextPlacement {
  std::vector<TextLine> lines;
  float em_px = 0;      // px: the font size as cairo and SVG take it (the em square)
  bool vertical = false;
  viz::Vec2 pivot;      // px: a vertical text turns -90° (counter-clockwise on screen) about it
  viz::Color color;
};

// The placement of `text` whose anchor point is `pos_px` (image pixels, top-left origin).
// Empty lines list for empty text or a size <= 0.
TextPlacement placeText(const viz::Text& text, viz::Vec2 pos_px, const FontFace& face);

// The face at em size em_px, unhinted (the advances the placement assumes), on `cr`.
void setUnhintedFont(cairo_t* cr, float em_px, const FontFace& face);

// the em size (px) whose ascent - descent is size_px, as stb_truetype scales
float emForLineHeight(float size_px, const FontFace& face);

// px: advance width of a UTF-8 line at em size em_px, unhinted and without kerning
double advanceWidth(const std::string& line, float em_px, const FontFace& face);

// px: where each character of the line starts, from the line's start (one per code point;
// empty if the font does not map them one to one)
std::vector<float> characterStarts(const std::string& line, float em_px, const FontFace& face);

}  // namespace ambient::vector
