// FreeType face of the embedded font, wrapped for cairo (cairo-ft).
#include "vector/font_face.h"

#include <cairo-ft.h>
#include <ft2build.h>
#include FT_FREETYPE_H

#include <string>

#include "font/embedded_font.h"
#include "vector/vector_error.h"

namespace ambient::vector {
namespace {

FontFace load() {
  // one FreeType library and face for the process; the bytes live in the binary
  FT_Library library = nullptr;
  if (FT_Init_FreeType(&library) != 0) throw VectorError("FreeType failed to initialise");
  FT_Face ft = nullptr;
  const FT_Error err = FT_New_Memory_Face(library, font::embeddedFontData(), font::embeddedFontSize(), 0, &ft);
  if (err != 0) throw VectorError("FreeType cannot read the embedded font (error " + std::to_string(err) + ")");

  // FreeType's ascender/descender of a TrueType font are hhea's, which stb_truetype uses
  FontFace f;
  f.units_per_em = ft->units_per_EM;
  f.ascender = ft->ascender;
  f.descender = ft->descender;
  f.face = cairo_ft_font_face_create_for_ft_face(ft, 0);
  if (cairo_font_face_status(f.face) != CAIRO_STATUS_SUCCESS)
    throw VectorError(std::string("cairo cannot use the embedded font: ") +
                      cairo_status_to_string(cairo_font_face_status(f.face)));
  return f;
}

}  // namespace

const FontFace& embeddedFace() {
  static const FontFace face = load();
  return face;
}

}  // namespace ambient::vector
