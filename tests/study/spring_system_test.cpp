// The system interface's seam: a system registered from test code alone (spring_system.h)
// loads from a scene file, samples, animates, renders through the study layer's pipeline and
// matches its golden image.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <numbers>

#include "image/compare.h"
#include "image/png.h"
#include "scene/load_scene.h"
#include "scene/scene_error.h"
#include "spring_system.h"
#include "study/animation.h"
#include "study/errors.h"
#include "pipeline/pipeline.h"
#include "study/run_sampler.h"
#include "temp_dir_test.h"

namespace ambient {
namespace {

const std::string kScene = std::string(AMBIENT_SOURCE_DIR) + "/tests/study/spring.toml";
const std::string kGolden = std::string(AMBIENT_SOURCE_DIR) + "/tests/golden/spring_t0_4.png";

class SpringSystemTest : public testing::TempDirTest {
 protected:
  void SetUp() override {
    TempDirTest::SetUp();
    testing::registerSpringSystem();
  }
  // the pixel at world point (x, 0) of a frame drawn by SpringAnimation
  static const uint8_t* pixelAt(const image::Image& img, double x, double x0) {
    const int px = static_cast<int>(std::lround((x + 2 * x0) / (4 * x0) * img.width));
    return &img.rgba[(static_cast<size_t>(img.height / 2) * img.width + px) * 4];
  }
  static bool isMass(const uint8_t* p) { return p[0] > 180 && p[1] < 90 && p[2] < 60; }
};

TEST_F(SpringSystemTest, LoadsItsOwnSectionAndRejectsUnknownKeys) {
  const scene::SceneSpec spec = scene::loadScene(kScene);
  EXPECT_EQ(spec.system, "spring");
  EXPECT_DOUBLE_EQ(spec.modelAs<testing::SpringSpec>().k, 4.0);
  EXPECT_THROW(spec.beanie(), std::bad_any_cast);
  try {
    scene::loadScene(kScene, {"spring.stiffness=3"});
    FAIL() << "an unknown [spring] key was accepted";
  } catch (const scene::SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("stiffness"), std::string::npos) << e.what();
  }
}

TEST_F(SpringSystemTest, SamplesTheExactSolution) {
  const scene::SceneSpec spec = scene::loadScene(kScene, {"spring.k=9"});  // omega = 3 rad/s
  auto sampler = study::makeSampler(spec);
  const int x = sampler->column("x");
  std::vector<double> row;
  for (double t : {0.0, 0.3, 1.1}) {
    sampler->sample(t, row);
    EXPECT_NEAR(row[x], std::cos(3 * t), 1e-12) << "t = " << t;
  }
  EXPECT_THROW(sampler->column("theta1"), study::UsageError);
}

TEST_F(SpringSystemTest, DrawsTheMassWhereTheSolutionPutsIt) {
  const scene::SceneSpec spec = scene::loadScene(kScene);
  const study::Timeline tl = study::Timeline::of(spec);
  auto anim = study::makeAnimation(spec, tl, spec.render.width, spec.render.height);
  anim->prepare(tl.t_end);
  // half a period apart the mass is at +x0 then at -x0
  const double half_period = std::numbers::pi / 2;
  pipeline::writeStill(anim->frameAt(0), 0, file("t0.png"));
  pipeline::writeStill(anim->frameAt(half_period), 0, file("half.png"));
  const image::Image a = image::readPng(file("t0.png")), b = image::readPng(file("half.png"));
  ASSERT_EQ(a.width, 320);
  EXPECT_TRUE(isMass(pixelAt(a, 1.0, 1.0)));
  EXPECT_FALSE(isMass(pixelAt(a, -1.0, 1.0)));
  EXPECT_TRUE(isMass(pixelAt(b, -1.0, 1.0)));
  EXPECT_FALSE(isMass(pixelAt(b, 1.0, 1.0)));
}

TEST_F(SpringSystemTest, MatchesItsGolden) {
  const scene::SceneSpec spec = scene::loadScene(kScene);
  const study::Timeline tl = study::Timeline::of(spec);
  auto anim = study::makeAnimation(spec, tl, spec.render.width, spec.render.height);
  anim->prepare(tl.t_end);
  pipeline::writeStill(anim->frameAt(0.4), 0, file("actual.png"));
  if (std::getenv("AMBIENT_UPDATE_GOLDEN")) {
    std::filesystem::copy_file(file("actual.png"), kGolden, std::filesystem::copy_options::overwrite_existing);
    GTEST_SKIP() << "golden updated: " << kGolden << " (look at it before committing)";
  }
  const image::CompareResult r = image::compareImages(image::readPng(kGolden), image::readPng(file("actual.png")));
  EXPECT_TRUE(r.same_size);
  EXPECT_TRUE(r.pass) << r.fraction_failing << " of the pixels differ";
}

TEST_F(SpringSystemTest, RunsThroughThePipelineAndStopsWhenAsked) {
  const scene::SceneSpec spec = scene::loadScene(kScene);
  const study::Timeline tl = study::Timeline::of(spec);
  auto anim = study::makeAnimation(spec, tl, spec.render.width, spec.render.height);
  anim->prepare(tl.t_end);
  pipeline::PipelineJob job;
  job.path = file("frames") + "/";
  job.first = 2;
  job.last = 7;
  job.frameAt = [&](int i) { return anim->frameAt(tl.frameTime(i)); };
  long last_progress = 0;
  pipeline::PipelineHooks hooks;
  hooks.progress = [&](long n) { last_progress = n; };
  const pipeline::PipelineResult r = pipeline::runPipeline(spec.render, job, hooks);
  EXPECT_EQ(r.written, 5);
  EXPECT_FALSE(r.stopped);
  EXPECT_EQ(last_progress, 5);
  int files = 0;
  for (const auto& f : std::filesystem::directory_iterator(file("frames"))) files += f.path().extension() == ".png";
  EXPECT_EQ(files, 5);

  // a stop request ends the run early; the frames written so far stay
  auto again = study::makeAnimation(spec, tl, spec.render.width, spec.render.height);
  job.path = file("stopped") + "/";
  job.frameAt = [&](int i) { return again->frameAt(tl.frameTime(i)); };
  int asked = 0;
  hooks.stop = [&] { return ++asked > 2; };
  const pipeline::PipelineResult s = pipeline::runPipeline(spec.render, job, hooks);
  EXPECT_TRUE(s.stopped);
  EXPECT_EQ(s.written, 2);
}

}  // namespace
}  // namespace ambient
