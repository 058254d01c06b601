// The whole pipeline as a user runs it: `ambient render` to MP4 and to a PNG still, then the
// MP4 reopened with libavformat: codec, pixel format, size, frame count, colour tags, and one
// decoded frame against the still of the same simulated time (PSNR).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "image/compare.h"
#include "image/png.h"
#include "video_decode.h"

namespace fs = std::filesystem;
using namespace ambient::testing;

namespace {

const std::string kAmbient = std::string(AMBIENT_BINARY_DIR) + "/ambient";
const std::string kScene = std::string(AMBIENT_SOURCE_DIR) + "/scenes/beanie_passive.toml";

int run(const std::string& args) { return std::system((kAmbient + " " + args + " -q").c_str()); }

class PipelineVideo : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("ambient_pipeline_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

}  // namespace

TEST_F(PipelineVideo, Mp4MatchesTheStillOfTheSameTime) {
  // 3 s of video at 10 fps for 30 simulated seconds: 31 frames, frame k at t = k s
  const std::string common = kScene + " --width 320 --height 180 --fps 10 --set render.duration=3";
  const std::string mp4 = (dir_ / "v.mp4").string(), png = (dir_ / "s.png").string();
  ASSERT_EQ(run("render " + common + " -o " + mp4), 0);
  ASSERT_EQ(run("render " + common + " --at 17 -o " + png), 0);

  const Decoded d = decodeVideo(mp4);
  EXPECT_EQ(d.codec, "h264");
  EXPECT_EQ(d.pix_fmt, AV_PIX_FMT_YUV420P);
  EXPECT_EQ(d.width, 320);
  EXPECT_EQ(d.height, 180);
  EXPECT_EQ(d.space, AVCOL_SPC_BT709);
  EXPECT_EQ(d.stream_frames, 31);
  ASSERT_EQ(d.frames.size(), 31u);
  EXPECT_EQ(topLevelBoxes(mp4)[1], "moov");  // ftyp, moov, ..., mdat: faststart

  // frame 17 shows t = 17 s: it must match the still up to H.264's loss
  const ambient::image::Image still = ambient::image::readPng(png);
  const auto same = ambient::image::compareImages(still, d.frames[17], {255, 1.0});
  EXPECT_GT(same.psnr, 30.0) << ambient::image::describe(same);
  // and differ clearly from a frame at another time (the comparison can fail)
  const auto other = ambient::image::compareImages(still, d.frames[3], {255, 1.0});
  EXPECT_LT(other.psnr, same.psnr - 3) << ambient::image::describe(other);
}

TEST_F(PipelineVideo, OddSizeIsRoundedUpToEven) {
  const std::string mp4 = (dir_ / "odd.mp4").string();
  ASSERT_EQ(run("render " + kScene + " --width 161 --height 91 --fps 5 --set render.duration=1 -o " + mp4), 0);
  const Decoded d = decodeVideo(mp4);
  EXPECT_EQ(d.width, 162);
  EXPECT_EQ(d.height, 92);
  EXPECT_EQ(d.frames.size(), 6u);
}

TEST_F(PipelineVideo, PartialFrameRangeGivesThatManyFrames) {
  const std::string mp4 = (dir_ / "part.mp4").string();
  ASSERT_EQ(run("render " + kScene + " --width 160 --height 90 --fps 10 --set render.duration=3 --frames 5:12 -o " + mp4), 0);
  EXPECT_EQ(decodeVideo(mp4).frames.size(), 7u);
}
