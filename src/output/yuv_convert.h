#pragma once
// RGBA (full range) -> yuv420p with the BT.709 matrix at limited range (Y 16..235, C 16..240),
// as the MP4 sink tags its videos. Chroma is the mean of each 2 x 2 block. Much faster than
// libswscale's general path for this one conversion (0.3-0.7 ms against 5.6 ms for 1080p),
// which matters because it shares two cores with rendering and x264.
#include <cstdint>

namespace ambient::output {

// `width` and `height` even; strides in bytes. Planes must not overlap the source.
void rgbaToYuv420Bt709(const uint8_t* rgba, int width, int height, uint8_t* y, int y_stride,
                       uint8_t* u, int u_stride, uint8_t* v, int v_stride);

// The three planes of a yuv420p picture: row pointers start at the top row, strides in bytes.
struct YuvPlanes {
  uint8_t* y;
  uint8_t* u;
  uint8_t* v;
  int y_stride, u_stride, v_stride;
};

// Image rows [y0, y0 + rows) of a `width` px wide picture, given as `rows` RGBA rows, into
// the same rows of `planes` (chroma rows y0/2 ..). y0 and rows even. Converting a picture band
// by band gives the same bytes as converting it whole.
void rgbaRowsToYuv420Bt709(const uint8_t* rgba, int width, int y0, int rows, const YuvPlanes& planes);

}  // namespace ambient::output
