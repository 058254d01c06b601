// The MP4 sink, checked by decoding its output with libavformat/libavcodec: codec, pixel
// format, size, colour tags, frame count, faststart layout, and decoded pixels against the
// source frames (PSNR). Never compares encoded bytes.
#include <gtest/gtest.h>

#include "temp_dir_test.h"
#include <unistd.h>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libswscale/swscale.h>
}

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "image/compare.h"
#include "output/mp4_sink.h"
#include "bench/x264_bench.h"
#include "video_decode.h"

namespace fs = std::filesystem;
using ambient::image::Image;
using ambient::output::EncodeError;
using ambient::output::Mp4Options;
using namespace ambient::testing;

namespace {

constexpr int kW = 320, kH = 240;

// white, three fixed colour patches (to catch a wrong YUV matrix) and a moving dark square
Image sourceFrame(int k) {
  Image im(kW, kH);
  for (int y = 0; y < kH; ++y) {
    for (int x = 0; x < kW; ++x) {
      uint8_t* p = im.pixel(x, y);
      p[0] = p[1] = p[2] = 255, p[3] = 255;
      const int patch = y >= 180 && y < 220 ? (x - 40) / 60 : -1;
      if (x >= 40 && patch >= 0 && patch < 3 && (x - 40) % 60 < 40) {
        const uint8_t colours[3][3] = {{220, 30, 30}, {30, 180, 60}, {40, 60, 200}};
        p[0] = colours[patch][0], p[1] = colours[patch][1], p[2] = colours[patch][2];
      }
    }
  }
  for (int y = 40 + 2 * k; y < 80 + 2 * k; ++y) {
    for (int x = 10 + 5 * k; x < 50 + 5 * k && x < kW; ++x) {
      uint8_t* p = im.pixel(x, y);
      p[0] = 30, p[1] = 40, p[2] = 110;
    }
  }
  return im;
}

class Mp4SinkTest : public ambient::testing::TempDirTest {
 protected:

  static Mp4Options options() {
    Mp4Options o;
    o.width = kW, o.height = kH, o.fps = 30, o.queue_frames = 2;
    return o;
  }
  void encode(const std::string& path, int frames) {
    auto sink = ambient::output::makeMp4Sink(path, options());
    for (int k = 0; k < frames; ++k) sink->write(sourceFrame(k), k);
    sink->finish();
    EXPECT_EQ(sink->stats().frames, frames);
  }
};

}  // namespace

TEST_F(Mp4SinkTest, ProducesTaggedH264WithEveryFrame) {
  encode(file("a.mp4"), 45);
  EXPECT_EQ(entries(), 1);  // the video only: the temporary file was renamed

  const Decoded d = decodeVideo(file("a.mp4"));
  EXPECT_EQ(d.codec, "h264");
  EXPECT_EQ(d.pix_fmt, AV_PIX_FMT_YUV420P);
  EXPECT_EQ(d.width, kW);
  EXPECT_EQ(d.height, kH);
  EXPECT_EQ(d.primaries, AVCOL_PRI_BT709);
  EXPECT_EQ(d.trc, AVCOL_TRC_BT709);
  EXPECT_EQ(d.space, AVCOL_SPC_BT709);
  EXPECT_EQ(d.range, AVCOL_RANGE_MPEG);
  EXPECT_EQ(d.stream_frames, 45);
  EXPECT_EQ(d.frames.size(), 45u);
  EXPECT_NEAR(d.duration_s, 1.5, 0.05);
}

TEST_F(Mp4SinkTest, IndexPrecedesDataForFaststart) {
  encode(file("a.mp4"), 10);
  const std::vector<std::string> boxes = topLevelBoxes(file("a.mp4"));
  const auto moov = std::find(boxes.begin(), boxes.end(), "moov");
  const auto mdat = std::find(boxes.begin(), boxes.end(), "mdat");
  ASSERT_NE(moov, boxes.end());
  ASSERT_NE(mdat, boxes.end());
  EXPECT_LT(moov - boxes.begin(), mdat - boxes.begin());
}

TEST_F(Mp4SinkTest, DecodedFramesMatchSource) {
  encode(file("a.mp4"), 45);
  const Decoded d = decodeVideo(file("a.mp4"));
  ASSERT_EQ(d.frames.size(), 45u);
  for (int k : {0, 20, 44}) {
    const ambient::image::CompareResult r = compareImages(sourceFrame(k), d.frames[k]);
    EXPECT_GT(r.psnr, 35.0) << "frame " << k << ": " << describe(r);
  }

  // the colour patches come back with their colour: a BT.601/709 mix-up shifts them by >10
  const Image& f = d.frames[20];
  const int centres[3][2] = {{60, 200}, {120, 200}, {180, 200}};
  const int colours[3][3] = {{220, 30, 30}, {30, 180, 60}, {40, 60, 200}};
  for (int i = 0; i < 3; ++i) {
    const uint8_t* p = f.pixel(centres[i][0], centres[i][1]);
    for (int c = 0; c < 3; ++c)
      EXPECT_NEAR(p[c], colours[i][c], 4) << "patch " << i << " channel " << c;
  }
}

TEST_F(Mp4SinkTest, SubmittedFramesAreEncodedAndTheirBuffersComeBack) {
  // submit() converts and keeps the image; spare() gives it back, so a render of any length
  // draws into one image
  auto sink = ambient::output::makeMp4Sink(file("moved.mp4"), options());
  EXPECT_TRUE(sink->spare().rgba.empty());  // nothing submitted yet
  int reused = 0;
  for (int k = 0; k < 30; ++k) {
    Image img = sink->spare();
    if (!img.rgba.empty()) {
      ++reused;
      EXPECT_EQ(img.width, kW);
      EXPECT_EQ(img.height, kH);
    }
    img = sourceFrame(k);
    sink->submit(std::move(img), k);
  }
  sink->finish();
  EXPECT_GT(reused, 0);
  EXPECT_THROW(sink->submit(sourceFrame(0), 30), EncodeError);  // finished
  const Decoded d = decodeVideo(file("moved.mp4"));
  ASSERT_EQ(d.frames.size(), 30u);
  for (int k : {0, 17, 29})
    EXPECT_GT(compareImages(sourceFrame(k), d.frames[k]).psnr, 35.0) << "frame " << k;
}

// frame k handed over as bands of `band` rows (the last one shorter), as a video render does
void writeInBands(ambient::output::Mp4Sink& sink, const Image& im, int index, int band) {
  sink.beginFrame(index);
  for (int y0 = 0; y0 < im.height; y0 += band)
    sink.writeRows(im.pixel(0, y0), y0, std::min(band, im.height - y0));
  sink.endFrame();
}

TEST_F(Mp4SinkTest, FramesInBandsGiveTheSameVideoAsWholeFrames) {
  encode(file("whole.mp4"), 20);
  auto sink = ambient::output::makeMp4Sink(file("bands.mp4"), options());
  for (int k = 0; k < 20; ++k) writeInBands(*sink, sourceFrame(k), k, 32);  // 7 x 32 + 16 rows
  sink->finish();
  EXPECT_EQ(sink->stats().frames, 20);
  const Decoded whole = decodeVideo(file("whole.mp4")), bands = decodeVideo(file("bands.mp4"));
  ASSERT_EQ(bands.frames.size(), 20u);
  ASSERT_EQ(whole.frames.size(), 20u);
  for (int k = 0; k < 20; ++k)
    ASSERT_EQ(bands.frames[k].rgba, whole.frames[k].rgba) << "frame " << k;
}

TEST_F(Mp4SinkTest, BandsOutOfOrderOddOrIncompleteThrow) {
  auto sink = ambient::output::makeMp4Sink(file("a.mp4"), options());
  const Image im = sourceFrame(0);
  EXPECT_THROW(sink->writeRows(im.pixel(0, 0), 0, 32), EncodeError);  // no frame begun
  EXPECT_THROW(sink->endFrame(), EncodeError);
  sink->beginFrame(0);
  EXPECT_THROW(sink->beginFrame(1), EncodeError);                      // frame 0 not ended
  EXPECT_THROW(sink->writeRows(im.pixel(0, 32), 32, 32), EncodeError);  // skips rows 0..31
  EXPECT_THROW(sink->writeRows(im.pixel(0, 0), 0, 31), EncodeError);    // odd row count
  sink->writeRows(im.pixel(0, 0), 0, 32);
  EXPECT_THROW(sink->writeRows(im.pixel(0, 32), 32, kH), EncodeError);  // past the bottom
  EXPECT_THROW(sink->endFrame(), EncodeError);                          // 32 of 240 rows
  sink->writeRows(im.pixel(0, 32), 32, kH - 32);
  sink->endFrame();
  EXPECT_THROW(sink->beginFrame(0), EncodeError);  // the index must increase
  writeInBands(*sink, sourceFrame(1), 1, 48);
  sink->finish();
  const Decoded d = decodeVideo(file("a.mp4"));
  ASSERT_EQ(d.frames.size(), 2u);
  EXPECT_GT(compareImages(sourceFrame(1), d.frames[1]).psnr, 35.0);
}

TEST_F(Mp4SinkTest, FinishingEarlyGivesShorterValidVideo) {
  // as after Ctrl-C: the producer stops and the sink is finished after 12 frames
  encode(file("short.mp4"), 12);
  const Decoded d = decodeVideo(file("short.mp4"));
  EXPECT_EQ(d.frames.size(), 12u);
  EXPECT_EQ(d.stream_frames, 12);
  EXPECT_NEAR(d.duration_s, 0.4, 0.05);
  EXPECT_GT(compareImages(sourceFrame(11), d.frames.back()).psnr, 35.0);
}

TEST_F(Mp4SinkTest, OddOrBadSettingsThrow) {
  Mp4Options o = options();
  o.width = 321;
  EXPECT_THROW(ambient::output::makeMp4Sink(file("odd.mp4"), o), EncodeError);
  o = options();
  o.height = 239;
  EXPECT_THROW(ambient::output::makeMp4Sink(file("odd.mp4"), o), EncodeError);
  o = options();
  o.preset = "warp-speed";
  EXPECT_THROW(ambient::output::makeMp4Sink(file("bad.mp4"), o), EncodeError);
  EXPECT_EQ(entries(), 0);
}

TEST_F(Mp4SinkTest, AbortLeavesNoFiles) {
  {
    auto sink = ambient::output::makeMp4Sink(file("a.mp4"), options());
    for (int k = 0; k < 10; ++k) sink->write(sourceFrame(k), k);
    EXPECT_EQ(entries(), 1);  // the temporary file exists meanwhile
    sink->abort();
    sink->abort();  // harmless twice
  }
  {
    // destroyed without finish(): same as abort
    auto sink = ambient::output::makeMp4Sink(file("b.mp4"), options());
    sink->write(sourceFrame(0), 0);
  }
  EXPECT_EQ(entries(), 0);
}

TEST_F(Mp4SinkTest, WrongFrameSizeOrNoFramesThrow) {
  auto sink = ambient::output::makeMp4Sink(file("a.mp4"), options());
  EXPECT_THROW(sink->write(Image(kW, kH + 2), 0), EncodeError);
  EXPECT_THROW(sink->finish(), EncodeError);  // nothing was written
  EXPECT_EQ(entries(), 0);
}

TEST_F(Mp4SinkTest, MissingDirectoryThrowsNamingPath) {
  const std::string path = file("gone/a.mp4");
  try {
    ambient::output::makeMp4Sink(path, options());
    FAIL() << "expected EncodeError";
  } catch (const EncodeError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
}

TEST_F(Mp4SinkTest, DirectoryRemovedDuringEncodingSurfacesAsEncodeError) {
  fs::create_directories(dir_ / "out");
  const std::string path = file("out/a.mp4");
  auto sink = ambient::output::makeMp4Sink(path, options());
  for (int k = 0; k < 5; ++k) sink->write(sourceFrame(k), k);
  fs::remove_all(dir_ / "out");

  // the error comes from a later write() or at the latest from finish()
  bool thrown = false;
  try {
    for (int k = 5; k < 20; ++k) sink->write(sourceFrame(k), k);
    sink->finish();
  } catch (const EncodeError& e) {
    thrown = true;
  }
  EXPECT_TRUE(thrown);
  EXPECT_THROW(sink->finish(), EncodeError);  // finishing again repeats the failure
  EXPECT_FALSE(fs::exists(path));
  EXPECT_EQ(entries(), 0);
}

TEST_F(Mp4SinkTest, X264BenchmarkEncodesEveryAddedFrame) {
  // the benchmark's contract: one packet per added frame, a rate, and clear refusals
  ambient::output::X264Bench bench({kW, kH, 30, 20, "veryfast"});
  EXPECT_THROW(bench.run(), EncodeError);  // nothing added yet
  for (int k = 0; k < 10; ++k) bench.add(sourceFrame(k));
  const ambient::output::X264BenchResult r = bench.run();
  EXPECT_EQ(r.frames, 10);
  EXPECT_GT(r.fps, 0.0);
  EXPECT_TRUE(std::isfinite(r.fps));
  EXPECT_GE(r.cpu_percent, 0.0);
  EXPECT_THROW(bench.add(ambient::image::Image(kW + 2, kH)), EncodeError);  // wrong size
  ambient::output::X264Bench odd({kW + 1, kH, 30, 20, "veryfast"});
  odd.add(ambient::image::Image(kW + 1, kH));
  EXPECT_THROW(odd.run(), EncodeError);  // x264 needs even sizes
}
