#pragma once
// H264Stream: pictures -> a live H.264 stream (the frames of `ambient serve`), one packet out
// for each picture in: libx264 with tune zerolatency (no B-frames, no lookahead), Annex B,
// SPS and PPS before every IDR (x264's own IDR interval: 250 pictures), yuv420p BT.709 at limited range (as the MP4 sink). yuv420p
// needs even sizes: an odd width or height is padded by repeating the last column or row, and
// the receiver crops to the picture's size. FFmpeg stays private to this layer.
#include <memory>
#include <string>

#include "image/image.h"

namespace ambient::output {

struct H264StreamOptions {
  int crf = 23;                      // x264 constant rate factor (lower = better, bigger)
  std::string preset = "superfast";  // x264 preset; superfast keeps CABAC (High profile)
  int threads = 0;                   // x264 threads; 0 = automatic
};

struct H264Packet {
  std::string bytes;           // one access unit, Annex B (start codes)
  bool key = false;            // an IDR: decodable without what came before
  int coded_width = 0;         // px, the picture's size rounded up to even
  int coded_height = 0;
};

class H264Stream {
 public:
  explicit H264Stream(H264StreamOptions options = {});
  ~H264Stream();
  H264Stream(const H264Stream&) = delete;
  H264Stream& operator=(const H264Stream&) = delete;

  // Encodes `picture`; an IDR when `idr`, on the first picture and whenever the size changed
  // (the encoder is reopened). Throws EncodeError.
  H264Packet encode(const image::Image& picture, bool idr);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ambient::output
