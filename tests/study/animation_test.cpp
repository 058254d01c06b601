// Animations draw from the history of their run: the frame at t is the same whatever was asked
// before it (forward play, a jump back, a time between trail samples), so a viewer can scrub.
#include <gtest/gtest.h>

#include "image/compare.h"
#include "render/offscreen_renderer.h"
#include "scene/load_scene.h"
#include "study/animation.h"

namespace ambient {
namespace {

const std::string kScenes = std::string(AMBIENT_SOURCE_DIR) + "/scenes/";

// every pixel of two frames equal
void expectSamePicture(const viz::Frame& a, const viz::Frame& b, const std::string& what) {
  render::OffscreenRenderer renderer({a.width, a.height, 0});
  const image::Image ia = renderer.draw(a);
  const image::Image ib = renderer.draw(b);
  image::CompareOptions exact;
  exact.max_abs = 0;
  exact.max_fraction = 0;
  const image::CompareResult r = image::compareImages(ia, ib, exact);
  EXPECT_TRUE(r.pass) << what << ": " << r.fraction_failing << " of the pixels differ";
}

void checkOrderDoesNotMatter(const std::string& scene, const std::vector<std::string>& sets) {
  const scene::SceneSpec spec = scene::loadScene(kScenes + scene, sets);
  const study::Timeline tl = study::Timeline::of(spec);
  const double t1 = tl.frameTime(tl.frames / 3), t2 = tl.frameTime(2 * tl.frames / 3);
  const double between = 0.5 * (tl.sampleTime(7) + tl.sampleTime(8));  // off the trail grid
  auto forward = study::makeAnimation(spec, tl, spec.render.width, spec.render.height);
  forward->prepare(tl.t_end);
  const viz::Frame f_between = forward->frameAt(between);
  const viz::Frame f1 = forward->frameAt(t1);
  const viz::Frame f2 = forward->frameAt(t2);

  auto scrub = study::makeAnimation(spec, tl, spec.render.width, spec.render.height);
  scrub->prepare(tl.t_end);
  const viz::Frame g2 = scrub->frameAt(t2);
  const viz::Frame g1 = scrub->frameAt(t1);  // back: from the history
  const viz::Frame g2_again = scrub->frameAt(t2);
  expectSamePicture(f1, g1, scene + ": a frame drawn after a later one");
  expectSamePicture(f2, g2, scene + ": a frame drawn first");
  expectSamePicture(f2, g2_again, scene + ": the same frame twice");
  // a time between trail samples, asked after the run has passed it: simulated afresh, the same
  // state (dense output) and the same trail
  const viz::Frame g_between = scrub->frameAt(between);
  expectSamePicture(f_between, g_between, scene + ": a time between samples, asked late");
}

TEST(Animation, BeanieFramesDoNotDependOnTheOrderAsked) {
  checkOrderDoesNotMatter("beanie_passive.toml", {"render.width=320", "render.height=180", "view.ghosts=3"});
}

TEST(Animation, VortexFramesDoNotDependOnTheOrderAsked) {
  checkOrderDoesNotMatter("fig5_4_impact_flow.toml",
                          {"render.width=320", "render.height=180", "simulate.t_end=6", "render.fps=10"});
}

}  // namespace
}  // namespace ambient
