// paintFrame into a cairo image surface, unpremultiplied into an image::Image.
#include "vector/raster_frame.h"

#include <cairo.h>

#include "vector/frame_painter.h"
#include "vector/vector_error.h"

namespace ambient::vector {

image::Image rasterizeFrame(const viz::Frame& frame) {
  if (frame.width <= 0 || frame.height <= 0) throw VectorError("the frame has no size");
  cairo_surface_t* surface = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, frame.width, frame.height);
  cairo_t* cr = cairo_create(surface);
  paintFrame(cr, frame, TextMode::kGlyphs);
  const cairo_status_t status = cairo_status(cr);
  cairo_destroy(cr);
  cairo_surface_flush(surface);
  if (status != CAIRO_STATUS_SUCCESS) {
    cairo_surface_destroy(surface);
    throw VectorError(std::string("drawing the frame failed: ") + cairo_status_to_string(status));
  }

  // cairo's pixels are native-endian 0xAARRGGBB, premultiplied
  image::Image img(frame.width, frame.height);
  const unsigned char* data = cairo_image_surface_get_data(surface);
  const int stride = cairo_image_surface_get_stride(surface);
  for (int y = 0; y < frame.height; ++y)
    for (int x = 0; x < frame.width; ++x) {
      const uint32_t p = reinterpret_cast<const uint32_t*>(data + y * stride)[x];
      const uint32_t a = p >> 24;
      uint8_t* out = img.pixel(x, y);
      for (int c = 0; c < 3; ++c) {
        const uint32_t v = p >> (16 - 8 * c) & 0xff;
        out[c] = static_cast<uint8_t>(a ? (v * 255 + a / 2) / a : 0);
      }
      out[3] = static_cast<uint8_t>(a);
    }
  cairo_surface_destroy(surface);
  return img;
}

}  // namespace ambient::vector
