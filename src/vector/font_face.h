#pragma once
// The embedded DejaVu Sans as a cairo font face (through FreeType), with the vertical metrics
// that decide where the PNG path (Dear ImGui with stb_truetype) puts a line of text.
#include <cairo.h>

namespace ambient::vector {

struct FontFace {
  cairo_font_face_t* face = nullptr;  // owned by the process (see embeddedFace)
  int units_per_em = 2048;             // font units
  int ascender = 0, descender = 0;     // font units, from the hhea table (descender < 0)
};

// Loaded once per process and never freed (cairo may keep it in its caches). Throws
// VectorError if FreeType cannot read the embedded font.
const FontFace& embeddedFace();

}  // namespace ambient::vector
