#pragma once
// The PNG fuzz target's body, shared with the regression test: decode the bytes as `ambient
// compare` reads a file, then compare the image with itself. Only ImageError may come out.
#include <cstddef>
#include <cstdint>

#include "image/compare.h"
#include "image/png.h"

namespace ambient::fuzz {

inline void decodePngInput(const uint8_t* data, size_t size) {
  try {
    const image::Image im = image::decodePng(data, size, "fuzz.png");
    (void)image::compareImages(im, im, image::CompareOptions{});
  } catch (const image::ImageError&) {
  }
}

}  // namespace ambient::fuzz
