// Premultiplied and straight alpha (alpha.h).
#include "image/alpha.h"

#include <cstddef>

namespace ambient::image {

void unpremultiply(Image& image) {
  uint8_t* p = image.rgba.data();
  const size_t n = image.rgba.size();
  for (size_t i = 0; i + 3 < n; i += 4) {
    const unsigned a = p[i + 3];
    if (a == 255) continue;  // opaque: the common case, untouched
    for (int c = 0; c < 3; ++c) {
      // rounded, and clamped: a blend can leave c' a level above a
      const unsigned v = a == 0 ? 0 : (p[i + c] * 255u + a / 2) / a;
      p[i + c] = static_cast<uint8_t>(v > 255 ? 255 : v);
    }
  }
}

Image compositeOver(const Image& straight, uint8_t r, uint8_t g, uint8_t b) {
  Image out(straight.width, straight.height);
  const uint8_t bg[3] = {r, g, b};
  const uint8_t* s = straight.rgba.data();
  uint8_t* d = out.rgba.data();
  for (size_t i = 0; i + 3 < straight.rgba.size(); i += 4) {
    const unsigned a = s[i + 3];
    // out = c a + bg (1 - a), rounded to the nearest level
    for (int c = 0; c < 3; ++c) d[i + c] = static_cast<uint8_t>((s[i + c] * a + bg[c] * (255u - a) + 127) / 255);
    d[i + 3] = 255;
  }
  return out;
}

bool hasTransparency(const Image& image) {
  for (size_t i = 3; i < image.rgba.size(); i += 4)
    if (image.rgba[i] != 255) return true;
  return false;
}

}  // namespace ambient::image
