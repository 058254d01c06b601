// Premultiplied and straight alpha (image/alpha.h): opaque pixels never change, a
// premultiplied pixel comes back to its straight colour within a level, and compositing the
// straight image over a colour equals the premultiplied blend the renderer does over it.
#include <gtest/gtest.h>

#include <cstdlib>

#include "image/alpha.h"

namespace {

using ambient::image::Image;

// every straight colour c and alpha a on a grid, premultiplied as the renderer stores it
struct Pair {
  Image straight, premultiplied;
};
Pair grid() {
  Pair p{Image(16, 16), Image(16, 16)};
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 16; ++x) {
      const int c = 17 * x, a = 17 * y;  // 0..255 both
      uint8_t* s = p.straight.pixel(x, y);
      uint8_t* m = p.premultiplied.pixel(x, y);
      s[0] = static_cast<uint8_t>(c), s[1] = static_cast<uint8_t>(255 - c), s[2] = 128, s[3] = static_cast<uint8_t>(a);
      for (int k = 0; k < 3; ++k) m[k] = static_cast<uint8_t>((s[k] * a + 127) / 255);
      m[3] = static_cast<uint8_t>(a);
    }
  return p;
}

TEST(ImageAlpha, OpaqueImagesAreUntouched) {
  Image im(8, 8);
  for (size_t i = 0; i < im.rgba.size(); ++i) im.rgba[i] = static_cast<uint8_t>(i % 4 == 3 ? 255 : i * 7);
  const Image before = im;
  ambient::image::unpremultiply(im);
  EXPECT_EQ(im.rgba, before.rgba);
  EXPECT_FALSE(ambient::image::hasTransparency(im));
}

TEST(ImageAlpha, UnpremultiplyRecoversTheStraightColour) {
  Pair p = grid();
  EXPECT_TRUE(ambient::image::hasTransparency(p.premultiplied));
  ambient::image::unpremultiply(p.premultiplied);
  for (int y = 1; y < 16; ++y)  // alpha 0 holds no colour
    for (int x = 0; x < 16; ++x) {
      const int a = 17 * y;
      for (int k = 0; k < 3; ++k) {
        // the premultiplied value was rounded to a level, which is 255/a levels of straight colour
        const int allowed = 1 + 255 / (2 * a);
        EXPECT_LE(std::abs(p.premultiplied.pixel(x, y)[k] - p.straight.pixel(x, y)[k]), allowed)
            << "x " << x << " y " << y;
      }
    }
}

// the renderer's blend over white: c' + 255 (1 - a); the straight image over white: the same
TEST(ImageAlpha, CompositeOverEqualsThePremultipliedBlend) {
  Pair p = grid();
  Image straight = p.premultiplied;
  ambient::image::unpremultiply(straight);
  const Image over = ambient::image::compositeOver(straight, 255, 255, 255);
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 16; ++x) {
      const uint8_t* m = p.premultiplied.pixel(x, y);
      const int a = m[3];
      for (int k = 0; k < 3; ++k) {
        const int blend = m[k] + (255 * (255 - a) + 127) / 255;
        EXPECT_LE(std::abs(over.pixel(x, y)[k] - blend), 1) << "x " << x << " y " << y;
      }
      EXPECT_EQ(over.pixel(x, y)[3], 255);
    }
}

}  // namespace
