// Re-simulating from the playhead (a branch), driven by scripted input: the frames before the
// playhead keep their pixels, the run after it follows the new parameters, the latest edit
// wins, and the integrator's step size is kept with every sample.
#include <gtest/gtest.h>

#include <cmath>

#include "session_driver.h"

namespace ambient::viewer {
namespace {

using namespace testing;

// mean of a column over samples with t in [t0, t1]
double meanOver(const Session& s, const std::string& name, double t0, double t1) {
  const int c = column(s, name);
  double sum = 0;
  long n = 0;
  s.history().read([&](const HistoryData& h) {
    for (const auto& row : h.rows)
      if (row[0] >= t0 && row[0] <= t1) sum += row[c], ++n;
  });
  return n ? sum / n : NAN;
}

// the picture alone (no panels) at time t
image::Image pictureAt(Session& s, double t) {
  s.playback().seek(t);
  EXPECT_TRUE(s.waitForPlayhead(60));
  frames(s, 1);
  return s.sceneFrame();
}

TEST(SessionBranch, AnEditAtThePlayheadKeepsThePastAndChangesTheFuture) {
  // a servo-driven beanie outside the band (omega = 0.6) goes nowhere; at t = 30 s the drive
  // moves into the band (1.2) and from then on it runs off. Without the plate, which covers
  // every place of the whole run (and so grows with the new future), and with an unsmoothed
  // follow camera instead of the scene's group camera (a smoothed camera looks up to half its
  // window ahead), a picture at t shows the samples up to t only.
  Session s(options("fig3_8_trajectories.toml", {"platform.omega=0.6", "simulate.t_end=60.0", "render.width=320",
                                                 "render.height=180", "view.layers=[\"trail\", \"beanie\", \"overlay\"]",
                                                 "view.camera=\"follow\"", "view.smoothing=0"}));
  ASSERT_TRUE(s.waitForSimulation(120));
  frames(s, 2);
  ASSERT_TRUE(clickWidget(s, "resimulate.playhead"));
  ASSERT_TRUE(s.resimulateFromPlayhead());
  const image::Image early = pictureAt(s, 10), before_branch = pictureAt(s, 29), late = pictureAt(s, 55);
  std::vector<std::vector<double>> old_rows;
  s.history().read([&](const HistoryData& h) { old_rows = h.rows; });
  const double late_before = meanOver(s, "xi1", 45, 60);

  s.playback().seek(30);
  frames(s, 1);
  ASSERT_TRUE(typeInto(s, "platform.omega", "1.2"));
  ASSERT_EQ(s.segments().size(), 2u);
  const long k = s.segments().back().from;
  EXPECT_NEAR(s.playback().timeline().sampleTime(k), 30, s.playback().timeline().sampleInterval());
  ASSERT_TRUE(s.waitForSimulation(120));
  EXPECT_EQ(s.status().kept, k + 1);

  // the past: the same samples, the same pixels
  std::vector<std::vector<double>> rows;
  s.history().read([&](const HistoryData& h) { rows = h.rows; });
  ASSERT_EQ(rows.size(), old_rows.size());
  for (long i = 0; i <= k; ++i) ASSERT_EQ(rows[i], old_rows[i]) << "sample " << i;
  EXPECT_TRUE(sameImage(pictureAt(s, 10), early));
  EXPECT_TRUE(sameImage(pictureAt(s, 29), before_branch));
  // the future: the state is continuous at the branch, then the beanie speeds up
  EXPECT_NE(rows[k + 1], old_rows[k + 1]);
  const int x = column(s, "x1");
  EXPECT_NEAR(rows[k + 1][x], rows[k][x], 0.1);
  const double late_after = meanOver(s, "xi1", 45, 60);
  EXPECT_GT(late_after, 0.2);
  EXPECT_GT(late_after, 5 * std::abs(late_before)) << "before " << late_before << " after " << late_after;
  EXPECT_GT(differingPixels(pictureAt(s, 55), late), 100);

  // save as scene says what it does not reproduce
  EXPECT_NE(s.sceneText().find("note: the view re-simulated from the state at t = "), std::string::npos);
}

TEST(SessionBranch, TheLatestEditWinsAndTheDefaultStaysFromTheStart) {
  Session s(options("fig3_8_trajectories.toml", {"platform.omega=0.6", "simulate.t_end=40.0"}));
  ASSERT_TRUE(s.waitForSimulation(120));
  s.setResimulateFromPlayhead(true);
  // an edit at t = 30, then one at t = 20: the second drops the first branch
  s.playback().seek(30);
  ASSERT_FALSE(s.edit("platform.omega", "1.0"));
  ASSERT_TRUE(s.waitForPlayhead(60));
  s.playback().seek(20);
  ASSERT_FALSE(s.edit("platform.omega", "1.2"));
  ASSERT_EQ(s.segments().size(), 2u);
  EXPECT_DOUBLE_EQ(s.segments().back().spec.beanie().platform.omega, 1.2);
  EXPECT_NEAR(s.playback().timeline().sampleTime(s.segments().back().from), 20, 0.1);
  // an edit of the start state only matters from t = 0
  ASSERT_FALSE(s.edit("beanie.1.theta", "0.3"));
  EXPECT_EQ(s.segments().size(), 1u);
  EXPECT_EQ(s.status().kept, 0);
  // off again: from t = 0
  s.setResimulateFromPlayhead(false);
  s.playback().seek(30);
  ASSERT_FALSE(s.edit("platform.omega", "1.1"));
  EXPECT_EQ(s.segments().size(), 1u);
  ASSERT_TRUE(s.waitForSimulation(120));
}

TEST(SessionBranch, AVortexRunContinuesWithANewBodyMass) {
  // a heavier cylinder from t = 1 s: the samples before stay, the body moves differently after
  Session s(options("fig5_4_impact_flow.toml", {"simulate.t_end=2.0"}));
  ASSERT_TRUE(s.waitForSimulation(120));
  std::vector<std::vector<double>> old_rows;
  s.history().read([&](const HistoryData& h) { old_rows = h.rows; });
  s.setResimulateFromPlayhead(true);
  s.playback().seek(1);
  ASSERT_FALSE(s.edit("body.m", "12.0"));
  ASSERT_EQ(s.segments().size(), 2u);
  ASSERT_TRUE(s.waitForSimulation(120));
  EXPECT_FALSE(s.status().branch_refused);
  const long k = s.segments().back().from;
  std::vector<std::vector<double>> rows;
  s.history().read([&](const HistoryData& h) { rows = h.rows; });
  ASSERT_EQ(rows.size(), old_rows.size());
  for (long i = 0; i <= k; ++i) ASSERT_EQ(rows[i], old_rows[i]) << "sample " << i;
  // the impulse L is kept and the mass is larger: the body's speed drops at the branch
  const int u = column(s, "u"), v = column(s, "v");
  const auto speed = [&](const std::vector<double>& r) { return std::hypot(r[u], r[v]); };
  EXPECT_LT(speed(rows[k + 1]), speed(old_rows[k + 1]));
}

TEST(SessionBranch, AStateTheSystemCannotContinueSimulatesFromTheStart) {
  // a new body radius leaves the vortices' places without meaning: the edit runs from t = 0,
  // and the session says so
  Session s(options("fig5_4_impact_flow.toml", {"simulate.t_end=2.0"}));
  ASSERT_TRUE(s.waitForSimulation(120));
  s.setResimulateFromPlayhead(true);
  s.playback().seek(1);
  ASSERT_FALSE(s.edit("body.R", "1.05"));
  ASSERT_TRUE(s.waitForSimulation(120));
  EXPECT_TRUE(s.status().branch_refused);
  EXPECT_EQ(s.status().kept, 0);
  frames(s, 2);
  EXPECT_EQ(s.segments().size(), 1u);
  EXPECT_NE(s.message().find("cannot continue from the playhead"), std::string::npos);
  EXPECT_EQ(s.shownGeneration(), s.generation());
}

TEST(SessionBranch, EverySampleKeepsTheIntegratorsStepSize) {
  Session s(options("fig3_8_trajectories.toml", {"platform.omega=1.2", "simulate.t_end=20.0"}));
  ASSERT_TRUE(s.waitForSimulation(120));
  double lo = INFINITY, hi = 0;
  s.history().read([&](const HistoryData& h) {
    ASSERT_EQ(h.steps.size(), h.samples.size());
    for (size_t i = 1; i < h.steps.size(); ++i) lo = std::min(lo, h.steps[i]), hi = std::max(hi, h.steps[i]);
  });
  // adaptive: positive, below the run's length, and not one constant
  EXPECT_GT(lo, 0);
  EXPECT_LT(hi, 20);
  EXPECT_GT(hi, lo);
}

}  // namespace
}  // namespace ambient::viewer
