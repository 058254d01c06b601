// Every scene's video keeps its subject in view and large: a few frames of each scene in
// scenes/, spread over the run, drawn small with only the agents' layer (the beanies; the
// cylinder), and the box of the pixels they ink must lie inside the frame, clear of its edges,
// and span a good part of its smaller side.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "render/offscreen_renderer.h"
#include "scene/load_scene.h"
#include "study/animation.h"

namespace ambient {
namespace {

constexpr int kWidth = 256, kHeight = 144;  // px
constexpr int kFrames = 5;                  // per scene, first to last

// px, inclusive; x1 < 0 when nothing is inked
struct Box {
  int x0 = kWidth, y0 = kHeight, x1 = -1, y1 = -1;
};

// the pixels darker than light grey in some channel: outlines, wheels, marks (on white)
Box inked(const image::Image& img) {
  Box b;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      const uint8_t* p = img.pixel(x, y);
      if (std::min({p[0], p[1], p[2]}) < 160) {
        b.x0 = std::min(b.x0, x), b.y0 = std::min(b.y0, y);
        b.x1 = std::max(b.x1, x), b.y1 = std::max(b.y1, y);
      }
    }
  return b;
}

// the scene with only its agents drawn, on white, at the test's size
scene::SceneSpec agentsOnly(const std::string& path) {
  scene::SceneSpec spec = scene::loadScene(path, {"render.width=" + std::to_string(kWidth),
                                                  "render.height=" + std::to_string(kHeight),
                                                  "view.overlay=false", "view.background=\"#ffffff\""});
  spec.view.layers = {};
  spec.view.layers.set(spec.system == "beanie" ? "beanie" : "body");
  return spec;
}

TEST(CameraFraming, EveryVideoSceneKeepsItsAgentsInViewAndLarge) {
  std::vector<std::string> scenes;
  for (const auto& e : std::filesystem::directory_iterator(std::string(AMBIENT_SOURCE_DIR) + "/scenes"))
    if (e.path().extension() == ".toml") scenes.push_back(e.path().string());
  std::sort(scenes.begin(), scenes.end());
  ASSERT_GE(scenes.size(), 10u);
  render::OffscreenRenderer renderer({kWidth, kHeight, 0});
  const int side = std::min(kWidth, kHeight);
  for (const std::string& path : scenes) {
    const scene::SceneSpec spec = agentsOnly(path);
    const study::Timeline tl = study::Timeline::of(spec);
    auto anim = study::makeAnimation(spec, tl, kWidth, kHeight);
    anim->prepare(tl.t_end);
    // the beanies may spread over the frame; the cylinder is one of the subject's parts (the
    // vortices near it are the others), so it is asked to be at least a sixth of the frame
    const double least = spec.system == "beanie" ? 0.3 : 1.0 / 6;
    for (int k = 0; k < kFrames; ++k) {
      const int frame = (tl.frames - 1) * k / (kFrames - 1);
      const double t = tl.frameTime(frame);
      const Box b = inked(renderer.draw(anim->frameAt(t)));
      const std::string where = std::filesystem::path(path).filename().string() + " at t = " +
                                std::to_string(t) + " s: agents' box x " + std::to_string(b.x0) +
                                ".." + std::to_string(b.x1) + ", y " + std::to_string(b.y0) + ".." +
                                std::to_string(b.y1);
      ASSERT_GE(b.x1, 0) << where << ": nothing drawn";
      EXPECT_TRUE(b.x0 > 0 && b.y0 > 0 && b.x1 < kWidth - 1 && b.y1 < kHeight - 1)
          << where << ": touches the edge of the " << kWidth << "x" << kHeight << " frame";
      const int span = std::max(b.x1 - b.x0, b.y1 - b.y0) + 1;
      EXPECT_GE(span, least * side) << where << ": spans " << span << " px of " << side;
    }
  }
}

}  // namespace
}  // namespace ambient
