#pragma once
// Internal to output/: opening libx264 with the project's settings, shared by the MP4 sink and
// the x264 benchmark. Includes FFmpeg headers, so no public header may include this one.
extern "C" {
#include <libavcodec/avcodec.h>
}

#include <memory>
#include <string>

#include "output/mp4_sink.h"

namespace ambient::output::detail {

// FFmpeg's text for an AVERROR code.
std::string avError(int code);

struct CodecContextDeleter {
  void operator()(AVCodecContext* c) const { avcodec_free_context(&c); }
};
struct FrameDeleter {
  void operator()(AVFrame* f) const { av_frame_free(&f); }
};
struct PacketDeleter {
  void operator()(AVPacket* p) const { av_packet_free(&p); }
};
using CodecContextPtr = std::unique_ptr<AVCodecContext, CodecContextDeleter>;
using FramePtr = std::unique_ptr<AVFrame, FrameDeleter>;
using PacketPtr = std::unique_ptr<AVPacket, PacketDeleter>;

// Lowers FFmpeg's log level from the default (info) to warnings, once, unless the process
// chose another level itself.
void quietFfmpegLog();

// An opened libx264 encoder: yuv420p, time base 1/fps, BT.709 primaries/transfer/matrix tags,
// limited (MPEG) range, with options.crf, preset, profile and threads. `global_header` for
// containers that want the SPS/PPS out of band (MP4). Throws EncodeError with the reason.
// `tune`, when given, is x264's --tune (the live stream: "zerolatency").
// The first call lowers FFmpeg's log level from the default (info) to warnings.
CodecContextPtr openH264Encoder(const Mp4Options& options, bool global_header, const char* tune = nullptr);

// A writable yuv420p frame of the given size.
FramePtr allocYuvFrame(int width, int height);

}  // namespace ambient::output::detail
