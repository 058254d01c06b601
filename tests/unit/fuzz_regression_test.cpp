// Every input the fuzz targets once crashed on (tests/fuzz/regressions/) and every seed
// (tests/fuzz/corpus/) run through the targets' own bodies: each ends in a valid result or the
// clean error (SceneError, ImageError), never another exception or a crash. See
// docs/testing.md, "Fuzzing".
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "fuzz/fuzz_inputs.h"
#include "fuzz/png_input.h"
#include "fuzz/scene_events_input.h"
#include "fuzz/scene_input.h"

namespace fs = std::filesystem;
using ambient::fuzz::bytesOf;
using ambient::fuzz::inputsOf;

namespace {

const fs::path kFuzz = ambient::fuzz::fuzzDir();

}  // namespace

TEST(FuzzRegressions, SceneInputsLoadOrFailCleanly) {
  const std::vector<fs::path> files = inputsOf("scene");
  ASSERT_GE(files.size(), 3u) << "the committed scene seeds are missing";
  for (const fs::path& f : files)
    EXPECT_NO_THROW(ambient::fuzz::loadSceneInput(bytesOf(f))) << f;
}

TEST(FuzzRegressions, SceneEventInputsRunOrFailCleanly) {
  const std::vector<fs::path> files = inputsOf("scene_events");
  ASSERT_GE(files.size(), 3u) << "the committed scene_events seeds are missing";
  for (const fs::path& f : files) EXPECT_NO_THROW(ambient::fuzz::runSceneEvents(bytesOf(f))) << f;
}

// the event seeds load with their events (an appended one included) and run to the end
TEST(FuzzRegressions, SceneEventSeedsHoldTheirEvents) {
  const ambient::fuzz::SceneInput in =
      ambient::fuzz::splitSceneInput(bytesOf(kFuzz / "corpus" / "scene_events" / "beanie_forces.toml"));
  const auto spec = ambient::scene::SceneDocument::fromText("seed.toml", in.toml).spec(in.overrides);
  ASSERT_EQ(spec.beanie().forces.size(), 3u);
  EXPECT_EQ(spec.beanie().forces[0].fx, 0.5);
  EXPECT_EQ(spec.beanie().forces[2].beanie, 1);
  ambient::sim::BeanieRun run(spec.beanie(), spec.simulate.integrator());
  EXPECT_TRUE(run.advanceTo(spec.simulate.t_end)) << run.status().message;
}

TEST(FuzzRegressions, PngInputsDecodeOrFailCleanly) {
  const std::vector<fs::path> files = inputsOf("png");
  ASSERT_GE(files.size(), 5u) << "the committed PNG seeds are missing";
  for (const fs::path& f : files) {
    const std::string bytes = bytesOf(f);
    EXPECT_NO_THROW(ambient::fuzz::decodePngInput(reinterpret_cast<const uint8_t*>(bytes.data()),
                                                   bytes.size()))
        << f;
  }
}

// the seeds mean what they say: their "#set" lines are overrides that take effect
TEST(FuzzRegressions, SceneSeedOverridesApply) {
  const std::string text = bytesOf(kFuzz / "corpus" / "scene" / "overrides_beanie.toml");
  const ambient::fuzz::SceneInput in = ambient::fuzz::splitSceneInput(text);
  ASSERT_EQ(in.overrides.size(), 3u);
  EXPECT_EQ(in.overrides[0], "platform.M=2.5");
  const auto spec = ambient::scene::SceneDocument::fromText("seed.toml", in.toml).spec(in.overrides);
  EXPECT_EQ(spec.beanie().platform.M, 2.5);
  EXPECT_EQ(spec.render.duration, 3.0);
  // the failing seed fails as a SceneError naming the first bad option
  const ambient::fuzz::SceneInput bad =
      ambient::fuzz::splitSceneInput(bytesOf(kFuzz / "corpus" / "scene" / "overrides_bad.toml"));
  try {
    (void)ambient::scene::SceneDocument::fromText("bad.toml", bad.toml).spec(bad.overrides);
    FAIL() << "expected a SceneError";
  } catch (const ambient::scene::SceneError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("--set M=2: ", 0), 0u) << e.what();
  }
}

// the PNG seeds cover the colour types and depths libpng converts (each decodes to RGBA)
TEST(FuzzRegressions, PngSeedsDecode) {
  for (const char* name : {"gray1.png", "gray16.png", "grayalpha8.png", "palette.png", "rgb8.png",
                           "rgba16.png", "interlaced_rgb16.png"}) {
    const std::string bytes = bytesOf(kFuzz / "corpus" / "png" / name);
    const auto im = ambient::image::decodePng(reinterpret_cast<const uint8_t*>(bytes.data()),
                                              bytes.size(), name);
    EXPECT_FALSE(im.empty()) << name;
    EXPECT_EQ(im.rgba.size(), size_t(im.width) * im.height * 4) << name;
  }
}

// the CRC repair gives a mutated chunk a valid CRC, so libpng parses it instead of refusing it
TEST(FuzzRegressions, PngCrcRepairMakesAMutatedFileReadable) {
  std::string bytes = bytesOf(kFuzz / "corpus" / "png" / "rgb8.png");
  const auto* data = reinterpret_cast<const uint8_t*>(bytes.data());
  bytes[29] ^= 0x55;  // the IHDR chunk's CRC (bytes 29-32) broken: libpng refuses the file
  EXPECT_THROW(ambient::image::decodePng(data, bytes.size(), "broken"), ambient::image::ImageError);
  const std::vector<uint8_t> fixed = ambient::fuzz::withChunkCrcsFixed(data, bytes.size());
  EXPECT_EQ(ambient::image::decodePng(fixed.data(), fixed.size(), "fixed").width, 5);
}
