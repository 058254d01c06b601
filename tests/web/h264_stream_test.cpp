// The live H.264 stream of `ambient serve` (output/h264_stream.h), decoded back with
// libavcodec's own decoder: Annex B with SPS/PPS before each IDR, an IDR first, on request and
// on a new size, none otherwise; odd sizes padded to even with the picture in the top-left
// corner; the decoded pictures close to the sources; a chain decodes from any IDR on.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <set>
#include <vector>

#include "output/h264_stream.h"
extern "C" {
#include <libavcodec/avcodec.h>
}

using namespace ambient;
using image::Image;

namespace {

// a gradient with a square that moves with `step` (px)
Image picture(int w, int h, int step) {
  Image im(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      uint8_t* p = im.pixel(x, y);
      const bool square = x >= 10 + step && x < 30 + step && y >= 10 && y < 30;
      p[0] = square ? 240 : uint8_t(x * 255 / w);
      p[1] = square ? 40 : uint8_t(y * 255 / h);
      p[2] = 128, p[3] = 255;
    }
  return im;
}

// the NAL unit types of an Annex B access unit, in order
std::vector<int> nalTypes(const std::string& au) {
  std::vector<int> types;
  for (size_t i = 0; i + 3 < au.size(); ++i)
    if (au[i] == 0 && au[i + 1] == 0 && au[i + 2] == 1) types.push_back(au[i + 3] & 31), i += 2;
  return types;
}

// yuv420p (BT.709, limited range) -> RGBA by the formula, every pixel (libswscale's RGBA path
// leaves the last columns of widths like 102 black)
Image toRgba(const AVFrame* f) {
  Image im(f->width, f->height);
  const auto clamp = [](double v) { return uint8_t(std::lround(std::min(255.0, std::max(0.0, v)))); };
  for (int y = 0; y < f->height; ++y)
    for (int x = 0; x < f->width; ++x) {
      const double l = (f->data[0][y * f->linesize[0] + x] - 16) * 255.0 / 219;
      const double u = (f->data[1][y / 2 * f->linesize[1] + x / 2] - 128) * 255.0 / 224;
      const double v = (f->data[2][y / 2 * f->linesize[2] + x / 2] - 128) * 255.0 / 224;
      uint8_t* p = im.pixel(x, y);
      p[0] = clamp(l + 1.5748 * v), p[1] = clamp(l - 0.1873 * u - 0.4681 * v), p[2] = clamp(l + 1.8556 * u);
      p[3] = 255;
    }
  return im;
}

// libavcodec's H.264 decoder, fed one access unit at a time
class Decoder {
 public:
  Decoder() {
    ctx_ = avcodec_alloc_context3(avcodec_find_decoder(AV_CODEC_ID_H264));
    EXPECT_EQ(avcodec_open2(ctx_, avcodec_find_decoder(AV_CODEC_ID_H264), nullptr), 0);
  }
  ~Decoder() {
    av_frame_free(&frame_);
    av_packet_free(&packet_);
    avcodec_free_context(&ctx_);
  }
  // the picture of `au` (the decoder has no delay for a stream without B-frames), or an empty
  // image with the error counted
  Image decode(const std::string& au) {
    av_new_packet(packet_, int(au.size()));
    std::copy(au.begin(), au.end(), packet_->data);
    const int sent = avcodec_send_packet(ctx_, packet_);
    av_packet_unref(packet_);
    if (sent < 0 || avcodec_receive_frame(ctx_, frame_) != 0) return {};
    if (frame_->decode_error_flags != 0) ++errors;
    return toRgba(frame_);
  }
  int errors = 0;

 private:
  AVCodecContext* ctx_ = nullptr;
  AVPacket* packet_ = av_packet_alloc();
  AVFrame* frame_ = av_frame_alloc();
};

// the mean absolute difference of the channels R, G, B over a's size (b at least as large)
double meanDiff(const Image& a, const Image& b) {
  double sum = 0;
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x)
      for (int c = 0; c < 3; ++c) sum += std::abs(int(a.pixel(x, y)[c]) - int(b.pixel(x, y)[c]));
  return sum / (3.0 * a.width * a.height);
}

}  // namespace

TEST(H264Stream, IdrFirstThenDeltasAndAnIdrOnRequest) {
  output::H264Stream stream;
  std::vector<output::H264Packet> packets;
  for (int i = 0; i < 6; ++i) packets.push_back(stream.encode(picture(160, 96, i), i == 4));
  for (size_t i = 0; i < packets.size(); ++i) {
    const std::vector<int> types = nalTypes(packets[i].bytes);
    ASSERT_FALSE(types.empty()) << "no Annex B start code in packet " << i;
    const bool key = i == 0 || i == 4;
    EXPECT_EQ(packets[i].key, key) << "packet " << i;
    const std::set<int> kinds(types.begin(), types.end());
    // an IDR carries its SPS (7) and PPS (8); a delta has non-IDR slices (1) only
    EXPECT_EQ(kinds.count(7) + kinds.count(8) + kinds.count(5), key ? 3u : 0u) << "packet " << i;
    if (!key) {
      EXPECT_EQ(kinds.count(1), 1u) << "packet " << i;
    }
    EXPECT_EQ(packets[i].coded_width, 160);
    EXPECT_EQ(packets[i].coded_height, 96);
  }
}

TEST(H264Stream, DecodesBackToTheSourcesAtTheirSize) {
  output::H264Stream stream;
  Decoder decoder;
  for (int i = 0; i < 5; ++i) {
    const Image source = picture(160, 96, 3 * i);
    const Image decoded = decoder.decode(stream.encode(source, false).bytes);
    ASSERT_EQ(decoded.width, 160) << "frame " << i;
    ASSERT_EQ(decoded.height, 96);
    // crf 23 on a smooth gradient: a few levels on average (a broken chain is tens)
    EXPECT_LT(meanDiff(source, decoded), 4.0) << "frame " << i;
  }
  EXPECT_EQ(decoder.errors, 0);
}

TEST(H264Stream, OddSizesArePaddedAndANewSizeStartsWithAnIdr) {
  output::H264Stream stream;
  stream.encode(picture(160, 96, 0), false);
  const output::H264Packet odd = stream.encode(picture(101, 57, 0), false);
  EXPECT_TRUE(odd.key);  // a new size: the encoder starts again
  EXPECT_EQ(odd.coded_width, 102);
  EXPECT_EQ(odd.coded_height, 58);
  Decoder decoder;
  const Image source = picture(101, 57, 0);
  const Image decoded = decoder.decode(odd.bytes);
  ASSERT_EQ(decoded.width, 102);
  ASSERT_EQ(decoded.height, 58);
  EXPECT_LT(meanDiff(source, decoded), 4.0);
  // the padding repeats the last column and row
  const uint8_t* edge = decoded.pixel(101, 56);
  const uint8_t* last = source.pixel(100, 56);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(edge[c], last[c], 24) << "channel " << c;
}

TEST(H264Stream, ADecoderJoiningAtAnIdrDecodesTheRest) {
  // a client that lost frames waits for an IDR: from there on its pictures are right
  output::H264Stream stream;
  std::vector<std::string> aus;
  for (int i = 0; i < 8; ++i) aus.push_back(stream.encode(picture(160, 96, 2 * i), i == 5).bytes);
  Decoder late;
  for (int i = 5; i < 8; ++i) {
    const Image decoded = late.decode(aus[size_t(i)]);
    ASSERT_EQ(decoded.width, 160) << "frame " << i;
    EXPECT_LT(meanDiff(picture(160, 96, 2 * i), decoded), 4.0) << "frame " << i;
  }
  EXPECT_EQ(late.errors, 0);
}
