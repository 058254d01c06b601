// Beanie platform invariants: energy, momentum and wheel constraints; tether; failure reports.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "sim/beanie_system.h"

using namespace ambient::sim;

namespace {

const IntegratorOptions kTight{1e-10, 1e-12};

// largest drift of energy and momentum, and the largest wheel residual, sampled every second
struct Drift {
  double energy = 0, momentum = 0, residual = 0;
};

Drift drift(const BeanieSystemSpec& spec, double t_end) {
  BeanieRun run(spec, kTight);
  const BeanieDiagnostics d0 = run.system().diagnostics(0, run.state());
  Drift d;
  for (double t = 1; t <= t_end; t += 1) {
    EXPECT_TRUE(run.advanceTo(t)) << run.status().message;
    const BeanieDiagnostics di = run.system().diagnostics(t, run.state());
    d.energy = std::max(d.energy, std::abs(di.energy - d0.energy));
    d.momentum = std::max(d.momentum, (di.momentum - d0.momentum).norm());
    d.residual = std::max(d.residual, di.constraint_residual);
  }
  return d;
}

// a consistent start: ẏ chosen so that the wheel constraint holds
BeanieStart movingStart(double theta, double phi, double xd, double thetad, double phid, double a) {
  BeanieStart s;
  s.theta = theta;
  s.phi = phi;
  s.xd = xd;
  s.thetad = thetad;
  s.phid = phid;
  s.yd = (a * thetad + xd * std::sin(theta)) / std::cos(theta);
  return s;
}

}  // namespace

TEST(BeanieConservation, FreeSingleBeanieFromRest) {
  BeanieSystemSpec spec;
  spec.beanies.resize(1);
  spec.starts.resize(1);
  spec.starts[0].phi = 1;
  const Drift d = drift(spec, 300);
  EXPECT_LE(d.energy, 1e-9);
  EXPECT_LE(d.momentum, 1e-9);
  EXPECT_LE(d.residual, 1e-7);
}

TEST(BeanieConservation, FreeTwoBeaniesWithInitialRates) {
  BeanieSystemSpec spec;
  spec.platform.M = 1.7;
  spec.platform.xd = 0.2;
  spec.platform.yd = -0.1;
  spec.beanies = {{1.2, 0.7, 0.9, 0.8, 1.5}, {0.8, 1.1, 0.5, 1.3, 0.6}};
  spec.starts = {movingStart(0.4, 0.9, 0.3, 0.2, -0.5, 0.8),
                 movingStart(-1.1, -0.4, -0.2, -0.3, 0.7, 1.3)};
  const BeanieSystem sys(spec);
  EXPECT_LT(sys.diagnostics(0, sys.initialState()).constraint_residual, 1e-15);
  const Drift d = drift(spec, 300);
  EXPECT_LE(d.energy, 1e-9);
  EXPECT_LE(d.momentum, 1e-9);
  EXPECT_LE(d.residual, 1e-7);
}

TEST(BeanieConservation, InconsistentStartIsProjectedKeepingMomentum) {
  // a sideways start velocity violates the wheel; the grip impulse removes it
  BeanieSystemSpec spec;
  spec.beanies.resize(1);
  spec.starts.resize(1);
  spec.starts[0].theta = 0.5;
  spec.starts[0].yd = 1.0;
  const BeanieSystem sys(spec);
  const Eigen::VectorXd y = sys.initialState();
  const BeanieDiagnostics d = sys.diagnostics(0, y);
  EXPECT_LT(d.constraint_residual, 1e-14);
  // momentum as given: beanie 1·(0, 1) relative to a platform at rest
  EXPECT_NEAR(d.momentum.x(), 0.0, 1e-14);
  EXPECT_NEAR(d.momentum.y(), 1.0, 1e-14);
  EXPECT_NE(sys.beanie(y, 0).yd, 1.0);
}

TEST(BeanieConservation, TetheredEnergyWithAndWithoutDamper) {
  BeanieSystemSpec spec;
  spec.platform.drive = PlatformDrive::Tethered;
  spec.platform.K = 2.0;
  spec.platform.x = 0.5;
  spec.beanies.resize(1);
  spec.starts.resize(1);
  spec.starts[0].phi = 1;
  // undamped: the tether spring is part of the conserved energy (the tether's oscillation
  // costs accuracy: 2.2e-9 of E = 0.75 measured over 200 s at rtol 1e-10)
  const Drift d = drift(spec, 200);
  EXPECT_LE(d.energy, 1e-8);
  EXPECT_GT(d.momentum, 0.1);  // the tether exchanges momentum with the world
  EXPECT_LE(d.residual, 1e-7);

  // damped: energy never increases and ends well below the start
  spec.platform.c = 0.2;
  BeanieRun run(spec, kTight);
  double e_prev = run.system().diagnostics(0, run.state()).energy;
  const double e0 = e_prev;
  for (double t = 0.5; t <= 100; t += 0.5) {
    ASSERT_TRUE(run.advanceTo(t));
    const double e = run.system().diagnostics(t, run.state()).energy;
    EXPECT_LE(e, e_prev + 1e-10) << "t = " << t;
    e_prev = e;
  }
  EXPECT_LT(e_prev, 0.5 * e0);
}

TEST(BeanieFailure, NanParameterIsReportedNotStepped) {
  BeanieSystemSpec spec;
  spec.beanies.resize(1);
  spec.starts.resize(1);
  spec.starts[0].phi = 1;
  spec.beanies[0].k = std::numeric_limits<double>::quiet_NaN();
  BeanieRun run(spec, kTight);
  EXPECT_FALSE(run.advanceTo(10));
  EXPECT_FALSE(run.status().ok);
  EXPECT_EQ(run.status().t_fail, 0.0);
  EXPECT_NE(run.status().message.find("t = 0"), std::string::npos) << run.status().message;
}

TEST(BeanieFailure, BlowUpMidRunStopsWithTheTime) {
  // an anti-spring tether drives the system into a singularity shortly after t = 0.3
  BeanieSystemSpec spec;
  spec.platform.drive = PlatformDrive::Tethered;
  spec.platform.K = -1e4;
  spec.beanies.resize(1);
  spec.starts.resize(1);
  spec.starts[0].phi = 1;
  IntegratorOptions options = kTight;
  options.max_steps = 20000;
  BeanieRun run(spec, options);
  EXPECT_FALSE(run.advanceTo(100));
  EXPECT_FALSE(run.status().ok);
  EXPECT_GT(run.status().t_fail, 0.0);
  EXPECT_LT(run.status().t_fail, 100.0);
  EXPECT_NE(run.status().message.find("at t = "), std::string::npos);
  EXPECT_LE(run.time(), run.status().t_fail);
  EXPECT_TRUE(run.state().allFinite());
}
