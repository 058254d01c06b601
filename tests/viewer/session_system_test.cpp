// A system the viewer has never heard of: the point mass on a spring, registered from test code
// with the study layer alone (tests/study/spring_system.h), plays in a session with its own
// columns, the exact solution in its rows, and the pixels its animation draws at each time.
#include <gtest/gtest.h>

#include <cmath>

#include "render/offscreen_renderer.h"
#include "session_driver.h"
#include "study/animation.h"
#include "study/spring_system.h"

namespace ambient::viewer {
namespace {

using namespace testing;

SessionOptions springOptions() {
  ambient::testing::registerSpringSystem();
  SessionOptions o = options("");
  o.scene = std::string(AMBIENT_SOURCE_DIR) + "/tests/study/spring.toml";
  return o;
}

TEST(SessionOfARegisteredSystem, ShowsTheSpringsColumnsAndItsExactSolution) {
  Session s(springOptions());
  ASSERT_TRUE(s.waitForSimulation(60));
  EXPECT_EQ(s.columns(), (std::vector<std::string>{"t", "x", "v"}));
  EXPECT_EQ(s.columns()[s.plotColumn()], "x");  // no plot column named: the first after t
  const ambient::testing::SpringSpec spring = s.spec().modelAs<ambient::testing::SpringSpec>();
  long rows = 0;
  s.history().read([&](const HistoryData& h) {
    EXPECT_TRUE(h.status.complete);
    EXPECT_EQ(h.status.error, "");
    for (const auto& row : h.rows) {
      EXPECT_DOUBLE_EQ(row[1], spring.x(row[0]));
      EXPECT_DOUBLE_EQ(row[2], spring.v(row[0]));
      ++rows;
    }
    EXPECT_DOUBLE_EQ(h.rows.back()[0], s.spec().simulate.t_end);
  });
  EXPECT_GT(rows, 10);
}

TEST(SessionOfARegisteredSystem, DrawsWhatItsAnimationDrawsAndScrubsBack) {
  Session s(springOptions());
  ASSERT_TRUE(s.waitForSimulation(60));
  frames(s, 2);
  const image::Image at_start = s.sceneFrame();
  for (int i = 0; i < 7; ++i) s.playback().step(1);
  frames(s, 2);
  const double t = s.playback().time();
  ASSERT_GT(t, 0.5);
  const image::Image later = s.sceneFrame();
  EXPECT_GT(differingPixels(at_start, later), 50);  // the mass moved

  // the same pixels as the system's own animation at t (what `ambient render --at t` draws)
  const study::Timeline tl = study::Timeline::of(s.spec());
  auto anim = study::makeAnimation(s.spec(), tl, s.spec().render.width, s.spec().render.height);
  anim->prepare(tl.t_end);
  render::OffscreenRenderer r({s.spec().render.width, s.spec().render.height, s.spec().render.msaa});
  const image::Image theirs = r.draw(anim->frameAt(t));
  EXPECT_TRUE(sameImage(later, theirs)) << differingPixels(later, theirs) << " pixels differ";

  // and back to the start shows the first picture again
  s.playback().restart();
  frames(s, 2);
  EXPECT_TRUE(sameImage(at_start, s.sceneFrame()));
}

}  // namespace
}  // namespace ambient::viewer
