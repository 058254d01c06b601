#pragma once
// SVG <text> for placed texts. cairo's SVG surface turns glyphs into <symbol> outlines and
// <use> references (no text to select or search), so the SVG writer lets cairo draw the
// geometry and writes the text itself: real <text> elements in DejaVu Sans, with the font
// embedded as an @font-face data URI so a browser draws the same glyphs.
#include <string>
#include <vector>

#include "vector/text_placement.h"

namespace ambient::vector {

// a <style> with the embedded font and a <g> of <text> elements, in pixel units scaled by
// `scale` (SVG user units per px); to go after the geometry, before </svg>
std::string svgTextBlock(const std::vector<TextPlacement>& texts, double scale);

// text with &, <, >, " and ' escaped for XML
std::string xmlEscape(const std::string& text);

}  // namespace ambient::vector
