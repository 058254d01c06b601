// The Chaplygin sleigh (src/systems/sleigh/): its physics (energy kept, straightening out, a
// push's impulse), its scene (layers of its own, a timed event, a sweep) and its pictures.
#include <gtest/gtest.h>

#include <cmath>

#include "scene/load_scene.h"
#include "scene/scene_error.h"
#include "study/animation.h"
#include "study/metric.h"
#include "study/system.h"
#include "study/timeline.h"
#include "systems/sleigh/sleigh_model.h"

namespace ambient {
namespace {

const std::string kScene = std::string(AMBIENT_SOURCE_DIR) + "/scenes/sleigh.toml";

TEST(Sleigh, UnforcedItKeepsItsEnergyAndStraightensOut) {
  sleigh::SleighSpec p;  // m = 1, I = 0.1, b = 0.5, v0 = 0.2, ω0 = 2
  sleigh::SleighRun run(p);
  const double e0 = run.energy();
  ASSERT_NEAR(e0, 0.5 * 0.2 * 0.2 + 0.5 * (0.1 + 0.25) * 4, 1e-15);  // J
  ASSERT_TRUE(run.advanceTo(40));
  EXPECT_NEAR(run.energy(), e0, 1e-9 * e0);
  // ω → 0 and all the energy in the forward speed: v → √(2E/m)
  EXPECT_NEAR(run.state()[4], 0, 1e-3);
  EXPECT_NEAR(run.state()[3], std::sqrt(2 * e0 / p.m), 1e-4);
}

TEST(Sleigh, APushAlongTheHeadingAddsItsImpulse) {
  // going straight (ω = 0): a force F e1 over d seconds adds F d / m to v, and no turn
  sleigh::SleighSpec p;
  p.omega0 = 0;
  p.pushes.push_back({1.0, 0.5, 2.0, 0.0});  // t, duration (s), fx, fy (N)
  sleigh::SleighRun run(p);
  ASSERT_TRUE(run.advanceTo(3));
  EXPECT_NEAR(run.state()[3], 0.2 + 2.0 * 0.5 / p.m, 1e-9);
  EXPECT_NEAR(run.state()[4], 0, 1e-12);
  EXPECT_NEAR(run.state()[0], 0.2 * 1 + (0.2 * 0.5 + 0.5 * 2 * 0.25) + 1.2 * 1.5, 1e-6);  // m
}

TEST(Sleigh, ItsSceneReadsItsEventAndSweepsItsMetric) {
  const scene::SceneDocument doc(kScene);
  const scene::SceneSpec spec = doc.spec();
  ASSERT_EQ(spec.system, "sleigh");
  ASSERT_EQ(spec.modelAs<sleigh::SleighSpec>().pushes.size(), 1u);
  EXPECT_TRUE(spec.view.layers.has("track"));
  // a sleigh released straight at v0, unpushed, keeps v0: its mean speed
  const scene::SceneSpec straight = scene::SceneDocument::fromText(
      "straight.toml", "[scene]\nsystem = \"sleigh\"\n[sleigh]\nomega0 = 0.0\n[simulate]\nt_end = 5.0\n"
                       "[sweep]\nparameter = \"sleigh.v0\"\nvalues = [0.2]\n").spec();
  EXPECT_NEAR(study::evaluateMetric(straight)[0], 0.2, 1e-9);
  // turning faster at the start stores more energy, which ends up in the forward speed
  const double slow = study::evaluateMetric(study::sweepPointSpec(doc, {}, spec.sweep, 1.0))[0];
  const double fast = study::evaluateMetric(study::sweepPointSpec(doc, {}, spec.sweep, 4.0))[0];
  EXPECT_GT(fast, slow);
}

TEST(Sleigh, ALayerOfItsOwnIsDrawnAndAnotherSystemsIsRefused) {
  // "track" drawn adds the path; without it the frame has only the sleigh
  const scene::SceneSpec both = scene::loadScene(kScene);
  const scene::SceneSpec body = scene::loadScene(kScene, {"view.layers=[\"body\"]"});
  const auto items = [](const scene::SceneSpec& s) {
    auto a = study::makeAnimation(s, study::Timeline::of(s), 64, 36);
    a->prepare(s.simulate.t_end);
    return a->frameAt(5).panels.at(0).items.size();
  };
  EXPECT_EQ(items(both), items(body) + 1);
  EXPECT_THROW(scene::loadScene(kScene, {"view.layers=[\"platform\"]"}), scene::SceneError);
  // a beanie's force target is not a key of the sleigh's force
  EXPECT_THROW(scene::loadScene(kScene, {"event+={kind = \"force\", t = 1.0, duration = 1.0, target = \"beanie\"}"}),
               scene::SceneError);
}

}  // namespace
}  // namespace ambient
