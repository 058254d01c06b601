#pragma once
// Image comparison for golden tests and `ambient compare`: per-pixel tolerance, a failing
// fraction, summary numbers and a diff image.
#include <string>

#include "image/image.h"

namespace ambient::image {

struct CompareOptions {
  int max_abs = 2;               // a pixel fails if any channel differs by more than this (0..255)
  double max_fraction = 0.0005;  // the comparison fails if more than this fraction of pixels fail
};

// Every number is over all four channels (R, G, B, A). With different sizes, same_size and pass
// are false, failing_pixels counts every pixel of `expected`, fraction_failing is 1, max_diff is
// 255, mean_diff 255 and psnr 0.
struct CompareResult {
  bool same_size = false;
  bool pass = false;
  double fraction_failing = 0.0;  // failing_pixels / pixel count
  int max_diff = 0;               // largest channel difference, 0..255
  double mean_diff = 0.0;         // mean absolute channel difference, 0..255
  double psnr = 0.0;              // dB, 10 log10(255^2 / MSE); +infinity for identical images
  long failing_pixels = 0;
  int expected_width = 0, expected_height = 0;  // px
  int actual_width = 0, actual_height = 0;      // px
  int max_abs = 0;                              // the options used, for describe()
  double max_fraction = 0.0;
};

CompareResult compareImages(const Image& expected, const Image& actual,
                            const CompareOptions& options = {});

// An image of expected's size: failing pixels pure red over a dimmed (30 % grey) copy of
// `expected`; smaller differences in yellow, amplified 64x; pixels outside `actual` are red.
Image diffImage(const Image& expected, const Image& actual, int max_abs = 2);

// One line with every number, e.g. "FAIL: 12 of 129600 pixels (0.0093 %) differ by more than 2;
// max 40, mean 0.012, PSNR 61.3 dB".
std::string describe(const CompareResult& result);

}  // namespace ambient::image
