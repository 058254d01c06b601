#pragma once
// PNG files: writing (atomically, deterministic bytes) and reading (any PNG -> RGBA8).
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "image/image.h"
#include "image/image_error.h"

namespace ambient::image {

enum class PngLevel {
  Fast,   // zlib level 1, no filtering: ~4x faster than Small for ~10 % more bytes (sequences)
  Small,  // zlib level 9 with libpng's adaptive filter choice (stills)
};

// Writes `image` to `path` as 8-bit RGB when every alpha is 255, else RGBA. The file holds no
// timestamp or other varying chunk, so the same image and level always give the same bytes.
// Writes to a hidden temporary file beside `path` and renames it on success; on any error the
// temporary file is removed and ImageError (naming the path) is thrown. An existing file at
// `path` is replaced. Throws ImageError for an empty image.
void writePng(const Image& image, const std::string& path, PngLevel level = PngLevel::Fast);

// The same bytes writePng would write, in memory (a server's response). Throws ImageError.
std::vector<uint8_t> encodePng(const Image& image, PngLevel level = PngLevel::Fast);

// Reads a PNG of any colour type and bit depth, converted to 8-bit straight-alpha RGBA.
// Throws ImageError naming the path if the file is missing, not a valid PNG, or wider or
// taller than kMaxPngSide (the header alone would decide a huge allocation).
Image readPng(const std::string& path);

// The same from bytes in memory; `name` is what errors call it (readPng passes the path).
Image decodePng(const uint8_t* data, size_t size, const std::string& name);

// the largest width or height readPng accepts, px (renders are at most 8192)
constexpr unsigned kMaxPngSide = 16384;

}  // namespace ambient::image
