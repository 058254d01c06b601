// Two beanies on a free platform: headings converge, and their difference grows with M/m.
#include <gtest/gtest.h>

#include <numbers>

#include "sim/beanie_metrics.h"

using namespace ambient::sim;

namespace {

HeadingsResult twoBeanies(double M, double phi2 = 0.5) {
  BeanieSystemSpec s;
  s.platform.M = M;
  s.beanies.resize(2);
  s.starts.resize(2);
  s.starts[1].theta = std::numbers::pi / 3;
  s.starts[0].phi = 1;
  s.starts[1].phi = phi2;
  return asymptoticHeadings(s, IntegratorOptions{1e-10, 1e-12}, 1e-6, 5000);
}

}  // namespace

TEST(BeanieHeadings, UnityPlatformSettlesNear190WithDifference012) {
  const HeadingsResult r = twoBeanies(1.0);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_TRUE(r.converged);
  EXPECT_NEAR(r.t_settle, 190, 5);
  ASSERT_EQ(r.theta_inf.size(), 2u);
  EXPECT_NEAR(r.dtheta, 0.12, 0.005);
  EXPECT_DOUBLE_EQ(r.dtheta, r.theta_inf[1] - r.theta_inf[0]);
}

TEST(BeanieHeadings, DifferenceGrowsWithPlatformMass) {
  const HeadingsResult light = twoBeanies(0.1), unity = twoBeanies(1.0), heavy = twoBeanies(10.0);
  for (const HeadingsResult* r : {&light, &unity, &heavy}) {
    ASSERT_TRUE(r->ok) << r->error;
    EXPECT_TRUE(r->converged);
  }
  EXPECT_LT(std::abs(light.dtheta), std::abs(unity.dtheta));
  EXPECT_LT(std::abs(unity.dtheta), std::abs(heavy.dtheta));
  // entrainment (≤ π/20) only for a light platform
  EXPECT_LT(std::abs(light.dtheta), std::numbers::pi / 20);
  EXPECT_GT(std::abs(heavy.dtheta), std::numbers::pi / 20);
}

TEST(BeanieHeadings, DifferenceDependsOnTheInitialRotorAngles) {
  // the thesis says the final headings do not depend on the rotors' initial angles; with the
  // second rotor at φ(0) = 1 instead of 0.5 (M/m = 1) the headings end 0.224 rad apart, not 0.12
  const HeadingsResult r = twoBeanies(1.0, 1.0);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_TRUE(r.converged);
  EXPECT_NEAR(r.dtheta, 0.224, 0.005);
}

TEST(BeanieHeadings, StopsAtTMaxWhenNotSettled) {
  BeanieSystemSpec s;
  s.beanies.resize(2);
  s.starts.resize(2);
  s.starts[0].phi = 1;
  const HeadingsResult r = asymptoticHeadings(s, IntegratorOptions{1e-10, 1e-12}, 1e-6, 30);
  EXPECT_TRUE(r.ok);
  EXPECT_FALSE(r.converged);
}
