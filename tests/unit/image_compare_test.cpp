// Image comparison: tolerance per channel, failing fraction, size mismatch, diff image, numbers.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "image/compare.h"

using namespace ambient::image;

namespace {

Image solid(int w, int h, uint8_t r, uint8_t g, uint8_t b) {
  Image im(w, h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      uint8_t* p = im.pixel(x, y);
      p[0] = r, p[1] = g, p[2] = b, p[3] = 255;
    }
  }
  return im;
}

}  // namespace

TEST(ImageCompare, IdenticalImagesPass) {
  const Image a = solid(40, 30, 10, 200, 90);
  const CompareResult r = compareImages(a, a, {});
  EXPECT_TRUE(r.same_size);
  EXPECT_TRUE(r.pass);
  EXPECT_EQ(r.failing_pixels, 0);
  EXPECT_EQ(r.max_diff, 0);
  EXPECT_EQ(r.mean_diff, 0.0);
  EXPECT_TRUE(std::isinf(r.psnr));
}

TEST(ImageCompare, OnePixelOffByThreeFailsByTwoPasses) {
  const Image a = solid(40, 30, 100, 100, 100);
  const CompareOptions strict{2, 0.0};

  Image b = a;
  b.pixel(7, 5)[1] = 103;  // green channel only, +3
  CompareResult r = compareImages(a, b, strict);
  EXPECT_FALSE(r.pass);
  EXPECT_EQ(r.failing_pixels, 1);
  EXPECT_EQ(r.max_diff, 3);
  EXPECT_DOUBLE_EQ(r.fraction_failing, 1.0 / (40 * 30));

  b.pixel(7, 5)[1] = 98;  // -2: within max_abs
  r = compareImages(a, b, strict);
  EXPECT_TRUE(r.pass);
  EXPECT_EQ(r.failing_pixels, 0);
  EXPECT_EQ(r.max_diff, 2);

  // the alpha channel counts too
  b = a;
  b.pixel(0, 0)[3] = 200;
  EXPECT_FALSE(compareImages(a, b, strict).pass);
}

TEST(ImageCompare, FailingFractionThreshold) {
  // 100x100 = 10000 px; default max_fraction 0.05 % allows 5 failing pixels, not 6
  const Image a = solid(100, 100, 0, 0, 0);
  Image b = a;
  for (int i = 0; i < 5; ++i) b.pixel(i, 0)[0] = 50;
  EXPECT_TRUE(compareImages(a, b).pass);
  b.pixel(5, 0)[0] = 50;
  const CompareResult r = compareImages(a, b);
  EXPECT_FALSE(r.pass);
  EXPECT_EQ(r.failing_pixels, 6);
}

TEST(ImageCompare, SizeMismatchFails) {
  const CompareResult r = compareImages(solid(10, 10, 0, 0, 0), solid(10, 11, 0, 0, 0));
  EXPECT_FALSE(r.same_size);
  EXPECT_FALSE(r.pass);
  EXPECT_EQ(r.fraction_failing, 1.0);
  const std::string line = describe(r);
  EXPECT_NE(line.find("10x10"), std::string::npos) << line;
  EXPECT_NE(line.find("10x11"), std::string::npos) << line;
}

TEST(ImageCompare, DiffImageMarksFailingPixelRed) {
  const Image a = solid(16, 8, 200, 200, 200);
  Image b = a;
  b.pixel(3, 4)[2] = 0;     // fails
  b.pixel(10, 2)[0] = 201;  // differs within tolerance
  const Image d = diffImage(a, b, 2);
  ASSERT_EQ(d.width, 16);
  ASSERT_EQ(d.height, 8);

  // failing pixel pure red, unchanged pixels dimmed grey (30 % of 200), small difference brighter
  const uint8_t* red = d.pixel(3, 4);
  EXPECT_EQ(red[0], 255);
  EXPECT_EQ(red[1], 0);
  EXPECT_EQ(red[2], 0);
  const uint8_t* same = d.pixel(0, 0);
  EXPECT_EQ(same[0], same[1]);
  EXPECT_EQ(same[1], same[2]);
  EXPECT_NEAR(same[0], 60, 1);
  const uint8_t* small = d.pixel(10, 2);
  EXPECT_GT(small[0], same[0]);
  EXPECT_NE(small[0], 255);  // not marked as failing
  int reds = 0;
  for (int y = 0; y < d.height; ++y) {
    for (int x = 0; x < d.width; ++x) reds += d.pixel(x, y)[0] == 255 && d.pixel(x, y)[1] == 0;
  }
  EXPECT_EQ(reds, 1);
}

TEST(ImageCompare, PsnrAndMeanMatchHandComputation) {
  // every R channel off by 10: per-channel MSE = 100/4 = 25, mean |d| = 10/4 = 2.5
  const Image a = solid(20, 20, 50, 60, 70);
  const Image b = solid(20, 20, 60, 60, 70);
  const CompareResult r = compareImages(a, b, {});
  EXPECT_DOUBLE_EQ(r.mean_diff, 2.5);
  EXPECT_NEAR(r.psnr, 10.0 * std::log10(255.0 * 255.0 / 25.0), 1e-9);
  EXPECT_EQ(r.max_diff, 10);
  EXPECT_EQ(r.failing_pixels, 400);

  // a larger error gives a lower psnr
  const CompareResult worse = compareImages(a, solid(20, 20, 90, 60, 70), {});
  EXPECT_LT(worse.psnr, r.psnr);
  EXPECT_GT(worse.mean_diff, r.mean_diff);

  // describe carries the numbers
  const std::string line = describe(r);
  EXPECT_NE(line.find("FAIL"), std::string::npos) << line;
  EXPECT_NE(line.find("400"), std::string::npos) << line;
  EXPECT_NE(line.find("2.5"), std::string::npos) << line;
}
