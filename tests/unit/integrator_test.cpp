// Dormand–Prince: accuracy against closed forms, exact sample times, failure reporting.
#include <gtest/gtest.h>

#include <cmath>

#include "sim/integrator.h"

using ambient::sim::DormandPrince;
using ambient::sim::IntegratorOptions;

namespace {

// harmonic oscillator y'' = -y as a first-order system
void oscillator(double, const Eigen::VectorXd& y, Eigen::VectorXd& dy) {
  dy[0] = y[1];
  dy[1] = -y[0];
}

}  // namespace

TEST(Integrator, OscillatorMatchesCosineAtDenseSampleTimes) {
  DormandPrince dp(oscillator, IntegratorOptions{1e-10, 1e-12});
  dp.reset(0.0, Eigen::Vector2d(1.0, 0.0));
  Eigen::VectorXd y;
  // samples between steps use the continuous extension; all must match cos/sin closely
  double worst = 0;
  for (int i = 1; i <= 300; ++i) {
    const double t = 0.1 * i;
    ASSERT_TRUE(dp.advanceTo(t, y));
    worst = std::max(worst, std::abs(y[0] - std::cos(t)) + std::abs(y[1] + std::sin(t)));
  }
  EXPECT_LT(worst, 1e-8);
  EXPECT_GT(dp.acceptedSteps(), 10);
}

TEST(Integrator, HardStopLandsExactlyOnTheTarget) {
  DormandPrince dp(oscillator, IntegratorOptions{1e-8, 1e-10});
  dp.reset(0.0, Eigen::Vector2d(1.0, 0.0));
  Eigen::VectorXd y;
  ASSERT_TRUE(dp.advanceTo(2.5, y, true));
  EXPECT_EQ(dp.time(), 2.5);
  EXPECT_EQ(y, dp.state());
  EXPECT_NEAR(y[0], std::cos(2.5), 1e-7);
}

TEST(Integrator, ExponentialGrowthIsAccurateRelativeToScale) {
  DormandPrince dp([](double, const Eigen::VectorXd& y, Eigen::VectorXd& dy) { dy = y; },
                   IntegratorOptions{1e-10, 1e-12});
  dp.reset(0.0, Eigen::VectorXd::Constant(3, 1.0));
  Eigen::VectorXd y;
  ASSERT_TRUE(dp.advanceTo(10.0, y));
  EXPECT_NEAR(y[0] / std::exp(10.0), 1.0, 1e-8);
}

TEST(Integrator, BlowUpStopsWithTheTimeInTheMessage) {
  // y' = y², y(0) = 1 blows up at t = 1
  DormandPrince dp([](double, const Eigen::VectorXd& y, Eigen::VectorXd& dy) { dy = y.cwiseAbs2(); },
                   IntegratorOptions{1e-8, 1e-10});
  dp.reset(0.0, Eigen::VectorXd::Constant(1, 1.0));
  Eigen::VectorXd y;
  EXPECT_FALSE(dp.advanceTo(2.0, y));
  EXPECT_FALSE(dp.status().ok);
  EXPECT_NEAR(dp.status().t_fail, 1.0, 1e-3);
  EXPECT_NE(dp.status().message.find("at t = 1"), std::string::npos) << dp.status().message;
}

TEST(Integrator, NonFiniteInitialStateIsReported) {
  DormandPrince dp(oscillator);
  Eigen::Vector2d y0(std::nan(""), 0.0);
  dp.reset(3.0, y0);
  Eigen::VectorXd y;
  EXPECT_FALSE(dp.advanceTo(4.0, y));
  EXPECT_NE(dp.status().message.find("non-finite"), std::string::npos);
}

TEST(Integrator, ResetChangesDimension) {
  DormandPrince dp([](double, const Eigen::VectorXd& y, Eigen::VectorXd& dy) { dy = -y; });
  dp.reset(0.0, Eigen::VectorXd::Constant(2, 1.0));
  Eigen::VectorXd y;
  ASSERT_TRUE(dp.advanceTo(1.0, y, true));
  Eigen::VectorXd bigger(4);
  bigger << y, 2.0, 2.0;
  dp.reset(1.0, bigger);
  ASSERT_TRUE(dp.advanceTo(2.0, y));
  ASSERT_EQ(y.size(), 4);
  EXPECT_NEAR(y[0], std::exp(-2.0), 1e-7);
  EXPECT_NEAR(y[3], 2.0 * std::exp(-1.0), 1e-7);
}
