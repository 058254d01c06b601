// Per-pixel image comparison, its one-line description and the diff image.
#include "image/compare.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>

namespace ambient::image {
namespace {

// largest channel difference of one pixel
int pixelDiff(const uint8_t* a, const uint8_t* b) {
  int d = 0;
  for (int c = 0; c < 4; ++c) d = std::max(d, std::abs(int(a[c]) - int(b[c])));
  return d;
}

}  // namespace

CompareResult compareImages(const Image& expected, const Image& actual,
                            const CompareOptions& options) {
  CompareResult r;
  r.expected_width = expected.width;
  r.expected_height = expected.height;
  r.actual_width = actual.width;
  r.actual_height = actual.height;
  r.max_abs = options.max_abs;
  r.max_fraction = options.max_fraction;
  r.same_size = expected.width == actual.width && expected.height == actual.height;

  // different sizes: the worst numbers, so nothing downstream mistakes it for a pass
  const long pixels = static_cast<long>(expected.width) * expected.height;
  if (!r.same_size) {
    r.failing_pixels = pixels;
    r.fraction_failing = 1.0;
    r.max_diff = 255;
    r.mean_diff = 255.0;
    return r;
  }

  // accumulate per channel; integer sums stay exact for any realistic size
  unsigned long long sum_abs = 0, sum_sq = 0;
  const size_t n = expected.rgba.size();
  for (size_t i = 0; i < n; i += 4) {
    const int d = pixelDiff(&expected.rgba[i], &actual.rgba[i]);
    r.max_diff = std::max(r.max_diff, d);
    if (d > options.max_abs) ++r.failing_pixels;
    for (size_t c = 0; c < 4; ++c) {
      const int e = int(expected.rgba[i + c]) - int(actual.rgba[i + c]);
      sum_abs += static_cast<unsigned long long>(std::abs(e));
      sum_sq += static_cast<unsigned long long>(e * e);
    }
  }

  // summary numbers; an empty pair of images compares equal
  const double values = static_cast<double>(n);
  r.fraction_failing = pixels > 0 ? double(r.failing_pixels) / double(pixels) : 0.0;
  r.mean_diff = n > 0 ? double(sum_abs) / values : 0.0;
  const double mse = n > 0 ? double(sum_sq) / values : 0.0;
  r.psnr =
      mse > 0.0 ? 10.0 * std::log10(255.0 * 255.0 / mse) : std::numeric_limits<double>::infinity();
  r.pass = r.fraction_failing <= options.max_fraction;
  return r;
}

Image diffImage(const Image& expected, const Image& actual, int max_abs) {
  Image out(expected.width, expected.height);
  for (int y = 0; y < expected.height; ++y) {
    for (int x = 0; x < expected.width; ++x) {
      const uint8_t* e = expected.pixel(x, y);
      uint8_t* o = out.pixel(x, y);

      // background: the expected image, grey and dimmed to 30 %
      const double luma = 0.2126 * e[0] + 0.7152 * e[1] + 0.0722 * e[2];
      const int grey = static_cast<int>(std::lround(0.3 * luma));
      const bool inside = x < actual.width && y < actual.height;
      const int d = inside ? pixelDiff(e, actual.pixel(x, y)) : 255;

      // failing pixels red, small differences yellow and amplified, the rest grey
      if (d > max_abs) {
        o[0] = 255, o[1] = 0, o[2] = 0;
      } else {
        const int v = std::min(255, grey + d * 64);
        o[0] = static_cast<uint8_t>(v), o[1] = static_cast<uint8_t>(v);
        o[2] = static_cast<uint8_t>(grey);
      }
      o[3] = 255;
    }
  }
  return out;
}

std::string describe(const CompareResult& r) {
  char line[512];
  if (!r.same_size) {
    std::snprintf(line, sizeof line, "FAIL: size differs: expected %dx%d, actual %dx%d",
                  r.expected_width, r.expected_height, r.actual_width, r.actual_height);
    return line;
  }
  const long pixels = static_cast<long>(r.expected_width) * r.expected_height;
  std::snprintf(line, sizeof line,
                "%s: %ld of %ld pixels (%.4f %%, limit %.4f %%) differ by more than %d; "
                "max %d, mean %.4f, PSNR %.2f dB (%dx%d)",
                r.pass ? "PASS" : "FAIL", r.failing_pixels, pixels, 100.0 * r.fraction_failing,
                100.0 * r.max_fraction, r.max_abs, r.max_diff, r.mean_diff, r.psnr,
                r.expected_width, r.expected_height);
  return line;
}

}  // namespace ambient::image
