// Perturb: a drag on a beanie pulls it with a spring, recorded as force events, and the run
// replays with them from t = 0; a click in the fluid drops a vortex; E fires an ejection.
#include <gtest/gtest.h>

#include <cmath>

#include "session_driver.h"

namespace ambient::viewer {
namespace {

using namespace testing;

std::vector<std::vector<double>> rows(const Session& s) {
  std::vector<std::vector<double>> out;
  s.history().read([&](const HistoryData& h) { out = h.rows; });
  return out;
}

// a left-button drag from (x0, y0) by (dx, dy) px in `steps` moves, one frame each
void dragBy(Session& s, float x0, float y0, float dx, float dy, int steps = 4) {
  moveTo(s, x0, y0);
  s.handle(MouseButton{0, true});
  frames(s, 1);
  for (int i = 1; i <= steps; ++i) moveTo(s, x0 + dx * i / steps, y0 + dy * i / steps);
  s.handle(MouseButton{0, false});
  frames(s, 1);
}

// the pixel of a grab target by label
std::optional<std::array<float, 2>> pixelOfTarget(const Session& s, const std::string& label) {
  for (const study::GrabTarget& g : s.grabTargets())
    if (g.label == label) return s.pixelOf(g.x, g.y);
  return std::nullopt;
}

TEST(SessionPerturb, ADragPerturbationChangesTheBeaniesPathAndIsRecorded) {
  Session s(options("beanie_passive.toml"));
  ASSERT_TRUE(s.waitForSimulation(60));
  key(s, Key::Tab);  // the picture alone takes the mouse
  for (int i = 0; i < 40; ++i) s.playback().step(1);
  frames(s, 2);
  const double t0 = s.playback().time();
  ASSERT_GT(t0, 1);
  const std::vector<std::vector<double>> before = rows(s);
  const int xw1 = column(s, "xw1"), yw1 = column(s, "yw1");
  ASSERT_GE(xw1, 0);

  // P, then pull beanie 1 to the right (paused: one frame interval of force)
  key(s, Key::P);
  EXPECT_TRUE(s.perturbSettings().on);
  const auto at = pixelOfTarget(s, "beanie 1");
  ASSERT_TRUE(at);
  const long gen = s.generation();
  dragBy(s, (*at)[0], (*at)[1], 80, 0);
  EXPECT_FALSE(s.drag());

  // recorded: one force on beanie 1 at the playhead, pulling +x, in the scene the run uses
  const std::vector<std::string> events = s.recordedEvents();
  ASSERT_EQ(events.size(), 1u);
  EXPECT_NE(events[0].find("kind = \"force\""), std::string::npos) << events[0];
  EXPECT_NE(events[0].find("target = \"beanie\", beanie = 1"), std::string::npos) << events[0];
  ASSERT_EQ(s.spec().beanie().forces.size(), 1u);
  const sim::ForceEvent& f = s.spec().beanie().forces[0];
  EXPECT_EQ(f.beanie, 0);
  EXPECT_DOUBLE_EQ(f.t, t0);
  EXPECT_GT(f.fx, 0);
  EXPECT_LT(std::abs(f.fy), 1e-3 * f.fx);  // along +x (the press lands on the body to a float px)
  EXPECT_GT(s.generation(), gen);

  // the run again from t = 0: the same path up to t0, another one after it
  ASSERT_TRUE(s.waitForSimulation(60));
  const std::vector<std::vector<double>> after = rows(s);
  ASSERT_EQ(after.size(), before.size());
  double diff_before = 0, diff_end = 0;
  for (size_t k = 0; k < after.size(); ++k) {
    const double d = std::hypot(after[k][xw1] - before[k][xw1], after[k][yw1] - before[k][yw1]);
    if (after[k][0] <= t0) diff_before = std::max(diff_before, d);
    else diff_end = d;
  }
  // (the last steps before t0 end at the force's start instead: equal to the tolerance)
  EXPECT_LT(diff_before, 1e-7);
  EXPECT_GT(diff_end, 1e-3);
}

TEST(SessionPerturb, DraggingWhilePlayingRecordsTheSpringAsIntervals) {
  Session s(options("beanie_passive.toml"));
  ASSERT_TRUE(s.waitForSimulation(60));
  key(s, Key::Tab);
  key(s, Key::P);
  frames(s, 2);
  const auto at = pixelOfTarget(s, "beanie 1");
  ASSERT_TRUE(at);
  s.playback().setPlaying(true);
  dragBy(s, (*at)[0], (*at)[1], 0, -60, 6);
  s.playback().setPlaying(false);
  const std::vector<std::string> events = s.recordedEvents();
  EXPECT_GE(events.size(), 4u);
  // back to back: each interval starts where the last ended
  const auto& forces = s.spec().beanie().forces;
  ASSERT_EQ(forces.size(), events.size());
  for (size_t i = 1; i < forces.size(); ++i) EXPECT_DOUBLE_EQ(forces[i].t, forces[i - 1].t + forces[i - 1].duration);
  ASSERT_TRUE(s.waitForSimulation(60));
  EXPECT_EQ(s.status().error, "");
}

TEST(SessionPerturb, AClickInTheFluidDropsAVortexAndEFiresAnEjection) {
  Session s(options("fig5_4_impact_flow.toml", {"simulate.t_end=6"}));
  ASSERT_TRUE(s.waitForSimulation(60));
  key(s, Key::Tab);
  for (int i = 0; i < 10; ++i) s.playback().step(1);
  frames(s, 2);
  const double t0 = s.playback().time();
  const int n = column(s, "n_vortices");
  ASSERT_GE(n, 0);
  const double count_before = rows(s).back()[n];
  key(s, Key::P);
  // a click near the picture's corner, far from the body
  moveTo(s, 60, 60);
  s.handle(MouseButton{0, true});
  frames(s, 1);
  s.handle(MouseButton{0, false});
  frames(s, 1);
  ASSERT_EQ(s.recordedEvents().size(), 1u);
  EXPECT_NE(s.recordedEvents()[0].find("kind = \"vortex\""), std::string::npos);
  ASSERT_EQ(s.spec().vortex().drops.size(), 1u);
  EXPECT_DOUBLE_EQ(s.spec().vortex().drops[0].t, t0);
  EXPECT_DOUBLE_EQ(s.spec().vortex().drops[0].gamma, s.perturbSettings().strength);
  // the sign button's other sign, then E
  s.perturbSettings().sign = -1;
  key(s, Key::E);
  ASSERT_EQ(s.recordedEvents().size(), 2u);
  EXPECT_EQ(s.spec().vortex().manual_ejections.size(), 1u);
  ASSERT_TRUE(s.waitForSimulation(60));
  EXPECT_EQ(s.status().error, "");
  EXPECT_EQ(rows(s).back()[n], count_before + 3);  // the vortex and the ejected pair
}

TEST(SessionPerturb, WithoutPerturbModeADragStillPans) {
  Session s(options("beanie_passive.toml"));
  ASSERT_TRUE(s.waitForSimulation(60));
  key(s, Key::Tab);
  frames(s, 2);
  const auto at = pixelOfTarget(s, "beanie 1");
  ASSERT_TRUE(at);
  dragBy(s, (*at)[0], (*at)[1], 80, 0);
  EXPECT_TRUE(s.recordedEvents().empty());
  EXPECT_TRUE(s.edits().has("view.center"));
}

}  // namespace
}  // namespace ambient::viewer
