// <text> elements and the embedded font for the SVG writer.
#include "vector/svg_text.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "font/embedded_font.h"
#include "image/base64.h"

namespace ambient::vector {
namespace {

// a number with at most 3 decimals, no trailing zeros
std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", v);
  std::string s(buf);
  while (s.back() == '0') s.pop_back();
  if (s.back() == '.') s.pop_back();
  return s == "-0" ? "0" : s;
}

std::string rgb(const viz::Color& c) {
  auto byte = [](float v) { return static_cast<int>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255)); };
  char buf[8];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", byte(c.r), byte(c.g), byte(c.b));
  return buf;
}

std::string textElement(const TextPlacement& t, const TextLine& line) {
  // every character at its place in the PNG, whatever the viewer's own advances and hinting
  std::string xs = num(line.origin.x);
  if (!line.char_x.empty()) {
    xs.clear();
    for (float dx : line.char_x) xs += (xs.empty() ? "" : " ") + num(line.origin.x + dx);
  }
  std::string e = "<text x=\"" + xs + "\" y=\"" + num(line.origin.y) +
                  "\" font-size=\"" + num(t.em_px) + "\" fill=\"" + rgb(t.color) + "\"";
  if (t.color.a < 1) e += " fill-opacity=\"" + num(std::clamp(t.color.a, 0.0f, 1.0f)) + "\"";
  if (t.vertical) e += " transform=\"rotate(-90 " + num(t.pivot.x) + " " + num(t.pivot.y) + ")\"";
  return e + ">" + xmlEscape(line.text) + "</text>\n";
}

}  // namespace

std::string xmlEscape(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string svgTextBlock(const std::vector<TextPlacement>& texts, double scale) {
  // the font once; kerning off and spaces kept, as the PNG lays text out
  std::string out = "<style>@font-face{font-family:\"DejaVu Sans\";src:url(data:font/ttf;base64,";
  out += image::base64(font::embeddedFontData(), static_cast<size_t>(font::embeddedFontSize()));
  out += ") format(\"truetype\");}</style>\n";
  char factor[32];
  std::snprintf(factor, sizeof factor, "%.9g", scale);
  out += "<g transform=\"scale(" + std::string(factor) + ")\" font-family=\"DejaVu Sans, sans-serif\" "
         "style=\"font-kerning:none\" xml:space=\"preserve\">\n";
  for (const TextPlacement& t : texts)
    for (const TextLine& line : t.lines) out += textElement(t, line);
  return out + "</g>\n";
}

}  // namespace ambient::vector
