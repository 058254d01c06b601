// Single beanie on a free platform: reference values, the r_∞ law, the corrected eq. 3.16.
#include <gtest/gtest.h>

#include <cmath>

#include "sim/beanie_momenta.h"
#include "sim/beanie_system.h"

using namespace ambient::sim;

namespace {

const IntegratorOptions kTight{1e-10, 1e-12};

BeanieSystemSpec single(const BeanieParams& b, double M, double phi0) {
  BeanieSystemSpec s;
  s.platform.M = M;
  s.beanies = {b};
  s.starts.resize(1);
  s.starts[0].phi = phi0;
  return s;
}

}  // namespace

TEST(BeanieMomenta, PassiveReferenceValues) {
  BeanieRun run(single(BeanieParams{}, 1.0, 1.0), kTight);
  ASSERT_TRUE(run.advanceTo(50));
  const BeaniePose b = run.system().beanie(run.state(), 0);
  EXPECT_NEAR(b.theta, 0.3844401153771282, 1e-7);
  EXPECT_NEAR(b.phi, 0.015653927559032735, 1e-7);
  EXPECT_NEAR(b.x, 55.11855018051834, 1e-7);
  EXPECT_NEAR(run.system().diagnostics(50, run.state()).J_LT[0], 0.7069251149258425, 1e-7);
  ASSERT_TRUE(run.advanceTo(300));
  EXPECT_NEAR(run.system().diagnostics(300, run.state()).J_LT[0], 0.7071067811865, 1e-9);
}

TEST(BeanieMomenta, RInfinityLawForSeveralParameterSetsAndBothSigns) {
  // from rest: J_RW → 0, φ → 0, J_LT → d·r_∞ = |φ(0)| sqrt(k m M/(m+M)) (energy into translation)
  struct Case {
    BeanieParams b;
    double M;
  };
  const Case cases[] = {{{1, 1, 1, 1, 1}, 1.0}, {{2, 0.5, 1.5, 0.7, 3}, 0.5},
                        {{0.8, 1.2, 0.6, 1.3, 0.5}, 4.0}};
  for (const Case& c : cases) {
    for (double phi0 : {1.0, -0.6}) {
      BeanieRun run(single(c.b, c.M, phi0), kTight);
      ASSERT_TRUE(run.advanceTo(800)) << run.status().message;
      const BeanieDiagnostics d = run.system().diagnostics(800, run.state());
      const BeaniePose p = run.system().beanie(run.state(), 0);
      const double d_const = reducedConstants(c.b, c.M).d;
      const double r_inf =
          std::abs(phi0) / d_const * std::sqrt(c.b.k * c.b.m * c.M / (c.b.m + c.M));
      const std::string where = "m=" + std::to_string(c.b.m) + " phi0=" + std::to_string(phi0);
      EXPECT_NEAR(d.J_LT[0], d_const * r_inf, 1e-7) << where;
      EXPECT_NEAR(d.J_RW[0], 0.0, 1e-7) << where;
      EXPECT_NEAR(p.phi, 0.0, 1e-7) << where;
      EXPECT_NEAR(p.thetad, 0.0, 1e-7) << where;
    }
  }
}

TEST(BeanieMomenta, CorrectedEquation316AlongATrajectory) {
  // a generic beanie with a moving platform, so that J_X and J_Y are not zero
  const BeanieParams b{1.3, 0.7, 0.9, 0.6, 1.4};
  const double M = 2.1;
  BeanieSystemSpec spec = single(b, M, 0.8);
  spec.platform.xd = 0.4;
  spec.platform.yd = -0.3;
  spec.starts[0].phid = 0.5;
  BeanieRun run(spec, kTight);

  // momenta from the simulation at time t
  auto momenta = [&](double t) {
    EXPECT_TRUE(run.advanceTo(t));
    const BeanieDiagnostics d = run.system().diagnostics(t, run.state());
    return BeanieMomenta{d.J_LT[0], d.J_RW[0], d.J_X, d.J_Y,
                         run.system().beanie(run.state(), 0).phid};
  };
  const double h = 1e-3;
  double largest_rate = 0;
  for (double t = 1; t <= 40; t += 1.3) {
    // central differences of dense samples against the formulas at the midpoint
    const BeanieMomenta m0 = momenta(t - h);
    const BeanieMomenta m1 = momenta(t);
    const double thetad = run.system().beanie(run.state(), 0).thetad;
    const BeanieMomenta m2 = momenta(t + h);
    const MomentumRates r = momentumRates(b, M, m1);
    EXPECT_NEAR(r.thetad, thetad, 1e-9) << "t = " << t;
    EXPECT_NEAR(r.J_LT, (m2.J_LT - m0.J_LT) / (2 * h), 1e-6) << "t = " << t;
    EXPECT_NEAR(r.J_RW, (m2.J_RW - m0.J_RW) / (2 * h), 1e-6) << "t = " << t;
    EXPECT_NEAR(r.J_X, (m2.J_X - m0.J_X) / (2 * h), 1e-6) << "t = " << t;
    EXPECT_NEAR(r.J_Y, (m2.J_Y - m0.J_Y) / (2 * h), 1e-6) << "t = " << t;
    largest_rate = std::max({largest_rate, std::abs(r.J_LT), std::abs(r.J_X), std::abs(r.J_Y)});
  }
  EXPECT_GT(largest_rate, 1e-2);  // the check was not vacuous
}
