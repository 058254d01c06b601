#pragma once
// Decoding MP4 files in tests: container facts, every frame back to RGBA (BT.709, limited
// range, as a player would), and the top-level box order (for faststart).
#include <gtest/gtest.h>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/pixdesc.h>
#include <libswscale/swscale.h>
}

#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "image/image.h"

namespace ambient::testing {

using ambient::image::Image;

struct Decoded {
  std::string codec;
  AVPixelFormat pix_fmt = AV_PIX_FMT_NONE;
  int width = 0, height = 0;
  AVColorPrimaries primaries = AVCOL_PRI_UNSPECIFIED;
  AVColorTransferCharacteristic trc = AVCOL_TRC_UNSPECIFIED;
  AVColorSpace space = AVCOL_SPC_UNSPECIFIED;
  AVColorRange range = AVCOL_RANGE_UNSPECIFIED;
  int64_t stream_frames = 0;  // nb_frames from the container
  double duration_s = 0.0;
  std::vector<Image> frames;  // decoded and converted back to RGBA with BT.709, limited range
  std::string decoded_pix_fmt;  // of the decoded frames (VP9's alpha shows only here)
  std::string alpha_mode;       // the stream's alpha_mode tag (WebM with alpha: "1")
};

// yuv420p -> RGBA the way a player would for these tags
inline Image toRgba(const AVFrame* f) {
  Image im(f->width, f->height);
  SwsContext* sws =
      sws_getContext(f->width, f->height, AVPixelFormat(f->format), f->width, f->height,
                     AV_PIX_FMT_RGBA, SWS_BILINEAR, nullptr, nullptr, nullptr);
  const int* bt709 = sws_getCoefficients(SWS_CS_ITU709);
  sws_setColorspaceDetails(sws, bt709, 0, bt709, 1, 0, 1 << 16, 1 << 16);
  uint8_t* dst[4] = {im.rgba.data(), nullptr, nullptr, nullptr};  // swscale reads 4 planes
  const int stride[4] = {f->width * 4, 0, 0, 0};
  sws_scale(sws, f->data, f->linesize, 0, f->height, dst, stride);
  sws_freeContext(sws);
  return im;
}

// `decoder` names the decoder (libvpx-vp9 reads VP9's alpha, the built-in vp9 decoder does
// not); nullptr: the codec's default
inline Decoded decodeVideo(const std::string& path, const char* decoder = nullptr) {
  Decoded out;
  AVFormatContext* fmt = nullptr;
  if (avformat_open_input(&fmt, path.c_str(), nullptr, nullptr) < 0) {
    ADD_FAILURE() << "cannot open " << path;
    return out;
  }
  avformat_find_stream_info(fmt, nullptr);
  const int s = av_find_best_stream(fmt, AVMEDIA_TYPE_VIDEO, -1, -1, nullptr, 0);
  EXPECT_GE(s, 0);
  if (s < 0) {
    avformat_close_input(&fmt);
    return out;
  }

  // container-level facts
  const AVCodecParameters* par = fmt->streams[s]->codecpar;
  out.codec = avcodec_get_name(par->codec_id);
  out.pix_fmt = AVPixelFormat(par->format);
  out.width = par->width, out.height = par->height;
  out.primaries = par->color_primaries, out.trc = par->color_trc;
  out.space = par->color_space, out.range = par->color_range;
  out.stream_frames = fmt->streams[s]->nb_frames;
  out.duration_s = fmt->duration / double(AV_TIME_BASE);
  if (AVDictionaryEntry* e = av_dict_get(fmt->streams[s]->metadata, "alpha_mode", nullptr, 0)) out.alpha_mode = e->value;

  // decode every frame
  const AVCodec* codec = decoder ? avcodec_find_decoder_by_name(decoder) : avcodec_find_decoder(par->codec_id);
  AVCodecContext* dec = avcodec_alloc_context3(codec);
  avcodec_parameters_to_context(dec, par);
  EXPECT_EQ(avcodec_open2(dec, codec, nullptr), 0);
  AVPacket* pkt = av_packet_alloc();
  AVFrame* frame = av_frame_alloc();
  auto receive = [&] {
    while (avcodec_receive_frame(dec, frame) == 0) {
      out.decoded_pix_fmt = av_get_pix_fmt_name(AVPixelFormat(frame->format));
      out.frames.push_back(toRgba(frame));
    }
  };
  while (av_read_frame(fmt, pkt) >= 0) {
    if (pkt->stream_index == s) avcodec_send_packet(dec, pkt);
    av_packet_unref(pkt);
    receive();
  }
  avcodec_send_packet(dec, nullptr);
  receive();
  av_frame_free(&frame);
  av_packet_free(&pkt);
  avcodec_free_context(&dec);
  avformat_close_input(&fmt);
  return out;
}

// top-level MP4 box types in file order
inline std::vector<std::string> topLevelBoxes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  const std::string bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  std::vector<std::string> boxes;
  size_t at = 0;
  while (at + 8 <= bytes.size()) {
    uint64_t size = 0;
    for (int i = 0; i < 4; ++i) size = size << 8 | uint8_t(bytes[at + i]);
    boxes.push_back(bytes.substr(at + 4, 4));
    if (size == 1 && at + 16 <= bytes.size()) {
      size = 0;
      for (int i = 8; i < 16; ++i) size = size << 8 | uint8_t(bytes[at + i]);
    } else if (size == 0) {
      size = bytes.size() - at;
    }
    if (size < 8) break;
    at += size;
  }
  return boxes;
}

}  // namespace ambient::testing
