// The system registry (study/system.h): every scene reaches its own system's run, sampler and
// animation; `ambient bench render --scene` simulates the scene's system (it once timed an
// empty beanie run for a vortex scene).
#include <gtest/gtest.h>

#include "bench/bench_suite.h"
#include "scene/load_scene.h"
#include "scene/scene_error.h"
#include "sim/vortex_system.h"
#include "study/errors.h"
#include "study/system.h"
#include "temp_dir_test.h"

namespace ambient {
namespace {

const std::string kScenes = std::string(AMBIENT_SOURCE_DIR) + "/scenes/";

TEST(SystemRegistry, EachSceneReachesItsOwnSystem) {
  const scene::SceneSpec beanie = scene::loadScene(kScenes + "beanie_passive.toml");
  const scene::SceneSpec vortex = scene::loadScene(kScenes + "fig5_4_impact_flow.toml");
  EXPECT_EQ(study::systemOf(beanie).sections.name, "beanie");
  EXPECT_EQ(study::systemOf(vortex).sections.name, "vortex");
  // the vortex sampler's columns, the beanie sampler's columns
  EXPECT_NO_THROW(study::systemOf(vortex).sampler(vortex)->column("min_gap"));
  EXPECT_NO_THROW(study::systemOf(beanie).sampler(beanie)->column("J_RW1"));
  EXPECT_THROW(study::systemOf(vortex).sampler(vortex)->column("J_RW1"), study::UsageError);
  // each system measures its own sweep metrics (the vortex one: vortex_metric_test.cpp)
  EXPECT_TRUE(study::systemOf(beanie).metric);
  EXPECT_TRUE(study::systemOf(vortex).metric);
}

class SystemSceneTest : public testing::TempDirTest {};

TEST_F(SystemSceneTest, AnUnknownSystemIsRefusedWithTheKnownNames) {
  const std::string path = file("bad.toml");
  std::FILE* f = std::fopen(path.c_str(), "w");
  std::fputs("[scene]\nsystem = \"pendulum\"\n", f);
  std::fclose(f);
  try {
    scene::loadScene(path);
    FAIL() << "an unknown system was accepted";
  } catch (const scene::SceneError& e) {
    const std::string why = e.what();
    EXPECT_NE(why.find("pendulum"), std::string::npos) << why;
    EXPECT_NE(why.find("vortex"), std::string::npos) << why;
  }
}

TEST(BenchStages, SimulatesTheScenesOwnSystem) {
  // the same grid by hand on the vortex model: the bench's stage must cost exactly that
  const scene::SceneSpec spec = scene::loadScene(kScenes + "fig5_4_impact_flow.toml", {"simulate.t_end=2"});
  const study::Timeline tl = study::Timeline::of(spec);
  const int frames = 10;
  sim::VortexRun run(spec.vortex(), spec.simulate.integrator());
  for (long k = 0; k <= static_cast<long>(frames - 1) * tl.substeps; ++k) ASSERT_TRUE(run.advanceTo(tl.sampleTime(k)));
  ASSERT_GT(run.rhsEvaluations(), 0);
  EXPECT_EQ(bench::simulateFrames(spec, tl, frames), run.rhsEvaluations());
}

}  // namespace
}  // namespace ambient
