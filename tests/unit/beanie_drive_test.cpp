// Driven platforms: servo reference speed and band edges (full sweep), M independence, the
// holonomic and accel readings.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "sim/beanie_metrics.h"

using namespace ambient::sim;

namespace {

const IntegratorOptions kTight{1e-10, 1e-12};

BeanieSystemSpec driven(PlatformDrive drive, double M = 1) {
  BeanieSystemSpec s;
  s.platform.drive = drive;
  s.platform.M = M;
  s.beanies.resize(1);
  s.starts.resize(1);
  return s;
}

double xiBar(PlatformDrive drive, double omega, double M = 1) {
  BeanieSystemSpec s = driven(drive, M);
  s.platform.omega = omega;
  const ForwardSpeedResult r = meanForwardSpeed(s, kTight, 400, 3, SpeedFrame::Platform, 0);
  EXPECT_TRUE(r.ok) << r.error;
  return r.xi_mean;
}

// how far the heading swings over [400, 800] s (rad, sampled every 0.5 s): bounded while the
// beanie is locked in the band, growing without bound while it keeps turning
double headingSwing(PlatformDrive drive, double omega, double M = 1) {
  BeanieSystemSpec s = driven(drive, M);
  s.platform.omega = omega;
  BeanieRun run(s, kTight);
  double lo = INFINITY, hi = -INFINITY;
  for (double t = 400; t <= 800; t += 0.5) {
    EXPECT_TRUE(run.advanceTo(t)) << run.status().message;
    const double th = run.system().beanie(run.state(), 0).theta;
    lo = std::min(lo, th);
    hi = std::max(hi, th);
  }
  return hi - lo;
}

}  // namespace

TEST(BeanieServo, ReferenceMeanSpeed) {
  EXPECT_NEAR(xiBar(PlatformDrive::Servo, 1.2) / 11.7138084, 1.0, 1e-4);
}

TEST(BeanieServo, BandEdgesOnTheFullGrid) {
  // ω on linspace(0.1, 2.0, 71); the band lies between ω_nat = 1 and ω_mod = √2
  std::vector<double> omega;
  for (int i = 0; i < 71; ++i) omega.push_back(0.1 + 1.9 * i / 70);
  const std::vector<ForwardSpeedResult> r = forwardSpeedSweep(
      driven(PlatformDrive::Servo), kTight, omega, 400, 3, SpeedFrame::Platform, 0, 2);
  ASSERT_EQ(r.size(), omega.size());
  int last_below = -1, first_above = -1;
  for (int i = 0; i < 71; ++i) {
    ASSERT_TRUE(r[i].ok) << r[i].error;
    if (omega[i] < 1.0) last_below = i;
    if (first_above < 0 && omega[i] > std::sqrt(2.0)) first_above = i;
    const bool inside = omega[i] > 1.0 && omega[i] < std::sqrt(2.0);
    if (inside) EXPECT_GT(r[i].xi_mean, 4.0) << "ω = " << omega[i];
    else EXPECT_LT(std::abs(r[i].xi_mean), 2.5) << "ω = " << omega[i];
  }
  // the grid points on both sides of each edge
  EXPECT_LT(std::abs(r[last_below].xi_mean), 2.5);
  EXPECT_GT(r[last_below + 1].xi_mean, 8.0);
  EXPECT_GT(r[first_above - 1].xi_mean, 4.0);
  EXPECT_LT(std::abs(r[first_above].xi_mean), 2.5);

  // a sweep point does not depend on the thread count
  const std::vector<double> few = {omega[34], omega[48]};
  const auto serial = forwardSpeedSweep(driven(PlatformDrive::Servo), kTight, few, 400, 3,
                                        SpeedFrame::Platform, 0, 1);
  EXPECT_EQ(serial[0].xi_mean, r[34].xi_mean);
  EXPECT_EQ(serial[1].xi_mean, r[48].xi_mean);
}

TEST(BeanieServo, BeanieMotionDoesNotDependOnPlatformMass) {
  BeanieSystemSpec light = driven(PlatformDrive::Servo, 1.0);
  BeanieSystemSpec heavy = driven(PlatformDrive::Servo, 10.0);
  light.platform.omega = heavy.platform.omega = 1.2;
  BeanieRun a(light, kTight), b(heavy, kTight);
  ASSERT_TRUE(a.advanceTo(100));
  ASSERT_TRUE(b.advanceTo(100));
  const BeaniePose pa = a.system().beanie(a.state(), 0), pb = b.system().beanie(b.state(), 0);
  EXPECT_GT(std::abs(pa.x) + std::abs(pa.y), 10.0);  // it did travel
  EXPECT_NEAR(pa.x, pb.x, 1e-6);
  EXPECT_NEAR(pa.y, pb.y, 1e-6);
  EXPECT_NEAR(pa.theta, pb.theta, 1e-8);
  EXPECT_NEAR(pa.phi, pb.phi, 1e-8);
  // the drive constraint holds (position and velocity level)
  EXPECT_LT(a.system().diagnostics(100, a.state()).constraint_residual, 1e-7);
  // but the force needed does depend on M
  const KktSolution ka = a.system().solve(100, a.state()), kb = b.system().solve(100, b.state());
  ASSERT_EQ(ka.mu.size(), 2);
  EXPECT_GT((ka.mu - kb.mu).norm(), 1e-3);
}

TEST(BeanieHolonomic, UpperEdgeNear136AndDependsOnMass) {
  // ξ̄ cannot place this edge: below it ξ̄ falls smoothly to about 0.5 at ω = 1.35 (T = 400),
  // inside the out-of-band noise |ξ̄| < 2.5. The heading can: inside the band it stays locked
  // (it swings over less than 2 rad), outside it keeps turning (measured over [400, 800] s at
  // M = 1: 1.84 rad at ω = 1.34, 1.96 at 1.35, 17.0 at 1.36, 25.3 at 1.37)
  EXPECT_GT(xiBar(PlatformDrive::Holonomic, 1.24), 5.0);
  EXPECT_LT(headingSwing(PlatformDrive::Holonomic, 1.34), 2.5);
  EXPECT_GT(headingSwing(PlatformDrive::Holonomic, 1.37), 10.0);
  // the servo reading is still in its band there (its edge is √2)
  EXPECT_LT(headingSwing(PlatformDrive::Servo, 1.37), 2.5);
  const double w_out = 1.4 + 1.0 / 350;  // the servo grid point 1.40286
  EXPECT_LT(std::abs(xiBar(PlatformDrive::Holonomic, w_out)), 2.5);
  EXPECT_GT(xiBar(PlatformDrive::Servo, w_out), 4.0);
  // a heavier platform moves the edge down (M = 10: between 1.20 and 1.25)
  EXPECT_GT(headingSwing(PlatformDrive::Holonomic, 1.30, 10.0), 10.0);
  EXPECT_LT(std::abs(xiBar(PlatformDrive::Holonomic, 1.24, 10.0)), 2.5);
}

TEST(BeanieAccel, NoBand) {
  // the frozen-heading reading propels outside the servo band too, faster with ω
  EXPECT_GT(xiBar(PlatformDrive::Accel, 0.8), 2.5);
  const double a12 = xiBar(PlatformDrive::Accel, 1.2), a16 = xiBar(PlatformDrive::Accel, 1.6);
  const double a20 = xiBar(PlatformDrive::Accel, 2.0);
  EXPECT_LT(a12, a16);
  EXPECT_LT(a16, a20);
  EXPECT_GT(a20, 10.0);
  EXPECT_LT(std::abs(xiBar(PlatformDrive::Servo, 2.0)), 2.5);
}

TEST(BeanieServo, BadArgumentsAndFailedRunsAreReported) {
  BeanieSystemSpec s = driven(PlatformDrive::Servo);
  ForwardSpeedResult r = meanForwardSpeed(s, kTight, 10, 3, SpeedFrame::Platform, 0);
  EXPECT_FALSE(r.ok);  // T shorter than three periods
  EXPECT_FALSE(r.error.empty());
  s.platform.amplitude = std::nan("");
  r = meanForwardSpeed(s, kTight, 400, 3, SpeedFrame::World, 0);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.error.find("t = 0"), std::string::npos) << r.error;
}
