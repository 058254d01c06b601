// BT.709 RGBA -> yuv420p in 16-bit fixed point, written so that g++ vectorizes both loops.
#include "output/yuv_convert.h"

#include <cstddef>

namespace ambient::output {
namespace {

// Y' = 16 + 219/255 (Kr R + Kg G + Kb B), Kr = 0.2126, Kb = 0.0722, scaled by 2^16
constexpr int kYr = 11966, kYg = 40255, kYb = 4064;
// Cb, Cr = 128 + 224/255 (B − Y)/(2(1 − Kb)), (R − Y)/(2(1 − Kr)), scaled by 2^16; each row sums to 0
constexpr int kUr = -6596, kUg = -22189, kUb = 28785;
constexpr int kVr = 28785, kVg = -26145, kVb = -2640;

}  // namespace

// an AVX2 clone where the CPU has it (chosen at load time), plain x86-64 otherwise; O3 for the
// vectorizer (the project builds with O2)
__attribute__((target_clones("avx2", "default"), optimize("O3")))
void rgbaToYuv420Bt709(const uint8_t* __restrict rgba, int width, int height, uint8_t* __restrict y,
                       int y_stride, uint8_t* __restrict u, int u_stride, uint8_t* __restrict v,
                       int v_stride) {
  // luma, one row at a time
  for (int j = 0; j < height; ++j) {
    const uint8_t* p = rgba + static_cast<size_t>(j) * width * 4;
    uint8_t* row = y + static_cast<size_t>(j) * y_stride;
    for (int i = 0; i < width; ++i) {
      const int r = p[4 * i], g = p[4 * i + 1], b = p[4 * i + 2];
      row[i] = static_cast<uint8_t>((kYr * r + kYg * g + kYb * b + (16 << 16) + (1 << 15)) >> 16);
    }
  }
  // chroma from the sum of each 2 x 2 block (hence the extra 2 bits of shift)
  for (int j = 0; j < height / 2; ++j) {
    const uint8_t* p0 = rgba + static_cast<size_t>(2 * j) * width * 4;
    const uint8_t* p1 = p0 + static_cast<size_t>(width) * 4;
    uint8_t* urow = u + static_cast<size_t>(j) * u_stride;
    uint8_t* vrow = v + static_cast<size_t>(j) * v_stride;
    for (int i = 0; i < width / 2; ++i) {
      const int r = p0[8 * i] + p0[8 * i + 4] + p1[8 * i] + p1[8 * i + 4];
      const int g = p0[8 * i + 1] + p0[8 * i + 5] + p1[8 * i + 1] + p1[8 * i + 5];
      const int b = p0[8 * i + 2] + p0[8 * i + 6] + p1[8 * i + 2] + p1[8 * i + 6];
      urow[i] = static_cast<uint8_t>((kUr * r + kUg * g + kUb * b + (128 << 18) + (1 << 17)) >> 18);
      vrow[i] = static_cast<uint8_t>((kVr * r + kVg * g + kVb * b + (128 << 18) + (1 << 17)) >> 18);
    }
  }
}

}  // namespace ambient::output
