// One encoder into one container file (av_muxer.h).
#include "output/av_muxer.h"

namespace ambient::output::detail {

void checkNextFrame(const std::string& path, bool closed, const image::Image& frame, int index, int last_index,
                    int width, int height) {
  if (closed) throw EncodeError("'" + path + "' is already finished");
  if (index <= last_index) throw EncodeError("frame index " + std::to_string(index) + " does not increase");
  if (frame.width != width || frame.height != height)
    throw EncodeError("frame " + std::to_string(index) + " is " + std::to_string(frame.width) + "x" +
                      std::to_string(frame.height) + ", the video is " + std::to_string(width) + "x" +
                      std::to_string(height));
}

CodecContextPtr openEncoder(const char* name, const char* what, int width, int height, int fps,
                            AVPixelFormat format, AVDictionary** options, bool global_header) {
  quietFfmpegLog();
  const AVCodec* codec = avcodec_find_encoder_by_name(name);
  if (codec == nullptr) throw EncodeError(std::string(what) + " (" + name + ") is not available in this libavcodec");
  CodecContextPtr ctx(avcodec_alloc_context3(codec));
  if (!ctx) throw EncodeError(std::string("out of memory allocating the ") + what + " encoder");
  ctx->width = width;
  ctx->height = height;
  ctx->time_base = {1, fps};
  ctx->framerate = {fps, 1};
  ctx->pix_fmt = format;
  ctx->thread_count = 0;  // as many as the encoder can use (ProRes slices, VP9 tiles and rows)
  if (format != AV_PIX_FMT_PAL8) {
    // tagged as converted (encoded_sink.cpp): BT.709, limited range
    ctx->colorspace = AVCOL_SPC_BT709;
    ctx->color_primaries = AVCOL_PRI_BT709;
    ctx->color_trc = AVCOL_TRC_BT709;
    ctx->color_range = AVCOL_RANGE_MPEG;
  }
  if (global_header) ctx->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
  const int ret = avcodec_open2(ctx.get(), codec, options);
  if (ret < 0) throw EncodeError(std::string("cannot open the ") + what + " encoder: " + avError(ret));
  return ctx;
}

EncoderMuxer::EncoderMuxer(CodecContextPtr codec, const char* muxer, const std::string& file,
                           const std::string& shown, AVDictionary** options)
    : codec_(std::move(codec)), packet_(av_packet_alloc()), shown_(shown) {
  if (!packet_) throw EncodeError("out of memory allocating a packet");
  // the muxer is named explicitly; the temporary name is never a guess for the format
  int ret = avformat_alloc_output_context2(&format_, nullptr, muxer, file.c_str());
  if (ret < 0 || format_ == nullptr) throw EncodeError(std::string("cannot create the ") + muxer + " muxer: " + avError(ret));
  stream_ = avformat_new_stream(format_, nullptr);
  if (stream_ == nullptr) throw EncodeError("cannot add a video stream");
  stream_->time_base = codec_->time_base;
  stream_->avg_frame_rate = codec_->framerate;
  ret = avcodec_parameters_from_context(stream_->codecpar, codec_.get());
  if (ret < 0) throw EncodeError("cannot copy encoder parameters: " + avError(ret));
  ret = avio_open(&format_->pb, file.c_str(), AVIO_FLAG_WRITE);
  if (ret < 0) throw EncodeError("cannot write '" + shown_ + "': " + avError(ret));
  ret = avformat_write_header(format_, options);
  if (ret < 0) throw EncodeError("cannot write the header of '" + shown_ + "': " + avError(ret));
}

EncoderMuxer::~EncoderMuxer() {
  if (format_ != nullptr) {
    if (format_->pb != nullptr) avio_closep(&format_->pb);
    avformat_free_context(format_);
  }
}

void EncoderMuxer::send(const AVFrame* frame) {
  int ret = avcodec_send_frame(codec_.get(), frame);
  if (ret < 0) throw EncodeError("encoding '" + shown_ + "' failed: " + avError(ret));
  for (;;) {
    ret = avcodec_receive_packet(codec_.get(), packet_.get());
    if (ret == AVERROR(EAGAIN) || ret == AVERROR_EOF) return;
    if (ret < 0) throw EncodeError("encoding '" + shown_ + "' failed: " + avError(ret));
    av_packet_rescale_ts(packet_.get(), codec_->time_base, stream_->time_base);
    packet_->stream_index = stream_->index;
    ret = av_interleaved_write_frame(format_, packet_.get());
    if (ret < 0) throw EncodeError("cannot write '" + shown_ + "': " + avError(ret));
  }
}

void EncoderMuxer::finish() {
  send(nullptr);
  int ret = av_write_trailer(format_);
  if (ret < 0) throw EncodeError("cannot finish '" + shown_ + "': " + avError(ret));
  ret = avio_closep(&format_->pb);
  if (ret < 0) throw EncodeError("cannot close '" + shown_ + "': " + avError(ret));
}

}  // namespace ambient::output::detail
