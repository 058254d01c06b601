// PNG write (libpng's low-level API, for control over compression) and read (the simplified
// API, which converts every colour type to RGBA8).
#include "image/png.h"

#include <png.h>

#include <cerrno>
#include <cmath>
#include <csetjmp>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "image/atomic_file.h"

namespace ambient::image {
namespace {

constexpr size_t kMessageSize = 256;

// libpng reports errors by longjmp; keep the message, then jump back to writeRows
void onPngError(png_structp png, png_const_charp message) {
  auto* buffer = static_cast<char*>(png_get_error_ptr(png));
  std::snprintf(buffer, kMessageSize, "%s", message);
  png_longjmp(png, 1);
}

void onPngWarning(png_structp, png_const_charp) {}

bool everyAlphaOpaque(const Image& image) {
  const size_t n = image.rgba.size();
  for (size_t i = 3; i < n; i += 4) {
    if (image.rgba[i] != 255) return false;
  }
  return true;
}

// the setjmp frame: only trivially destructible locals here, because longjmp skips destructors.
// returns false with `message` filled on failure.
bool writeRows(std::FILE* file, const Image& image, png_bytep* rows, PngLevel level, bool opaque,
               char* message) {
  png_structp png =
      png_create_write_struct(PNG_LIBPNG_VER_STRING, message, onPngError, onPngWarning);
  if (png == nullptr) {
    std::snprintf(message, kMessageSize, "out of memory");
    return false;
  }
  png_infop info = png_create_info_struct(png);
  if (info == nullptr || setjmp(png_jmpbuf(png)) != 0) {
    if (info == nullptr) std::snprintf(message, kMessageSize, "out of memory");
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_init_io(png, file);

  // compression: level 1 without filters is where the time goes (the filter search), see design
  if (level == PngLevel::Fast) {
    png_set_compression_level(png, 1);
    png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_NONE);
  } else {
    png_set_compression_level(png, 9);
    png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_ALL_FILTERS);
  }

  // an opaque image is stored as RGB: the filler call strips the 4th byte of each input pixel
  const int colour = opaque ? PNG_COLOR_TYPE_RGB : PNG_COLOR_TYPE_RGBA;
  png_set_IHDR(png, info, static_cast<png_uint_32>(image.width),
               static_cast<png_uint_32>(image.height), 8, colour, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_BASE, PNG_FILTER_TYPE_BASE);
  png_write_info(png, info);
  if (opaque) png_set_filler(png, 0, PNG_FILLER_AFTER);
  png_write_image(png, rows);
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
}

}  // namespace

void writePng(const Image& image, const std::string& path, PngLevel level) {
  if (image.empty() || image.rgba.size() != static_cast<size_t>(image.width) * image.height * 4) {
    throw ImageError("cannot write '" + path + "': empty or inconsistent image");
  }

  // row pointers into the image (libpng wants non-const pointers but only reads them)
  std::vector<png_bytep> rows(static_cast<size_t>(image.height));
  for (int y = 0; y < image.height; ++y) {
    rows[static_cast<size_t>(y)] = const_cast<png_bytep>(image.pixel(0, y));
  }

  // encode into the temporary file; the destructor of `temp` removes it on every error path
  TempFile temp(path);
  std::FILE* file = std::fopen(temp.path().c_str(), "wb");
  if (file == nullptr) {
    throw ImageError("cannot write '" + path + "': " + std::strerror(errno));
  }
  char message[kMessageSize] = "";
  const bool ok = writeRows(file, image, rows.data(), level, everyAlphaOpaque(image), message);
  // libpng says only "Write Error"; the stream's errno says why (a full disk)
  const std::string why = std::ferror(file) ? std::string(": ") + std::strerror(errno) : "";
  const bool closed = std::fclose(file) == 0;
  if (!ok) throw ImageError("cannot write '" + path + "': " + message + why);
  if (!closed) throw ImageError("cannot write '" + path + "': " + std::strerror(errno));

  temp.commit();  // throws ImageError naming both paths
}

std::vector<uint8_t> encodePng(const Image& image, PngLevel level) {
  if (image.empty() || image.rgba.size() != static_cast<size_t>(image.width) * image.height * 4)
    throw ImageError("cannot encode an empty or inconsistent image as PNG");
  std::vector<png_bytep> rows(static_cast<size_t>(image.height));
  for (int y = 0; y < image.height; ++y) rows[static_cast<size_t>(y)] = const_cast<png_bytep>(image.pixel(0, y));
  // a memory stream as the FILE libpng writes to
  char* buffer = nullptr;
  size_t size = 0;
  std::FILE* file = open_memstream(&buffer, &size);
  if (file == nullptr) throw ImageError("cannot encode PNG: out of memory");
  char message[kMessageSize] = "";
  const bool ok = writeRows(file, image, rows.data(), level, everyAlphaOpaque(image), message);
  std::fclose(file);
  std::vector<uint8_t> bytes(buffer, buffer + (ok ? size : 0));
  std::free(buffer);
  if (!ok) throw ImageError(std::string("cannot encode PNG: ") + message);
  return bytes;
}

Image decodePng(const uint8_t* data, size_t size, const std::string& name) {
  // the simplified API does the colour-type, bit-depth and palette conversions for us
  png_image info;
  std::memset(&info, 0, sizeof info);
  info.version = PNG_IMAGE_VERSION;
  const auto fail = [&](const std::string& why) {
    png_image_free(&info);
    throw ImageError("cannot read PNG '" + name + "': " + why);
  };
  if (png_image_begin_read_from_memory(&info, data, size) == 0) fail(info.message);
  // the header alone decides the allocation: refuse a size no picture of ours has
  if (info.width > kMaxPngSide || info.height > kMaxPngSide)
    fail(std::to_string(info.width) + "x" + std::to_string(info.height) +
         " px is larger than the " + std::to_string(kMaxPngSide) + " px per side ambient reads");
  // Deflate expands at most 1032:1, and a row holds at least 1 + ⌈width/8⌉ filtered bytes
  // (1 bit per pixel), so a header promising more than the data can hold is refused here,
  // before a large allocation is zero-filled for rows that never come (found by fuzz_png).
  const double least_raw = static_cast<double>(info.height) * (1.0 + std::ceil(info.width / 8.0));
  if (least_raw > 1032.0 * static_cast<double>(size) + 1024.0)
    fail(std::to_string(info.width) + "x" + std::to_string(info.height) + " px cannot be held in " +
         std::to_string(size) + " bytes of PNG");
  info.format = PNG_FORMAT_RGBA;
  Image image(static_cast<int>(info.width), static_cast<int>(info.height));
  if (png_image_finish_read(&info, nullptr, image.rgba.data(), 0, nullptr) == 0) fail(info.message);
  return image;
}

Image readPng(const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) throw ImageError("cannot read PNG '" + path + "': " + std::strerror(errno));
  std::vector<uint8_t> bytes;
  uint8_t chunk[1 << 16];
  for (size_t n; (n = std::fread(chunk, 1, sizeof chunk, f)) > 0;)
    bytes.insert(bytes.end(), chunk, chunk + n);
  const bool failed = std::ferror(f) != 0;
  std::fclose(f);
  if (failed) throw ImageError("cannot read PNG '" + path + "': read error");
  return decodePng(bytes.data(), bytes.size(), path);
}

}  // namespace ambient::image
