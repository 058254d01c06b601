#pragma once
// JpegEncoder: RGBA images -> JPEG bytes with libturbojpeg (4:2:0, the given quality). One
// encoder per thread; the output buffer is reused from frame to frame.
#include <string>

#include "image/image.h"

namespace ambient::web {

class JpegEncoder {
 public:
  explicit JpegEncoder(int quality = 85);
  ~JpegEncoder();
  JpegEncoder(const JpegEncoder&) = delete;
  JpegEncoder& operator=(const JpegEncoder&) = delete;

  // The image as a JPEG file's bytes. Throws std::runtime_error with libturbojpeg's message.
  std::string encode(const image::Image& image);

 private:
  void* handle_ = nullptr;  // tjhandle
  int quality_;
};

}  // namespace ambient::web
