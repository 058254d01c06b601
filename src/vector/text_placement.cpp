// Text boxes as the PNG path (Dear ImGui 1.86 with stb_truetype) lays them out.
#include "vector/text_placement.h"

#include <cairo.h>

#include <algorithm>
#include <cmath>

#include "font/embedded_font.h"
#include "vector/font_face.h"

namespace ambient::vector {
namespace {

std::vector<std::string> splitLines(const std::string& text) {
  std::vector<std::string> lines(1);
  for (char c : text) {
    if (c == '\n') lines.emplace_back();
    else lines.back() += c;
  }
  return lines;
}

// px from the top of a line to its baseline: ImGui floors ascent * scale + 1 at the loaded
// size and scales the glyphs from there to size_px
double baselineBelowTop(float size_px, const FontFace& face) {
  const double loaded = font::loadedSizeFor(size_px);
  const double per_unit = loaded / (face.ascender - face.descender);
  return std::floor(face.ascender * per_unit + 1) * size_px / loaded;
}

// unhinted outlines and advances: the font's, scaled linearly (as stb_truetype's)
cairo_font_options_t* unhintedOptions() {
  cairo_font_options_t* options = cairo_font_options_create();
  cairo_font_options_set_hint_style(options, CAIRO_HINT_STYLE_NONE);
  cairo_font_options_set_hint_metrics(options, CAIRO_HINT_METRICS_OFF);
  return options;
}

cairo_scaled_font_t* unhintedFont(float em_px, const FontFace& face) {
  cairo_matrix_t font_matrix, identity;
  cairo_matrix_init_scale(&font_matrix, em_px, em_px);
  cairo_matrix_init_identity(&identity);
  cairo_font_options_t* options = unhintedOptions();
  cairo_scaled_font_t* font = cairo_scaled_font_create(face.face, &font_matrix, &identity, options);
  cairo_font_options_destroy(options);
  return font;
}

size_t codePoints(const std::string& utf8) {
  return static_cast<size_t>(std::count_if(utf8.begin(), utf8.end(),
                                           [](char c) { return (static_cast<unsigned char>(c) & 0xC0) != 0x80; }));
}

}  // namespace

float emForLineHeight(float size_px, const FontFace& face) {
  return static_cast<float>(size_px * face.units_per_em / double(face.ascender - face.descender));
}

void setUnhintedFont(cairo_t* cr, float em_px, const FontFace& face) {
  cairo_set_font_face(cr, face.face);
  cairo_set_font_size(cr, em_px);
  cairo_font_options_t* options = unhintedOptions();
  cairo_set_font_options(cr, options);
  cairo_font_options_destroy(options);
}

double advanceWidth(const std::string& line, float em_px, const FontFace& face) {
  cairo_scaled_font_t* font = unhintedFont(em_px, face);
  cairo_text_extents_t ext{};
  cairo_scaled_font_text_extents(font, line.c_str(), &ext);
  cairo_scaled_font_destroy(font);
  return ext.x_advance;
}

std::vector<float> characterStarts(const std::string& line, float em_px, const FontFace& face) {
  // cairo's own text-to-glyph mapping (what cairo_show_text draws): one glyph a code point
  cairo_scaled_font_t* font = unhintedFont(em_px, face);
  cairo_glyph_t* glyphs = nullptr;
  int count = 0;
  const cairo_status_t status = cairo_scaled_font_text_to_glyphs(
      font, 0, 0, line.c_str(), static_cast<int>(line.size()), &glyphs, &count, nullptr, nullptr, nullptr);
  std::vector<float> starts;
  if (status == CAIRO_STATUS_SUCCESS && static_cast<size_t>(count) == codePoints(line))
    for (int i = 0; i < count; ++i) starts.push_back(static_cast<float>(glyphs[i].x));
  cairo_glyph_free(glyphs);
  cairo_scaled_font_destroy(font);
  return starts;
}

TextPlacement placeText(const viz::Text& text, viz::Vec2 pos_px, const FontFace& face) {
  TextPlacement p;
  p.color = text.color;
  p.vertical = text.vertical;
  p.pivot = pos_px;
  if (text.text.empty() || text.size_px <= 0) return p;
  p.em_px = emForLineHeight(text.size_px, face);

  // the box: widest line by size_px a line, anchored at pos, top-left floored
  const std::vector<std::string> lines = splitLines(text.text);
  double width = 0;
  for (const std::string& l : lines) width = std::max(width, advanceWidth(l, p.em_px, face));
  const double height = text.size_px * lines.size();
  const double left = std::floor(pos_px.x - text.anchor.x * width);
  const double top = std::floor(pos_px.y - text.anchor.y * height);

  const double baseline = baselineBelowTop(text.size_px, face);
  for (size_t i = 0; i < lines.size(); ++i)
    p.lines.push_back({lines[i],
                       {static_cast<float>(left), static_cast<float>(top + i * text.size_px + baseline)},
                       characterStarts(lines[i], p.em_px, face)});
  return p;
}

}  // namespace ambient::vector
