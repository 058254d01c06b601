// GIF, WebM and MOV sinks, checked by decoding their files back with libavformat/libavcodec:
// codec, pixel format (with alpha where asked), frame count, GIF's loop block, and the decoded
// pixels and alpha against the frames given. Never compares encoded bytes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "image/compare.h"
#include "output/video_sink.h"
#include "temp_dir_test.h"
#include "video_decode.h"

namespace {

using ambient::image::Image;
using ambient::output::EncodeError;
using ambient::output::VideoFormat;
using ambient::output::VideoOptions;

constexpr int kW = 64, kH = 48, kFrames = 12;

// frame i: a background, a 32-step grey ramp, and a square moving right whose colour changes
// with i; `alpha`: the alpha falls from 255 on the left to 0 on the right (straight alpha)
Image testFrame(int i, bool alpha = false) {
  Image im(kW, kH);
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      uint8_t* p = im.pixel(x, y);
      p[0] = 240, p[1] = 236, p[2] = 224;
      if (y < 8) p[0] = p[1] = p[2] = static_cast<uint8_t>((x / 2) * 8);
      if (x >= 4 + 3 * i && x < 16 + 3 * i && y >= 20 && y < 32) {
        p[0] = static_cast<uint8_t>(20 * i), p[1] = 119, p[2] = 180;
      }
      p[3] = alpha ? static_cast<uint8_t>(255 - (255 * x) / (kW - 1)) : 255;
    }
  return im;
}

// every frame of `path` back to RGBA (video_decode.h)
ambient::testing::Decoded decode(const std::string& path, const char* decoder = nullptr) {
  return ambient::testing::decodeVideo(path, decoder);
}

// the largest difference of one channel (0..3) between two images
int maxChannelDiff(const Image& a, const Image& b, int channel) {
  int worst = 0;
  for (size_t i = static_cast<size_t>(channel); i < a.rgba.size(); i += 4)
    worst = std::max(worst, std::abs(int(a.rgba[i]) - int(b.rgba[i])));
  return worst;
}

std::string write(const std::string& path, VideoFormat format, bool alpha, int frames = kFrames) {
  VideoOptions o;
  o.width = kW, o.height = kH, o.fps = 20, o.alpha = alpha;
  auto sink = ambient::output::makeVideoSink(path, format, o);
  for (int i = 0; i < frames; ++i) sink->write(testFrame(i, alpha), i);
  sink->finish();
  return path;
}

class VideoFormats : public ambient::testing::TempDirTest {};

// fewer than 256 colours in the whole clip: the palette holds each exactly, so the GIF is
// lossless; it loops forever (NETSCAPE2.0 block with loop count 0)
TEST_F(VideoFormats, GifOfFewColoursDecodesExactlyAndLoops) {
  const ambient::testing::Decoded d = decode(write(file("a.gif"), VideoFormat::Gif, false));
  EXPECT_EQ(d.codec, "gif");
  ASSERT_EQ(static_cast<int>(d.frames.size()), kFrames);
  for (int i = 0; i < kFrames; ++i)
    for (int c = 0; c < 3; ++c) EXPECT_EQ(maxChannelDiff(d.frames[i], testFrame(i), c), 0) << "frame " << i;
  std::ifstream in(file("a.gif"), std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), {});
  const size_t block = bytes.find("NETSCAPE2.0");
  ASSERT_NE(block, std::string::npos);
  EXPECT_EQ(bytes.substr(block + 11, 5), std::string("\x03\x01\x00\x00\x00", 5));  // loop count 0 = forever
  EXPECT_EQ(entries(), 1);  // the frames' temporary file is gone
}

// many colours (a full 2-D colour ramp): 255 palette entries keep every pixel close
TEST_F(VideoFormats, GifOfManyColoursStaysClose) {
  Image ramp(kW, kH);
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      uint8_t* p = ramp.pixel(x, y);
      p[0] = static_cast<uint8_t>(4 * x), p[1] = static_cast<uint8_t>(5 * y), p[2] = static_cast<uint8_t>(2 * (x + y));
      p[3] = 255;
    }
  VideoOptions o;
  o.width = kW, o.height = kH, o.fps = 20;
  auto sink = ambient::output::makeVideoSink(file("r.gif"), VideoFormat::Gif, o);
  sink->write(ramp, 0);
  sink->finish();
  const ambient::testing::Decoded d = decode(file("r.gif"));
  ASSERT_EQ(d.frames.size(), 1u);
  double sum = 0;
  for (int c = 0; c < 3; ++c) {
    EXPECT_LE(maxChannelDiff(d.frames[0], ramp, c), 24) << "channel " << c;
    for (size_t i = static_cast<size_t>(c); i < ramp.rgba.size(); i += 4)
      sum += std::abs(int(d.frames[0].rgba[i]) - int(ramp.rgba[i]));
  }
  EXPECT_LT(sum / (3.0 * kW * kH), 4.0);  // mean error per channel, levels
}

// VP9 in WebM: every frame, close to what was given
TEST_F(VideoFormats, WebmIsVp9WithEveryFrame) {
  const ambient::testing::Decoded d = decode(write(file("a.webm"), VideoFormat::WebM, false));
  EXPECT_EQ(d.codec, "vp9");
  EXPECT_EQ(d.decoded_pix_fmt, "yuv420p");
  ASSERT_EQ(static_cast<int>(d.frames.size()), kFrames);
  for (int i = 0; i < kFrames; ++i) EXPECT_GT(ambient::image::compareImages(testFrame(i), d.frames[i]).psnr, 30.0) << "frame " << i;
}

// --transparent's WebM: yuva420p, tagged alpha_mode 1, and the alpha ramp comes back
TEST_F(VideoFormats, WebmKeepsAlpha) {
  const ambient::testing::Decoded d = decode(write(file("t.webm"), VideoFormat::WebM, true), "libvpx-vp9");
  EXPECT_EQ(d.alpha_mode, "1");
  EXPECT_EQ(d.decoded_pix_fmt, "yuva420p");
  ASSERT_EQ(static_cast<int>(d.frames.size()), kFrames);
  for (int i = 0; i < kFrames; ++i) EXPECT_LE(maxChannelDiff(d.frames[i], testFrame(i, true), 3), 12) << "frame " << i;
}

// ProRes 4444 in MOV keeps alpha; without it, ProRes 422 HQ
TEST_F(VideoFormats, MovIsProResWithAlphaWhenAsked) {
  const ambient::testing::Decoded t = decode(write(file("t.mov"), VideoFormat::Mov, true));
  EXPECT_EQ(t.codec, "prores");
  EXPECT_NE(t.decoded_pix_fmt.find("yuva444p"), std::string::npos) << t.decoded_pix_fmt;
  ASSERT_EQ(static_cast<int>(t.frames.size()), kFrames);
  for (int i = 0; i < kFrames; ++i) EXPECT_LE(maxChannelDiff(t.frames[i], testFrame(i, true), 3), 2) << "frame " << i;
  const ambient::testing::Decoded o = decode(write(file("o.mov"), VideoFormat::Mov, false));
  EXPECT_NE(o.decoded_pix_fmt.find("yuv422p"), std::string::npos) << o.decoded_pix_fmt;
  EXPECT_GT(ambient::image::compareImages(testFrame(3), o.frames[3]).psnr, 35.0);
}

// alpha where the format has none is refused before a file exists
TEST_F(VideoFormats, AlphaInGifOrMp4IsRefused) {
  VideoOptions o;
  o.width = kW, o.height = kH, o.alpha = true;
  EXPECT_THROW(ambient::output::makeVideoSink(file("a.gif"), VideoFormat::Gif, o), EncodeError);
  EXPECT_THROW(ambient::output::makeVideoSink(file("a.mp4"), VideoFormat::Mp4, o), EncodeError);
  EXPECT_EQ(entries(), 0);
}

// abort, or finish without frames, leaves nothing behind; odd sizes are refused for WebM
TEST_F(VideoFormats, NothingIsLeftWhenNoVideoIsMade) {
  for (VideoFormat f : {VideoFormat::Gif, VideoFormat::WebM, VideoFormat::Mov}) {
    VideoOptions o;
    o.width = kW, o.height = kH;
    auto sink = ambient::output::makeVideoSink(file("x"), f, o);
    sink->write(testFrame(0), 0);
    sink->abort();
    auto empty = ambient::output::makeVideoSink(file("y"), f, o);
    EXPECT_THROW(empty->finish(), EncodeError);
  }
  EXPECT_EQ(entries(), 0);
  VideoOptions odd;
  odd.width = kW + 1, odd.height = kH;
  EXPECT_THROW(ambient::output::makeVideoSink(file("odd.webm"), VideoFormat::WebM, odd), EncodeError);
  EXPECT_EQ(entries(), 0);
}

// the extension picks the format
TEST(VideoFormatOf, ByExtension) {
  using ambient::output::videoFormatOf;
  EXPECT_EQ(videoFormatOf("a/b.mp4"), VideoFormat::Mp4);
  EXPECT_EQ(videoFormatOf("b.gif"), VideoFormat::Gif);
  EXPECT_EQ(videoFormatOf("b.webm"), VideoFormat::WebM);
  EXPECT_EQ(videoFormatOf("b.mov"), VideoFormat::Mov);
  EXPECT_FALSE(videoFormatOf("b.png"));
  EXPECT_FALSE(videoFormatOf(".gif.png"));
}

}  // namespace
