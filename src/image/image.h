#pragma once
// An RGBA8 image with a top-left origin: the one pixel format that crosses layers.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace ambient::image {

struct Image {
  int width = 0;                // px
  int height = 0;               // px
  std::vector<uint8_t> rgba;    // width*height*4 bytes, row 0 is the top row, straight alpha

  Image() = default;
  Image(int w, int h) : width(w), height(h), rgba(static_cast<size_t>(w) * h * 4, 0) {}

  uint8_t* pixel(int x, int y) { return rgba.data() + (static_cast<size_t>(y) * width + x) * 4; }
  const uint8_t* pixel(int x, int y) const {
    return rgba.data() + (static_cast<size_t>(y) * width + x) * 4;
  }
  bool empty() const { return width == 0 || height == 0; }
};

}  // namespace ambient::image
