// Exports of the session: "save as scene" then `ambient render --at t` gives the session's
// pixels; the PNG and the background MP4 with progress and cancel.
#include <gtest/gtest.h>

#include <array>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "image/png.h"
#include "session_driver.h"
#include "temp_dir_test.h"

namespace ambient::viewer {
namespace {

using namespace testing;

class SessionExport : public ambient::testing::TempDirTest {};

// `ambient render scene --at t -o png` through the real CLI
int renderAt(const std::string& scene, double t, const std::string& png) {
  char at[64];
  std::snprintf(at, sizeof at, "%.17g", t);
  const std::string cmd = std::string(AMBIENT_BINARY_DIR) + "/ambient render -q '" + scene + "' --at " + at +
                          " -o '" + png + "'";
  return std::system(cmd.c_str());
}

TEST_F(SessionExport, ASavedSceneRendersTheSessionsPixels) {
  // edits of the physics and the view, a pan and a zoom, then a time mid-run
  Session s(options("beanie_passive.toml", {"render.width=480", "render.height=270"}));
  ASSERT_EQ(s.edit("beanie.1.phi", "0.7"), std::nullopt);
  ASSERT_EQ(s.edit("view.ghosts", "3"), std::nullopt);
  ASSERT_TRUE(s.waitForSimulation(60));
  key(s, Key::Tab);
  frames(s, 2);
  // a drag perturbation of beanie 1 at t ≈ 1 s, recorded as a force event
  for (int i = 0; i < 30; ++i) s.playback().step(1);
  frames(s, 2);
  key(s, Key::P);
  std::optional<std::array<float, 2>> beanie;
  for (const study::GrabTarget& g : s.grabTargets())
    if (g.label == "beanie 1") beanie = s.pixelOf(g.x, g.y);
  ASSERT_TRUE(beanie);
  moveTo(s, (*beanie)[0], (*beanie)[1]);
  s.handle(MouseButton{0, true});
  moveTo(s, (*beanie)[0] + 50, (*beanie)[1] - 30);
  s.handle(MouseButton{0, false});
  key(s, Key::P);
  ASSERT_EQ(s.recordedEvents().size(), 1u);
  ASSERT_TRUE(s.waitForSimulation(60));
  moveTo(s, 200, 100);
  s.handle(MouseButton{0, true});
  moveTo(s, 260, 140);
  s.handle(MouseButton{0, false});
  s.handle(Wheel{0, 1});
  for (int i = 0; i < 45; ++i) s.playback().step(1);
  frames(s, 2);
  const double t = s.playback().time();
  ASSERT_GT(t, 1);

  const image::Image mine = s.sceneFrame();
  EXPECT_EQ(mine.width, 480);
  EXPECT_EQ(mine.height, 270);
  s.saveScene(file("saved.toml"));
  ASSERT_EQ(scene::loadScene(file("saved.toml")).beanie().forces.size(), 1u);  // the drag, saved
  ASSERT_EQ(renderAt(file("saved.toml"), t, file("render.png")), 0);
  const image::Image theirs = image::readPng(file("render.png"));
  EXPECT_TRUE(sameImage(mine, theirs)) << differingPixels(mine, theirs) << " pixels differ";
  // the saved [render] at is the playhead: no --at needed
  const std::string plain = std::string(AMBIENT_BINARY_DIR) + "/ambient render -q '" + file("saved.toml") + "' -o '" +
                            file("plain.png") + "'";
  ASSERT_EQ(std::system(plain.c_str()), 0);
  EXPECT_TRUE(sameImage(mine, image::readPng(file("plain.png"))));

  // and the PNG export is that image
  s.savePng(file("frame.png"));
  EXPECT_TRUE(sameImage(mine, image::readPng(file("frame.png"))));
}

TEST_F(SessionExport, TheVideoRendersInTheBackgroundAndCanBeCancelled) {
  Session s(options("beanie_passive.toml", {"render.width=160", "render.height=90", "render.duration=1",
                                          "simulate.t_end=2"}));
  s.startVideo(file("a.mp4"));
  // the session keeps rendering meanwhile
  frames(s, 3);
  ASSERT_TRUE(s.video().wait(120));
  const VideoProgress p = s.video().progress();
  EXPECT_EQ(p.done, p.total);
  EXPECT_EQ(p.total, 31);
  EXPECT_EQ(p.result, "wrote " + file("a.mp4"));
  EXPECT_GT(std::filesystem::file_size(file("a.mp4")), 1000u);

  Session long_run(options("beanie_passive.toml", {"render.width=320", "render.height=180", "render.duration=60"}));
  long_run.startVideo(file("b.mp4"));
  long_run.video().cancel();
  ASSERT_TRUE(long_run.video().wait(120));
  EXPECT_EQ(long_run.video().progress().result, "cancelled");
  EXPECT_FALSE(std::filesystem::exists(file("b.mp4")));
}

// replaces `from` by `to` in the file at `path`, with a later modification time
void rewrite(const std::string& path, const std::string& from, const std::string& to) {
  std::ifstream in(path);
  std::string text((std::istreambuf_iterator<char>(in)), {});
  in.close();
  text.replace(text.find(from), from.size(), to);
  std::ofstream(path) << text;
  std::filesystem::last_write_time(path, std::filesystem::last_write_time(path) + std::chrono::seconds(2));
}

TEST_F(SessionExport, AChangedSceneFileIsReloadedAndABrokenOneKeepsTheLastGoodScene) {
  // a copy of the default scene, edited on disk while the session runs
  namespace fs = std::filesystem;
  const std::string path = file("scene.toml");
  fs::copy_file(scenePath("beanie_passive.toml"), path);
  Session live([&] {
    SessionOptions o = options("beanie_passive.toml", {"view.span=9"});
    o.scene = path;
    return o;
  }());
  ASSERT_TRUE(live.waitForSimulation(60));
  EXPECT_FALSE(live.reloadIfChanged());
  const long gen = live.generation();

  // rewrite phi = 1.0 as 0.5, with a later modification time
  rewrite(path, "phi = 1.0", "phi = 0.5");
  EXPECT_TRUE(live.reloadIfChanged());
  EXPECT_EQ(live.spec().beanie().starts[0].phi, 0.5);
  EXPECT_EQ(live.spec().view.camera.span, 9);  // the edits stay
  EXPECT_GT(live.generation(), gen);
  EXPECT_TRUE(live.reloadError().empty());

  // a broken file: its error is shown, the scene and its run stay
  rewrite(path, "phi = 0.5", "phi = \"half\"");
  const long good = live.generation();
  EXPECT_TRUE(live.reloadIfChanged());
  EXPECT_NE(live.reloadError().find("phi"), std::string::npos) << live.reloadError();
  EXPECT_EQ(live.spec().beanie().starts[0].phi, 0.5);
  EXPECT_EQ(live.generation(), good);
  frames(live, 3);
}

// rectangle `inner` (x, y, w, h px) lies within `outer`
bool inside(const std::array<float, 4>& inner, const std::array<float, 4>& outer) {
  return inner[0] >= outer[0] && inner[1] >= outer[1] && inner[0] + inner[2] <= outer[0] + outer[2] &&
         inner[1] + inner[3] <= outer[1] + outer[3];
}

TEST_F(SessionExport, ABrokenSceneFileIsShownAtOnceWhilePausedWithTheExportRowInReach) {
  // a paused session with its run complete has nothing new to draw (a window shows no frame)
  namespace fs = std::filesystem;
  const std::string path = file("scene.toml");
  fs::copy_file(scenePath("beanie_passive.toml"), path);
  SessionOptions o = options("beanie_passive.toml");
  o.scene = path;
  o.width = 1280;  // the panels' default layout
  o.height = 720;
  Session s(o);
  // a good change on disk first: reloaded, and the status says so
  rewrite(path, "M = 1.0", "M = 1.5");
  s.tick(0.6);
  ASSERT_EQ(s.message(), "reloaded " + path);
  ASSERT_TRUE(s.waitForSimulation(60));
  const image::Image before = frames(s, 5);
  ASSERT_FALSE(s.needsRender());

  // the file broken on disk, then one tick past the reload check (0.5 s), still paused
  rewrite(path, "M = 1.5", "M = \"heavy\"");
  s.tick(0.6);
  EXPECT_FALSE(s.playback().playing());
  EXPECT_NE(s.reloadError().find("'M' in [platform] must be a number"), std::string::npos) << s.reloadError();
  EXPECT_EQ(s.message().find("reloaded"), std::string::npos) << s.message();
  ASSERT_TRUE(s.needsRender());
  // the frames a window draws then (a new box takes ImGui a frame to size)
  const image::Image after = frames(s, 3);
  EXPECT_GT(differingPixels(before, after), 2000);

  // the message wrapped at the Playback panel's width (as one line it is wider) in a box of
  // its own inside the image, the export row still inside the panel
  const std::array<float, 4> image{0, 0, float(after.width), float(after.height)};
  const auto panel = s.widget("window.playback"), box = s.widget("window.problems");
  const auto error = s.widget("reload.error"), stem = s.widget("export.stem"), mp4 = s.widget("export.mp4");
  ASSERT_TRUE(panel && box && error && stem && mp4);
  EXPECT_GT(7.0f * s.reloadError().size(), (*panel)[2]) << s.reloadError();
  EXPECT_GE((*error)[3], 2 * (*stem)[3] - 8) << "one line: not wrapped";
  EXPECT_TRUE(inside(*error, *box));
  EXPECT_TRUE(inside(*box, image));
  EXPECT_TRUE(inside(*stem, *panel));
  EXPECT_TRUE(inside(*mp4, *panel));
  EXPECT_TRUE(inside(*panel, image));
}

}  // namespace
}  // namespace ambient::viewer
