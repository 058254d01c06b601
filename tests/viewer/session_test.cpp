// The interactive session driven by scripted input, no display: play, edit, scrub, refuse.
#include <gtest/gtest.h>

#include <cmath>

#include "scene/load_scene.h"
#include "session_driver.h"
#include "viewer/panels.h"

namespace ambient::viewer {
namespace {

using namespace testing;

// mean of column `name` over the second half of the run (the steady state)
double lateMean(const Session& s, const std::string& name) {
  const int col = column(s, name);
  double sum = 0;
  long n = 0;
  s.history().read([&](const HistoryData& h) {
    const double t_end = h.rows.back()[0];
    for (const auto& row : h.rows)
      if (row[0] >= 0.5 * t_end) sum += row[col], ++n;
  });
  return n ? sum / n : NAN;
}

TEST(Session, SpacePlaysAndTimeAdvances) {
  Session s(options("beanie_passive.toml"));
  ASSERT_TRUE(s.waitForSimulation(60));
  const image::Image first = frames(s, 2);
  EXPECT_EQ(s.playback().time(), 0);
  key(s, Key::Space);
  EXPECT_TRUE(s.playback().playing());
  const image::Image later = frames(s, 20);
  // 22 frames of 1/30 s at the scene's pace (30 s simulated in 12 s of video)
  EXPECT_NEAR(s.playback().time(), 22.0 / 30 * 2.5, 0.2);
  EXPECT_GT(s.shownSample(), 0);
  EXPECT_GT(differingPixels(first, later), 100);
  key(s, Key::Space);
  const double paused_at = s.playback().time();
  frames(s, 10);
  EXPECT_EQ(s.playback().time(), paused_at);
}

TEST(Session, TypedDriveFrequencyInTheBandRaisesTheMeanSpeed) {
  // a servo-driven beanie outside the band (omega = 0.6) goes nowhere; inside (1.2) it runs off
  Session s(options("fig3_8_trajectories.toml", {"platform.omega=0.6", "simulate.t_end=60"}));
  ASSERT_TRUE(s.waitForSimulation(120));
  frames(s, 3);
  const double outside = lateMean(s, "xi1");
  const long gen = s.generation();
  const image::Image before = frames(s, 1);

  ASSERT_TRUE(typeInto(s, "platform.omega", "1.2"));
  EXPECT_DOUBLE_EQ(s.spec().beanie().platform.omega, 1.2);
  EXPECT_GT(s.generation(), gen);
  ASSERT_TRUE(s.waitForSimulation(120));
  const double inside = lateMean(s, "xi1");
  EXPECT_GT(inside, 0.3);
  EXPECT_GT(inside, 5 * std::abs(outside)) << "outside " << outside << " inside " << inside;

  // the picture at the same playhead follows the new run
  const image::Image after = frames(s, 2);
  EXPECT_EQ(s.shownGeneration(), s.generation());
  EXPECT_GT(differingPixels(before, after), 100);
}

TEST(Session, DraggingTheFrequencyFieldIntoTheBandRaisesTheMeanSpeed) {
  // the same physics by a mouse drag on the field: 120 px right at 0.005 rad/s a pixel
  Session s(options("fig3_8_trajectories.toml", {"platform.omega=0.6", "simulate.t_end=60"}));
  ASSERT_TRUE(s.waitForSimulation(120));
  frames(s, 3);
  const double outside = lateMean(s, "xi1");
  ASSERT_TRUE(dragWidget(s, "platform.omega", 120));
  EXPECT_NEAR(s.spec().beanie().platform.omega, 1.2, 0.02);
  EXPECT_EQ(s.spec().view.camera.mode, scene::CameraMode::Group);  // the scene's: a drag on a panel is no pan
  ASSERT_TRUE(s.waitForSimulation(120));
  const double inside = lateMean(s, "xi1");
  EXPECT_GT(inside, 5 * std::abs(outside)) << "outside " << outside << " inside " << inside;
}

TEST(Session, TheKeysStillWorkAfterASliderDrag) {
  // a panel that was just used does not keep the keys (a report from the browser test)
  Session s(options("fig3_8_trajectories.toml", {"platform.omega=0.6"}));
  ASSERT_TRUE(s.waitForSimulation(120));
  frames(s, 3);
  ASSERT_TRUE(dragWidget(s, "platform.omega", 40, false));
  EXPECT_GT(s.spec().beanie().platform.omega, 0.65);  // the drag edited the field
  // the release and a key come before the next frame (as from a busy machine or a browser):
  // the panels' state of the last frame still has the field held, yet Space is no typing
  s.handle(MouseButton{0, false});
  ASSERT_FALSE(s.playback().playing());
  key(s, Key::Space);
  EXPECT_TRUE(s.playback().playing());
}

TEST(Session, TheKeysWorkOneFrameAfterASliderDrag) {
  // the release, one frame, then the key: that frame let go of the field, but ImGui's keyboard
  // capture was computed as it began, with the field still held (the browser test's Space
  // that did not pause on a busy machine)
  Session s(options("fig3_8_trajectories.toml", {"platform.omega=0.6"}));
  ASSERT_TRUE(s.waitForSimulation(120));
  frames(s, 3);
  ASSERT_TRUE(dragWidget(s, "platform.omega", 40, false));
  s.handle(MouseButton{0, false});
  frames(s, 1);
  ASSERT_FALSE(s.playback().playing());
  s.handle(KeyEvent{Key::Space, true});
  EXPECT_TRUE(s.playback().playing());
  s.handle(KeyEvent{Key::Space, false});
  frames(s, 1);
}

TEST(Session, ScrubbingBackShowsTheEarlierFramesPixels) {
  Session s(options("beanie_passive.toml"));
  ASSERT_TRUE(s.waitForSimulation(60));
  key(s, Key::Tab);  // the picture alone: panels show live figures such as the frame rate
  for (int i = 0; i < 30; ++i) s.playback().step(1);
  const image::Image at30 = frames(s, 1);
  const long k30 = s.shownSample();

  // forward by playing, then back with the timeline slider's seek and with the arrow key
  key(s, Key::Space);
  frames(s, 40);
  key(s, Key::Space);
  ASSERT_GT(s.shownSample(), k30);
  const image::Image later = frames(s, 1);
  EXPECT_GT(differingPixels(at30, later), 50);
  s.playback().seek(s.playback().timeline().sampleTime(k30));
  EXPECT_TRUE(sameImage(at30, frames(s, 1)));
  s.playback().step(1);
  frames(s, 1);
  key(s, Key::Left);
  EXPECT_EQ(s.shownSample(), k30);
  EXPECT_TRUE(sameImage(at30, frames(s, 1)));
}

TEST(Session, ABadEditIsRefusedWithTheValidatorsMessage) {
  // at 1280 x 720 the Scene panel shows beanie 1's parameters without scrolling
  SessionOptions o = options("beanie_passive.toml");
  o.width = 1280;
  o.height = 720;
  Session s(o);
  ASSERT_TRUE(s.waitForSimulation(60));
  frames(s, 3);
  const long gen = s.generation();
  ASSERT_TRUE(typeInto(s, "beanie.1.m", "-1"));

  // the message is the one `--set beanie.1.m=-1.0` gets from the scene loader
  std::string expected;
  try {
    scene::loadScene(scenePath("beanie_passive.toml"), {"beanie.1.m=-1.0"});
  } catch (const scene::SceneError& e) {
    expected = e.what();
  }
  ASSERT_FALSE(expected.empty());
  ASSERT_EQ(s.refusals().count("beanie.1.m"), 1u);
  EXPECT_EQ(s.refusals().at("beanie.1.m"), expected);
  EXPECT_EQ(s.spec().beanie().beanies[0].m, 1.0);
  EXPECT_EQ(s.generation(), gen);

  // and the session goes on: it plays, and a good edit is taken
  key(s, Key::Space);
  frames(s, 10);
  EXPECT_GT(s.playback().time(), 0);
  EXPECT_EQ(s.edit("beanie.1.m", "2.0"), std::nullopt);
  EXPECT_EQ(s.refusals().count("beanie.1.m"), 0u);
  EXPECT_EQ(s.spec().beanie().beanies[0].m, 2.0);
}

TEST(Session, DraggingThePicturePansAndTheWheelZoomsAboutTheCursor) {
  Session s(options("beanie_passive.toml"));
  ASSERT_TRUE(s.waitForSimulation(60));
  key(s, Key::Tab);
  frames(s, 2);
  const CameraView c0 = *s.camera();
  moveTo(s, 300, 200);
  s.handle(MouseButton{0, true});
  moveTo(s, 400, 250);
  s.handle(MouseButton{0, false});
  frames(s, 2);
  const CameraView c1 = *s.camera();
  const double per_px = c0.span / 360;
  EXPECT_NEAR(c1.cx, c0.cx - 100 * per_px, 1e-6 * c0.span);
  EXPECT_NEAR(c1.cy, c0.cy + 50 * per_px, 1e-6 * c0.span);
  EXPECT_EQ(s.spec().view.camera.mode, scene::CameraMode::Fixed);

  // the world point under the cursor stays under it
  const float x = 500, y = 100;
  const double wx = c1.cx + (x - 320) * c1.span / 360, wy = c1.cy - (y - 180) * c1.span / 360;
  moveTo(s, x, y);
  s.handle(Wheel{0, 2});
  frames(s, 2);
  const CameraView c2 = *s.camera();
  EXPECT_LT(c2.span, c1.span);
  EXPECT_NEAR(c2.cx + (x - 320) * c2.span / 360, wx, 1e-6 * c1.span);
  EXPECT_NEAR(c2.cy - (y - 180) * c2.span / 360, wy, 1e-6 * c1.span);

  key(s, Key::F);
  EXPECT_EQ(s.spec().view.camera.mode, scene::CameraMode::Fit);
}

TEST(Session, AResizeRendersAtTheNewSizeAndAHiDpiScaleEnlargesThePanels) {
  Session s(options("beanie_passive.toml"));
  ASSERT_TRUE(s.waitForSimulation(60));
  frames(s, 2);
  const auto small = s.widget("play");
  ASSERT_TRUE(small);
  // a framebuffer twice the window's size with a content scale of 2, as a HiDPI display gives
  s.handle(Resize{1280, 720, 2});
  const image::Image& img = frames(s, 2);
  EXPECT_EQ(img.width, 1280);
  EXPECT_EQ(img.height, 720);
  const auto big = s.widget("play");
  ASSERT_TRUE(big);
  EXPECT_NEAR((*big)[2], 2 * (*small)[2], 0.25 * (*small)[2]);
  EXPECT_NEAR((*big)[3], 2 * (*small)[3], 0.25 * (*small)[3]);
}

TEST(Session, HelpListsTheKeys) {
  const std::string help = controlsHelp();
  for (const char* k : {"Space", "Right / Left", "F", "Tab", "H, F1", "wheel", "Esc"})
    EXPECT_NE(help.find(k), std::string::npos) << k;
}

TEST(Session, EscQuitsOnlyWhereThereIsSomethingToClose) {
  // a window closes on Esc; a served page has nothing to close, and its help says no such key
  Session window(options("beanie_passive.toml"));
  key(window, Key::Escape);
  EXPECT_TRUE(window.quitRequested());
  SessionOptions o = options("beanie_passive.toml");
  o.esc_quits = false;
  Session page(o);
  key(page, Key::Escape);
  EXPECT_FALSE(page.quitRequested());
  EXPECT_EQ(controlsHelp(false).find("Esc"), std::string::npos);
  EXPECT_NE(controlsHelp(false).find("Space"), std::string::npos);
}

}  // namespace
}  // namespace ambient::viewer
