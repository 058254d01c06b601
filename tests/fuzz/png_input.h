#pragma once
// The PNG fuzz target's body, shared with the regression test: decode the bytes as `ambient
// compare` reads a file, then compare the image with itself; then the same bytes with every
// chunk's CRC made right, so that mutations get past libpng's CRC check into the chunk parsers
// (libpng is not instrumented: the fuzzer cannot learn its way there). Only ImageError may
// come out.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "image/compare.h"
#include "image/png.h"

namespace ambient::fuzz {

// CRC-32 as PNG uses it (over a chunk's type and data)
inline uint32_t pngCrc(const uint8_t* p, size_t n) {
  uint32_t c = 0xffffffffu;
  for (size_t i = 0; i < n; ++i) {
    c ^= p[i];
    for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xedb88320u & (0u - (c & 1u)));
  }
  return c ^ 0xffffffffu;
}

// a copy with the CRC of every whole chunk after the 8-byte signature rewritten
inline std::vector<uint8_t> withChunkCrcsFixed(const uint8_t* data, size_t size) {
  std::vector<uint8_t> b(data, data + size);
  size_t at = 8;
  while (at + 12 <= b.size()) {
    const size_t len = (size_t(b[at]) << 24) | (size_t(b[at + 1]) << 16) | (size_t(b[at + 2]) << 8) | b[at + 3];
    if (len > b.size() - at - 12) break;
    const uint32_t crc = pngCrc(&b[at + 4], len + 4);
    for (int k = 0; k < 4; ++k) b[at + 8 + len + k] = uint8_t(crc >> (24 - 8 * k));
    at += 12 + len;
  }
  return b;
}

inline void decodeOne(const uint8_t* data, size_t size) {
  try {
    const image::Image im = image::decodePng(data, size, "fuzz.png");
    (void)image::compareImages(im, im, image::CompareOptions{});
  } catch (const image::ImageError&) {
  }
}

inline void decodePngInput(const uint8_t* data, size_t size) {
  decodeOne(data, size);
  const std::vector<uint8_t> fixed = withChunkCrcsFixed(data, size);
  decodeOne(fixed.data(), fixed.size());
}

}  // namespace ambient::fuzz
