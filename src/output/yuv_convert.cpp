// BT.709 RGBA -> yuv420p in 16-bit fixed point, written so that g++ vectorizes both loops.
#include "output/yuv_convert.h"

#include <cstddef>
#include <cstring>

namespace ambient::output {
namespace {

// Y' = 16 + 219/255 (Kr R + Kg G + Kb B), Kr = 0.2126, Kb = 0.0722, scaled by 2^16
constexpr int kYr = 11966, kYg = 40255, kYb = 4064;
// Cb, Cr = 128 + 224/255 (B − Y)/(2(1 − Kb)), (R − Y)/(2(1 − Kr)), scaled by 2^16; each row sums to 0
constexpr int kUr = -6596, kUg = -22189, kUb = 28785;
constexpr int kVr = 28785, kVg = -26145, kVb = -2640;

// a pixel's four bytes as one little-endian word (R in the low byte): 32-bit lanes vectorize
// far better than stride-4 byte loads
[[gnu::always_inline]] inline uint32_t pixel(const uint8_t* p) {
  uint32_t w;
  std::memcpy(&w, p, 4);
  return w;
}

// one row of luma; inlined into each clone of the converter below
[[gnu::always_inline]] inline void lumaRow(const uint8_t* __restrict p, int width,
                                           uint8_t* __restrict row) {
  for (int i = 0; i < width; ++i) {
    const uint32_t w = pixel(p + 4 * i);
    const int r = w & 0xff, g = (w >> 8) & 0xff, b = (w >> 16) & 0xff;
    row[i] = static_cast<uint8_t>((kYr * r + kYg * g + kYb * b + (16 << 16) + (1 << 15)) >> 16);
  }
}

// one row of each chroma plane from the sum of each 2 x 2 block (hence 2 more bits of shift)
[[gnu::always_inline]] inline void chromaRow(const uint8_t* __restrict p0, const uint8_t* __restrict p1,
                                             int width, uint8_t* __restrict urow,
                                             uint8_t* __restrict vrow) {
  for (int i = 0; i < width / 2; ++i) {
    const uint32_t a = pixel(p0 + 8 * i), b = pixel(p0 + 8 * i + 4);
    const uint32_t c = pixel(p1 + 8 * i), d = pixel(p1 + 8 * i + 4);
    // R and B sum in separate 16-bit halves of one word (4 x 255 fits), G alone
    const uint32_t rb = (a & 0xff00ff) + (b & 0xff00ff) + (c & 0xff00ff) + (d & 0xff00ff);
    const uint32_t g4 = ((a >> 8) & 0xff) + ((b >> 8) & 0xff) + ((c >> 8) & 0xff) + ((d >> 8) & 0xff);
    const int r = static_cast<int>(rb & 0xffff), g = static_cast<int>(g4), bl = static_cast<int>(rb >> 16);
    urow[i] = static_cast<uint8_t>((kUr * r + kUg * g + kUb * bl + (128 << 18) + (1 << 17)) >> 18);
    vrow[i] = static_cast<uint8_t>((kVr * r + kVg * g + kVb * bl + (128 << 18) + (1 << 17)) >> 18);
  }
}

}  // namespace

// clones for AVX-512 (x86-64-v4: its 32 -> 8 bit truncating stores make it 2.5x faster than
// AVX2 here, 0.27 vs 0.67 ms for 1080p) and AVX2, chosen at load time, plain x86-64 otherwise;
// O3 for the vectorizer (the project builds with O2)
__attribute__((target_clones("arch=x86-64-v4", "avx2", "default"), optimize("O3")))
void rgbaToYuv420Bt709(const uint8_t* __restrict rgba, int width, int height, uint8_t* __restrict y,
                       int y_stride, uint8_t* __restrict u, int u_stride, uint8_t* __restrict v,
                       int v_stride) {
  // one pair of rows at a time: its luma, then its chroma while the pair (15 KB at 1080p) is
  // still in L1, so the 8 MB frame is read from memory once instead of twice
  for (int j = 0; j < height / 2; ++j) {
    const uint8_t* p0 = rgba + static_cast<size_t>(2 * j) * width * 4;
    const uint8_t* p1 = p0 + static_cast<size_t>(width) * 4;
    lumaRow(p0, width, y + static_cast<size_t>(2 * j) * y_stride);
    lumaRow(p1, width, y + static_cast<size_t>(2 * j + 1) * y_stride);
    chromaRow(p0, p1, width, u + static_cast<size_t>(j) * u_stride, v + static_cast<size_t>(j) * v_stride);
  }
}

void rgbaRowsToYuv420Bt709(const uint8_t* rgba, int width, int y0, int rows, const YuvPlanes& p) {
  const size_t cy = static_cast<size_t>(y0 / 2);
  rgbaToYuv420Bt709(rgba, width, rows, p.y + static_cast<size_t>(y0) * p.y_stride, p.y_stride,
                    p.u + cy * p.u_stride, p.u_stride, p.v + cy * p.v_stride, p.v_stride);
}

}  // namespace ambient::output
