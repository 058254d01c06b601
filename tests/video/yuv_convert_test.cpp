// The RGBA -> yuv420p converter against BT.709's definition (limited range):
// Y = 16 + 219 (0.2126 R + 0.7152 G + 0.0722 B), Cb = 128 + 224 (B − Y)/1.8556, Cr = 128 + 224 (R − Y)/1.5748.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "output/yuv_convert.h"

namespace {

struct Yuv {
  int y, u, v;
};

// the definition in floating point, components in [0, 1]
Yuv reference(double r, double g, double b) {
  const double yl = 0.2126 * r + 0.7152 * g + 0.0722 * b;
  return {int(std::lround(16 + 219 * yl)), int(std::lround(128 + 224 * (b - yl) / 1.8556)),
          int(std::lround(128 + 224 * (r - yl) / 1.5748))};
}

// a 4 x 2 image of one colour, converted
Yuv convertSolid(int r, int g, int b) {
  const int w = 4, h = 2;
  std::vector<uint8_t> rgba;
  for (int i = 0; i < w * h; ++i) rgba.insert(rgba.end(), {uint8_t(r), uint8_t(g), uint8_t(b), 255});
  std::vector<uint8_t> y(w * h), u(w * h / 4), v(w * h / 4);
  ambient::output::rgbaToYuv420Bt709(rgba.data(), w, h, y.data(), w, u.data(), w / 2, v.data(), w / 2);
  for (uint8_t x : y) EXPECT_EQ(x, y[0]);
  return {y[0], u[0], v[0]};
}

}  // namespace

TEST(YuvConvert, MatchesBt709LimitedRange) {
  // black, white, the primaries, and a few mixtures
  const int colours[][3] = {{0, 0, 0},   {255, 255, 255}, {255, 0, 0},  {0, 255, 0},
                            {0, 0, 255}, {128, 64, 200},  {30, 180, 60}, {250, 240, 230}};
  for (const auto& c : colours) {
    const Yuv got = convertSolid(c[0], c[1], c[2]);
    const Yuv want = reference(c[0] / 255.0, c[1] / 255.0, c[2] / 255.0);
    EXPECT_NEAR(got.y, want.y, 1) << c[0] << "," << c[1] << "," << c[2];
    EXPECT_NEAR(got.u, want.u, 1) << c[0] << "," << c[1] << "," << c[2];
    EXPECT_NEAR(got.v, want.v, 1) << c[0] << "," << c[1] << "," << c[2];
  }
  // the ends of the ranges exactly
  const Yuv white = convertSolid(255, 255, 255), black = convertSolid(0, 0, 0);
  EXPECT_EQ(white.y, 235);
  EXPECT_EQ(black.y, 16);
  EXPECT_EQ(white.u, 128);
  EXPECT_EQ(white.v, 128);
  EXPECT_EQ(convertSolid(255, 0, 0).v, 240);
  EXPECT_EQ(convertSolid(0, 0, 255).u, 240);
}

TEST(YuvConvert, ChromaIsTheMeanOfEach2x2Block) {
  // left block red, right block blue: each chroma sample sees only its own block
  const int w = 4, h = 2;
  std::vector<uint8_t> rgba;
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i) rgba.insert(rgba.end(), {uint8_t(i < 2 ? 255 : 0), 0, uint8_t(i < 2 ? 0 : 255), 255});
  std::vector<uint8_t> y(w * h), u(2), v(2);
  ambient::output::rgbaToYuv420Bt709(rgba.data(), w, h, y.data(), w, u.data(), 2, v.data(), 2);
  EXPECT_EQ(v[0], 240);
  EXPECT_EQ(u[1], 240);
  EXPECT_LT(u[0], 128);
  EXPECT_LT(v[1], 128);
}

TEST(YuvConvert, WideRandomImagesMatchTheDefinition) {
  // random pixels at widths that exercise the vectorized loops and their scalar tails; luma
  // per pixel and chroma per 2 x 2 block (the mean of its four colours) within 1 of BT.709
  std::mt19937 rng(7);
  for (const int w : {2, 6, 30, 70, 1920}) {
    const int h = 4;
    std::vector<uint8_t> rgba(static_cast<size_t>(w) * h * 4);
    for (uint8_t& c : rgba) c = static_cast<uint8_t>(rng());
    std::vector<uint8_t> y(w * h), u(w * h / 4), v(w * h / 4);
    ambient::output::rgbaToYuv420Bt709(rgba.data(), w, h, y.data(), w, u.data(), w / 2, v.data(), w / 2);
    auto at = [&](int i, int j, int c) { return rgba[(static_cast<size_t>(j) * w + i) * 4 + c] / 255.0; };
    for (int j = 0; j < h; ++j)
      for (int i = 0; i < w; ++i)
        ASSERT_NEAR(y[j * w + i], reference(at(i, j, 0), at(i, j, 1), at(i, j, 2)).y, 1) << w << ":" << i << "," << j;
    for (int j = 0; j < h / 2; ++j)
      for (int i = 0; i < w / 2; ++i) {
        double m[3];
        for (int c = 0; c < 3; ++c)
          m[c] = (at(2 * i, 2 * j, c) + at(2 * i + 1, 2 * j, c) + at(2 * i, 2 * j + 1, c) + at(2 * i + 1, 2 * j + 1, c)) / 4;
        const Yuv want = reference(m[0], m[1], m[2]);
        ASSERT_NEAR(u[j * (w / 2) + i], want.u, 1) << w << ":" << i << "," << j;
        ASSERT_NEAR(v[j * (w / 2) + i], want.v, 1) << w << ":" << i << "," << j;
      }
  }
}

TEST(YuvConvert, BandsOfRowsGiveTheSameBytesAsTheWholePicture) {
  // the video render converts each read back band while it is in cache; any even band size
  // (the last band shorter) must reproduce the whole-picture conversion byte for byte
  std::mt19937 rng(11);
  const int w = 38, h = 26;
  std::vector<uint8_t> rgba(static_cast<size_t>(w) * h * 4);
  for (uint8_t& c : rgba) c = static_cast<uint8_t>(rng());
  std::vector<uint8_t> whole(w * h * 3 / 2);
  const ambient::output::YuvPlanes all{whole.data(), whole.data() + w * h, whole.data() + w * h * 5 / 4,
                                       w, w / 2, w / 2};
  ambient::output::rgbaRowsToYuv420Bt709(rgba.data(), w, 0, h, all);
  std::vector<uint8_t> reference_whole(whole.size());
  ambient::output::rgbaToYuv420Bt709(rgba.data(), w, h, reference_whole.data(), w,
                                     reference_whole.data() + w * h, w / 2,
                                     reference_whole.data() + w * h * 5 / 4, w / 2);
  EXPECT_EQ(whole, reference_whole);
  for (const int band : {2, 6, 8, 24}) {
    std::vector<uint8_t> banded(whole.size(), 0);
    const ambient::output::YuvPlanes p{banded.data(), banded.data() + w * h,
                                       banded.data() + w * h * 5 / 4, w, w / 2, w / 2};
    for (int y0 = 0; y0 < h; y0 += band) {
      const int rows = std::min(band, h - y0);
      ambient::output::rgbaRowsToYuv420Bt709(rgba.data() + static_cast<size_t>(y0) * w * 4, w, y0, rows, p);
    }
    EXPECT_EQ(banded, whole) << "bands of " << band << " rows";
  }
}
