#pragma once
// Internal to output/: one encoder into one container file, the part every libavformat output
// but the MP4 sink (which times its stages) shares: open the muxer with the encoder's
// parameters, pass each frame's packets on, flush and write the trailer. Includes FFmpeg headers.
extern "C" {
#include <libavformat/avformat.h>
}

#include <string>

#include "image/image.h"
#include "output/h264_encoder.h"

namespace ambient::output::detail {

class EncoderMuxer {
 public:
  // `muxer`: libavformat's name ("webm", "mov", "gif"); `file`: where to write (a temporary
  // name); `shown`: the name errors give; `options`: the muxer's private options, consumed.
  // The encoder `codec` must be open. Throws EncodeError.
  EncoderMuxer(CodecContextPtr codec, const char* muxer, const std::string& file, const std::string& shown,
               AVDictionary** options = nullptr);
  ~EncoderMuxer();
  EncoderMuxer(const EncoderMuxer&) = delete;
  EncoderMuxer& operator=(const EncoderMuxer&) = delete;

  AVCodecContext* codec() const { return codec_.get(); }
  // a frame (pts in the codec's time base) into the encoder, its packets into the file;
  // nullptr flushes the encoder
  void send(const AVFrame* frame);
  // flush, trailer, close the file; throws EncodeError
  void finish();

 private:
  CodecContextPtr codec_;
  PacketPtr packet_;
  AVFormatContext* format_ = nullptr;
  AVStream* stream_ = nullptr;
  std::string shown_;
};

// the checks of a sink's write(): still open, index increasing, the video's size; EncodeError
void checkNextFrame(const std::string& path, bool closed, const image::Image& frame, int index, int last_index,
                    int width, int height);

// an encoder by libavcodec name, with size, rate, pixel format and private options (consumed);
// `what` names it in errors ("VP9"). Throws EncodeError when the library lacks it.
CodecContextPtr openEncoder(const char* name, const char* what, int width, int height, int fps,
                            AVPixelFormat format, AVDictionary** options, bool global_header);

}  // namespace ambient::output::detail
