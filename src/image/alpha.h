#pragma once
// Alpha of rendered frames. The renderer blends premultiplied (GL_ONE, GL_ONE_MINUS_SRC_ALPHA),
// so a frame drawn over a transparent background holds premultiplied colour; files and encoders
// take straight alpha. Opaque pixels (alpha 255) are the same either way and stay untouched.
#include "image/image.h"

namespace ambient::image {

// premultiplied -> straight alpha, in place: c = round(255 c' / a) for 0 < a < 255; a = 0 gives
// black. Exact for opaque pixels, so an opaque frame is unchanged byte for byte.
void unpremultiply(Image& image);

// a straight-alpha image composited over an opaque colour (r, g, b in 0..255): the picture a
// slide shows of a transparent frame; every pixel of the result has alpha 255
Image compositeOver(const Image& straight, uint8_t r, uint8_t g, uint8_t b);

// whether any pixel has alpha below 255
bool hasTransparency(const Image& image);

}  // namespace ambient::image
