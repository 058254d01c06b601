// The Sweep panel driven by scripted input: the response curve appears (the metric `ambient
// sweep` computes), the current value is marked, a click on a point loads that run, an edit
// of the scene computes the curve again, and a cancel stops it.
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "session_driver.h"
#include "study/metric.h"

namespace ambient::viewer {
namespace {

using namespace testing;

// five drive frequencies across the band, short runs
const std::vector<std::string> kSmallSweep = {"sweep.linspace=[0.6, 1.4, 5]", "sweep.T=100.0",
                                              "simulate.t_end=20.0"};

// at the window's default size, where the Sweep panel overlaps no other
SessionOptions sweepOptions() {
  SessionOptions o = options("fig3_5_frequency_response.toml", kSmallSweep);
  o.width = 1280;
  o.height = 720;
  return o;
}

// renders frames until the curve is complete (at most timeout_s of wall time)
bool waitForCurve(Session& s, double timeout_s) {
  const auto t0 = std::chrono::steady_clock::now();
  while (std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() < timeout_s) {
    const SweepProgress p = s.sweep()->progress();
    if (!p.running && p.done == p.total) {
      frames(s, 3);
      return true;
    }
    frames(s, 1);
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return false;
}

// the pixel at (x, y) of an image
std::array<int, 3> pixel(const image::Image& im, float x, float y) {
  const size_t i = 4 * (static_cast<size_t>(y) * im.width + static_cast<size_t>(x));
  return {im.rgba[i], im.rgba[i + 1], im.rgba[i + 2]};
}

TEST(SessionSweep, TheCurveAppearsAndAClickOnAPointLoadsThatRun) {
  Session s(sweepOptions());
  ASSERT_TRUE(s.hasSweep());
  ASSERT_TRUE(waitForCurve(s, 120));
  ASSERT_TRUE(s.sweep()->progress().error.empty()) << s.sweep()->progress().error;

  // the same numbers `ambient sweep` writes, and the band's physics: fast at 1.2, slow at 0.6
  const auto results = s.sweep()->results();
  ASSERT_EQ(results.size(), 5u);
  const scene::SceneDocument doc(scenePath("fig3_5_frequency_response.toml"));
  std::vector<std::string> sets = kSmallSweep;
  const auto direct = study::evaluateMetric(study::sweepPointSpec(doc, sets, s.spec().sweep, s.spec().sweep.values[3]));
  EXPECT_EQ(results[3], direct);
  EXPECT_GT(results[3][0], 5 * std::abs(results[0][0]));

  // drawn: a point of the curve in its light blue, the current value's (1.2) in red
  const image::Image shown = frames(s, 1);
  const auto& px = s.sweepPointsPx();
  ASSERT_EQ(px.size(), 5u);
  const auto blue = pixel(shown, px[1][0], px[1][1]);
  EXPECT_GT(blue[2], blue[0] + 60) << blue[0] << " " << blue[1] << " " << blue[2];
  const auto red = pixel(shown, px[3][0], px[3][1]);
  EXPECT_GT(red[0], red[2] + 60) << red[0] << " " << red[1] << " " << red[2];

  // a click on the point of 0.8 loads that run; the curve is not computed again
  const long job = s.sweep()->progress().job, gen = s.generation();
  moveTo(s, px[1][0] + 2, px[1][1] - 2);
  s.handle(MouseButton{0, true});
  frames(s, 1);
  s.handle(MouseButton{0, false});
  frames(s, 2);
  EXPECT_NEAR(s.spec().beanie().platform.omega, 0.8, 1e-12);
  EXPECT_GT(s.generation(), gen);
  ASSERT_TRUE(s.waitForSimulation(60));
  frames(s, 2);
  EXPECT_EQ(s.shownGeneration(), s.generation());
  EXPECT_EQ(s.sweep()->progress().job, job);
  // the red marker moved to the new value's point
  const image::Image now = frames(s, 1);
  const auto moved = pixel(now, px[1][0], px[1][1]);
  EXPECT_GT(moved[0], moved[2] + 60);
}

TEST(SessionSweep, AnEditOfTheSceneComputesTheCurveAgainAndCancelStopsIt) {
  Session s(sweepOptions());
  ASSERT_TRUE(waitForCurve(s, 120));
  const long job = s.sweep()->progress().job;
  const double slow = s.sweep()->results()[0][0];

  // the view does not change the curve; a spring constant does
  ASSERT_FALSE(s.edit("view.trail", "2.0"));
  EXPECT_EQ(s.sweep()->progress().job, job);
  ASSERT_FALSE(s.edit("beanie.1.k", "2.0"));
  EXPECT_EQ(s.sweep()->progress().job, job + 1);
  ASSERT_TRUE(waitForCurve(s, 120));
  EXPECT_NE(s.sweep()->results()[0][0], slow);

  // a long sweep (71 values, T = 400), cancelled at once: it stops and computes no more
  ASSERT_FALSE(s.edit("sweep.linspace", "[0.1, 2.0, 71]"));
  ASSERT_FALSE(s.edit("sweep.T", "400.0"));
  ASSERT_TRUE(s.sweep()->progress().running);
  frames(s, 1);
  ASSERT_TRUE(clickWidget(s, "sweep.cancel"));
  const SweepProgress stopped = s.sweep()->progress();
  EXPECT_TRUE(stopped.canceled);
  EXPECT_FALSE(stopped.running);
  EXPECT_LT(stopped.done, 71);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  // the point in progress at the cancel is dropped
  EXPECT_EQ(s.sweep()->progress().done, stopped.done);
  EXPECT_EQ(s.sweep()->results().size(), static_cast<size_t>(stopped.done));
}

TEST(SessionSweep, ASceneWithoutASweepHasNoSweepPanel) {
  Session s(options("beanie_passive.toml"));
  EXPECT_FALSE(s.hasSweep());
  frames(s, 2);
  EXPECT_FALSE(s.widget("sweep.curve"));
}

}  // namespace
}  // namespace ambient::viewer
