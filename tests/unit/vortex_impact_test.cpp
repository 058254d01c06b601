// Entrainment (§5.2): a pair shed by a virtual neighbour hits a free cylinder head-on or
// off-centre.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>

#include "sim/vortex_system.h"

using namespace ambient::sim;
using C = std::complex<double>;

namespace {

constexpr double kPi = std::numbers::pi;

struct Impact {
  double min_gap[2] = {1e9, 1e9};   // closest approach of each vortex to the wall
  double top_y = -1e9, bottom_y = 1e9;   // extremes of y for +κ and −κ
  C centre, U;                      // body at the end
  double pair_dir = 0;              // direction of the pair's velocity at the end, rad
  C plus, minus;                    // vortex positions at the end
  bool ok = false;
};

Impact collide(double impact_angle, bool free_space) {
  VortexSystemSpec s;
  s.neighbour.enabled = true;
  s.neighbour.impact_angle = impact_angle;
  s.neighbour.start_free_space = free_space;
  VortexRun run(s, {1e-10, 1e-12});
  Impact r;
  for (int i = 1; i <= 600; ++i) {
    if (!run.advanceTo(0.05 * i)) return r;
    const VortexState& st = run.state();
    for (int k = 0; k < 2; ++k)
      r.min_gap[k] = std::min(r.min_gap[k], std::abs(C(st.x()[k], st.y()[k]) - st.centre()) - 1);
    r.top_y = std::max(r.top_y, st.y()[0]);
    r.bottom_y = std::min(r.bottom_y, st.y()[1]);
  }
  const VortexState& st = run.state();
  double vx[2], vy[2];
  st.vortexVelocities(vx, vy);
  r.pair_dir = std::atan2(vy[0] + vy[1], vx[0] + vx[1]);
  r.centre = st.centre();
  r.U = st.bodyVelocity();
  r.plus = {st.x()[0], st.y()[0]};
  r.minus = {st.x()[1], st.y()[1]};
  r.ok = true;
  return r;
}

}  // namespace

TEST(VortexImpact, HeadOnPairSplitsRollsRoundAndReformsBehind) {
  const Impact r = collide(0.0, true);
  ASSERT_TRUE(r.ok);
  // each half rolls round its own side about 0.1 R from the wall (+κ over the top)
  for (int k = 0; k < 2; ++k) {
    EXPECT_GT(r.min_gap[k], 0.05);
    EXPECT_LT(r.min_gap[k], 0.15);
  }
  EXPECT_GT(r.top_y, 1.0);
  EXPECT_LT(r.bottom_y, -1.0);
  // re-formed behind, travelling on along +x as a pair of about the original width
  EXPECT_GT(r.plus.real(), 5.0);
  EXPECT_GT(r.minus.real(), 5.0);
  EXPECT_GT(r.plus.imag(), 0.0);
  EXPECT_LT(std::abs(r.plus - r.minus), 0.5);
  EXPECT_NEAR(r.pair_dir, 0.0, 1e-6);
  // the cylinder is pulled a small net distance in the pair's direction and left nearly at rest
  EXPECT_GT(r.centre.real(), 0.01);
  EXPECT_LT(r.centre.real(), 0.2);
  EXPECT_NEAR(r.centre.imag(), 0.0, 1e-9);
  EXPECT_LT(std::abs(r.U), 5e-4);
}

TEST(VortexImpact, RestStartLeavesASpuriousDriftThatFreeSpaceStartDoesNot) {
  const Impact fs = collide(0.0, true), rest = collide(0.0, false);
  ASSERT_TRUE(fs.ok && rest.ok);
  EXPECT_GT(std::abs(rest.U), 5 * std::abs(fs.U));
  EXPECT_GT(std::abs(rest.U), 1e-3);
  EXPECT_LT(rest.U.real(), 0);   // drifting back against the pair
}

TEST(VortexImpact, OffCentreImpactDeflectsThePairAndLeavesASidewaysVelocity) {
  for (double a : {kPi / 30, kPi / 25, kPi / 20}) {
    const Impact r = collide(a, true);
    ASSERT_TRUE(r.ok) << a;
    // deflection relative to the pair's initial direction (β = impact angle here)
    const double deflection = (r.pair_dir - a) * 180 / kPi;
    EXPECT_GT(deflection, 13.5) << "impact angle " << a;
    EXPECT_LT(deflection, 21.5) << "impact angle " << a;
    // a permanent velocity, mostly sideways (perpendicular to the line of approach)
    EXPECT_GT(std::abs(r.U), 3e-3) << a;
    EXPECT_GT(std::abs(r.U.imag()), 2 * std::abs(r.U.real())) << a;
  }
}
