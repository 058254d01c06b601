// Opening libx264 through libavcodec with the settings every H.264 output of ambient uses.
#include "output/h264_encoder.h"

extern "C" {
#include <libavutil/dict.h>
#include <libavutil/error.h>
#include <libavutil/log.h>
}

#include <mutex>

namespace ambient::output::detail {

std::string avError(int code) {
  char text[AV_ERROR_MAX_STRING_SIZE] = "";
  av_make_error_string(text, sizeof text, code);
  return text;
}

void quietFfmpegLog() {
  // encoders and muxers print statistics (and libvpx its version) at info level; keep stderr
  // for warnings, unless the process already chose a level of its own
  static std::once_flag quiet;
  std::call_once(quiet, [] {
    if (av_log_get_level() == AV_LOG_INFO) av_log_set_level(AV_LOG_WARNING);
  });
}

CodecContextPtr openH264Encoder(const Mp4Options& options, bool global_header, const char* tune) {
  // validate what libx264 would otherwise reject with a vaguer message
  if (options.width <= 0 || options.height <= 0 || options.width % 2 != 0 ||
      options.height % 2 != 0) {
    throw EncodeError("video size " + std::to_string(options.width) + "x" +
                      std::to_string(options.height) + " must be positive and even (yuv420p)");
  }
  if (options.fps <= 0)
    throw EncodeError("fps must be positive, got " + std::to_string(options.fps));

  quietFfmpegLog();

  const AVCodec* codec = avcodec_find_encoder_by_name("libx264");
  if (codec == nullptr) throw EncodeError("libx264 is not available in this libavcodec");
  CodecContextPtr ctx(avcodec_alloc_context3(codec));
  if (!ctx) throw EncodeError("out of memory allocating the H.264 encoder");

  // frame geometry and timing: one tick per frame
  ctx->width = options.width;
  ctx->height = options.height;
  ctx->pix_fmt = AV_PIX_FMT_YUV420P;
  ctx->time_base = AVRational{1, options.fps};
  ctx->framerate = AVRational{options.fps, 1};
  ctx->sample_aspect_ratio = AVRational{1, 1};
  ctx->thread_count = options.threads;  // 0: x264 picks from the core count

  // colour: BT.709 everywhere, limited range, matching the swscale matrix in the sink
  ctx->color_primaries = AVCOL_PRI_BT709;
  ctx->color_trc = AVCOL_TRC_BT709;
  ctx->colorspace = AVCOL_SPC_BT709;
  ctx->color_range = AVCOL_RANGE_MPEG;
  if (global_header) ctx->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;

  // x264's own options; anything left in the dictionary afterwards was not understood
  AVDictionary* dict = nullptr;
  av_dict_set(&dict, "preset", options.preset.c_str(), 0);
  av_dict_set(&dict, "profile", options.profile.c_str(), 0);
  av_dict_set(&dict, "crf", std::to_string(options.crf).c_str(), 0);
  if (tune != nullptr) av_dict_set(&dict, "tune", tune, 0);
  const int ret = avcodec_open2(ctx.get(), codec, &dict);
  const int unused = av_dict_count(dict);
  av_dict_free(&dict);
  const std::string settings = "preset '" + options.preset + "', profile '" + options.profile +
                               "', crf " + std::to_string(options.crf);
  if (ret < 0) throw EncodeError("cannot open libx264 (" + settings + "): " + avError(ret));
  if (unused > 0) throw EncodeError("libx264 ignored some options (" + settings + ")");
  return ctx;
}

FramePtr allocYuvFrame(int width, int height) {
  FramePtr frame(av_frame_alloc());
  if (!frame) throw EncodeError("out of memory allocating a video frame");
  frame->format = AV_PIX_FMT_YUV420P;
  frame->width = width;
  frame->height = height;
  frame->color_primaries = AVCOL_PRI_BT709;
  frame->color_trc = AVCOL_TRC_BT709;
  frame->colorspace = AVCOL_SPC_BT709;
  frame->color_range = AVCOL_RANGE_MPEG;
  const int ret = av_frame_get_buffer(frame.get(), 0);
  if (ret < 0) throw EncodeError("cannot allocate a video frame: " + avError(ret));
  return frame;
}

}  // namespace ambient::output::detail
