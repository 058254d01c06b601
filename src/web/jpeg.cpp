// libturbojpeg's compressor.
#include "web/jpeg.h"

#include <turbojpeg.h>

#include <stdexcept>

namespace ambient::web {

JpegEncoder::JpegEncoder(int quality) : handle_(tjInitCompress()), quality_(quality) {
  if (!handle_) throw std::runtime_error(std::string("libturbojpeg: ") + tjGetErrorStr2(nullptr));
}

JpegEncoder::~JpegEncoder() { tjDestroy(handle_); }

std::string JpegEncoder::encode(const image::Image& image) {
  unsigned char* out = nullptr;
  unsigned long size = 0;
  // the image's rows are top first, as JPEG's; alpha is ignored (the frames are opaque)
  if (tjCompress2(handle_, image.rgba.data(), image.width, 0, image.height, TJPF_RGBA, &out, &size, TJSAMP_420,
                  quality_, TJFLAG_FASTDCT) != 0) {
    tjFree(out);
    throw std::runtime_error(std::string("libturbojpeg: ") + tjGetErrorStr2(handle_));
  }
  std::string bytes(reinterpret_cast<const char*>(out), size);
  tjFree(out);
  return bytes;
}

}  // namespace ambient::web
