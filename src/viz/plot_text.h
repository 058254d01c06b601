#pragma once
// Text for plots without a renderer: DejaVu Sans advance widths (so margins and legend boxes
// fit the real labels) and a small markup for sub/superscripts, laid out as several Text items.
#include <string>
#include <vector>

#include "viz/frame.h"

namespace ambient::viz {

// Width in px of a UTF-8 string drawn at `size_px` (the renderer's font height) with DejaVu
// Sans: the font's advance widths for Latin-1 and Greek, 0.6 em-ish for anything else. No markup.
float textWidth(const std::string& utf8, float size_px);

// A piece of rich text: plain, raised (superscript) or lowered (subscript).
struct TextRun {
  std::string text;
  int shift = 0;                     // +1 superscript, -1 subscript
};

// Splits `text` into runs. "_x" / "^x" shift the following word (letters and digits, Greek
// too), "_{...}" / "^{...}" a braced group; "\_" and "\^" are literal. Unicode superscript and
// subscript digits/signs (², ⁻, ₀…) become shifted plain characters, since the font lacks most.
std::vector<TextRun> parseRichText(const std::string& text);

// Width in px of rich text at `size_px` (shifted runs are smaller).
float richTextWidth(const std::string& text, float size_px);

// Adds `text` (with markup) as Text items positioned in image px: `anchor` picks the point of
// the main line's box at `pos` ((0,0) top-left, (0.5,1) bottom centre); `vertical` rotates the
// whole label 90° counter-clockwise about `pos` (y-axis labels).
void addRichText(std::vector<Item>& items, const std::string& text, Vec2 pos, float size_px,
                 Color color, Vec2 anchor, bool vertical = false);

}  // namespace ambient::viz
