#pragma once
// Test helpers without GL: a frame whose one panel maps world units 1:1 onto pixels (y up from
// the bottom), and the box of the pixels a picture inked.
#include <algorithm>

#include "image/image.h"
#include "viz/frame.h"

namespace ambient::testing {

inline viz::Frame pixelFrame(int width, int height) {
  viz::Frame f;
  f.width = width;
  f.height = height;
  f.background = {1, 1, 1, 1};
  viz::Panel p;
  p.viewport = {0, 0, static_cast<float>(width), static_cast<float>(height)};
  p.world = {0, static_cast<double>(width), 0, static_cast<double>(height)};
  f.panels.push_back(p);
  return f;
}

// px, inclusive; x1 < 0 when nothing is inked
struct InkBox {
  int x0 = 1 << 20, y0 = 1 << 20, x1 = -1, y1 = -1;
};

// the pixels whose red channel is below max_red (on white, anything drawn in a dark colour)
inline InkBox inkBox(const image::Image& img, int max_red) {
  InkBox b;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x)
      if (img.pixel(x, y)[0] < max_red) {
        b.x0 = std::min(b.x0, x), b.y0 = std::min(b.y0, y);
        b.x1 = std::max(b.x1, x), b.y1 = std::max(b.y1, y);
      }
  return b;
}

}  // namespace ambient::testing
