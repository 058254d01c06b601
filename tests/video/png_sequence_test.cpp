// PNG sinks: the parallel sequence (names, contents, no temp files, errors, abort) and the
// single still.
#include <gtest/gtest.h>

#include "temp_dir_test.h"
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "image/atomic_file.h"
#include "image/png.h"
#include "output/png_sink.h"

namespace fs = std::filesystem;
using ambient::image::Image;
using ambient::image::PngLevel;
using ambient::output::EncodeError;

namespace {

Image randomImage(int w, int h, unsigned seed) {
  Image im(w, h);
  std::mt19937 rng(seed);
  for (auto& b : im.rgba) b = static_cast<uint8_t>(rng());
  return im;
}

std::vector<std::string> namesIn(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

using PngSinkTest = ambient::testing::TempDirTest;

}  // namespace

TEST_F(PngSinkTest, SequenceWritesEveryFrameIdentically) {
  // nested directory that does not exist yet; 3 workers and 13 frames, more than the queue holds
  const fs::path out = dir_ / "a" / "b";
  std::vector<Image> frames;
  for (unsigned k = 0; k < 13; ++k) frames.push_back(randomImage(48 + int(k), 32, k));
  auto sink = ambient::output::makePngSequenceSink(out.string(), PngLevel::Fast, 3);
  for (int k = 0; k < 13; ++k) sink->write(frames[size_t(k)], k);
  sink->finish();

  // exactly frame_00000.png .. frame_00012.png, and nothing hidden
  const std::vector<std::string> names = namesIn(out);
  ASSERT_EQ(names.size(), 13u);
  for (int k = 0; k < 13; ++k) {
    EXPECT_EQ(names[size_t(k)], ambient::output::formatFrameName("frame_%05d.png", k));
    const Image back = ambient::image::readPng((out / names[size_t(k)]).string());
    EXPECT_EQ(back.width, frames[size_t(k)].width);
    EXPECT_EQ(back.rgba, frames[size_t(k)].rgba) << names[size_t(k)];
  }
  EXPECT_EQ(names.front(), "frame_00000.png");
  EXPECT_EQ(ambient::image::liveTempFileCount(), 0);
}

TEST_F(PngSinkTest, PatternFormatting) {
  using ambient::output::formatFrameName;
  EXPECT_EQ(formatFrameName("frame_%05d.png", 42), "frame_00042.png");
  EXPECT_EQ(formatFrameName("%d.png", 7), "7.png");
  EXPECT_EQ(formatFrameName("x%3d_100%%.png", 5), "x  5_100%.png");
  EXPECT_EQ(formatFrameName("f%02d.png", 123), "f123.png");
  EXPECT_THROW(formatFrameName("frame.png", 1), EncodeError);
  EXPECT_THROW(formatFrameName("%d_%d.png", 1), EncodeError);
  EXPECT_THROW(formatFrameName("%s.png", 1), EncodeError);
  EXPECT_THROW(ambient::output::makePngSequenceSink((dir_ / "p").string(), PngLevel::Fast, 2, "%x"),
               EncodeError);
  EXPECT_FALSE(fs::exists(dir_ / "p"));  // validated before creating anything
}

TEST_F(PngSinkTest, CustomPatternAndSmallLevel) {
  auto sink =
      ambient::output::makePngSequenceSink(dir_.string(), PngLevel::Small, 1, "img%03d.png");
  const Image im = randomImage(10, 10, 9);
  sink->write(im, 3);
  sink->write(im, 4);
  sink->finish();
  sink->finish();  // a no-op
  EXPECT_EQ(namesIn(dir_), (std::vector<std::string>{"img003.png", "img004.png"}));
}

TEST_F(PngSinkTest, AbortKeepsFinishedFramesAndNoTempFiles) {
  auto sink = ambient::output::makePngSequenceSink(dir_.string(), PngLevel::Fast, 2);
  for (int k = 0; k < 8; ++k) sink->write(randomImage(200, 100, unsigned(k)), k);
  sink->abort();
  EXPECT_THROW(sink->write(randomImage(4, 4, 1), 9), EncodeError);

  // whatever was finished is complete and readable; no hidden temporary names
  for (const std::string& name : namesIn(dir_)) {
    EXPECT_NE(name[0], '.') << name;
    EXPECT_NO_THROW(ambient::image::readPng((dir_ / name).string())) << name;
  }
  EXPECT_LE(namesIn(dir_).size(), 8u);
}

TEST_F(PngSinkTest, WriteErrorSurfacesAsEncodeError) {
  // the output directory disappears: a worker fails, a later write() or finish() reports it
  const fs::path out = dir_ / "out";
  auto sink = ambient::output::makePngSequenceSink(out.string(), PngLevel::Fast, 2);
  fs::remove_all(out);
  bool thrown = false;
  try {
    for (int k = 0; k < 20; ++k) sink->write(randomImage(16, 16, 1), k);
    sink->finish();
  } catch (const EncodeError& e) {
    thrown = true;
    EXPECT_NE(std::string(e.what()).find(out.string()), std::string::npos) << e.what();
  }
  EXPECT_TRUE(thrown);
}

TEST_F(PngSinkTest, StillSinkWritesOneFrameOnFinish) {
  const std::string path = (dir_ / "still.png").string();
  const Image im = randomImage(30, 20, 4);
  auto sink = ambient::output::makePngSink(path);
  sink->write(im, 0);
  EXPECT_FALSE(fs::exists(path));
  EXPECT_THROW(sink->write(im, 1), EncodeError);  // a still takes one frame
  sink->finish();
  EXPECT_EQ(ambient::image::readPng(path).rgba, im.rgba);
  EXPECT_EQ(namesIn(dir_).size(), 1u);

  // aborted: nothing; finished without a frame: an error
  auto aborted = ambient::output::makePngSink((dir_ / "aborted.png").string());
  aborted->write(im, 0);
  aborted->abort();
  EXPECT_FALSE(fs::exists(dir_ / "aborted.png"));
  auto empty = ambient::output::makePngSink((dir_ / "empty.png").string());
  EXPECT_THROW(empty->finish(), EncodeError);
  EXPECT_EQ(namesIn(dir_).size(), 1u);
}
