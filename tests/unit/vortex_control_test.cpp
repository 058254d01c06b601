// PD control on vortex strength (thesis §5.3), the vector PD law and the ejection records.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>

#include "sim/vortex_system.h"

using namespace ambient::sim;
using C = std::complex<double>;

namespace {

struct PdResult {
  double max_progress = 0;   // largest projection on the start→target line, in units of |z_d|
  double final_error = 0;    // |z_d − z_c| / |z_d| after the last ejection
  double final_speed = 0;
  int ejections = 0;
  bool ok = false;
};

PdResult runPd(EjectionController controller, double kd) {
  VortexSystemSpec s;
  s.body.m = std::numbers::pi;
  s.ejection.controller = controller;
  s.ejection.count = 50;
  s.ejection.kd = kd;
  // rtol 1e-10: at 1e-8 the integration error lets a tight same-sign pair (separation ~2e-3)
  // spiral together and the steps collapse; a step cap turns any such case into a failure
  IntegratorOptions opt{1e-10, 1e-12};
  opt.max_steps = 3'000'000;
  VortexRun run(s, opt);
  const C zd{1, 1}, unit = zd / std::abs(zd);
  PdResult r;
  for (int i = 1; i <= 510; ++i) {
    if (!run.advanceTo(0.1 * i)) {
      ADD_FAILURE() << run.status().message;
      return r;
    }
    const double p = std::real(std::conj(unit) * run.state().centre()) / std::abs(zd);
    r.max_progress = std::max(r.max_progress, p);
  }
  r.final_error = std::abs(zd - run.state().centre()) / std::abs(zd);
  r.final_speed = std::abs(run.state().bodyVelocity());
  r.ejections = static_cast<int>(run.ejections().size());
  r.ok = true;
  return r;
}

}  // namespace

TEST(VortexControl, ThesisGainsOvershootAndDoNotSettle) {
  const PdResult r = runPd(EjectionController::Pd, 1.15);
  ASSERT_TRUE(r.ok);
  EXPECT_EQ(r.ejections, 50);
  EXPECT_GT(r.max_progress, 1.3);   // well past the set-point
  EXPECT_GT(r.final_error, 0.2);    // still far from it after 50 ejections
}

TEST(VortexControl, LargerDerivativeGainIsNearlyCriticallyDamped) {
  const PdResult r = runPd(EjectionController::Pd, 6.0);
  ASSERT_TRUE(r.ok);
  EXPECT_LT(r.max_progress, 1.05);   // little or no overshoot
  EXPECT_LT(r.final_error, 0.15);    // close to the target
}

TEST(VortexControl, PdCommandsPointTheRecoilAtTheSetPoint) {
  VortexSystemSpec s;
  s.body.m = std::numbers::pi;
  s.body.theta = 0.4;   // heading matters: α is in the body frame
  s.ejection.controller = EjectionController::Pd;
  s.ejection.count = 1;
  VortexRun run(s, {1e-8, 1e-10});
  ASSERT_TRUE(run.advanceTo(1.0));
  ASSERT_EQ(run.ejections().size(), 1u);
  const EjectionRecord& e = run.ejections()[0];
  // at rest at the origin: Γ = K_p |z_d|, ejection away from (1, 1), recoil towards it
  EXPECT_NEAR(e.gamma, 0.25 * std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(std::remainder(e.alpha + 0.4 - (-3 * std::numbers::pi / 4), 2 * std::numbers::pi),
              0.0, 1e-12);
  const C U = run.state().bodyVelocity();
  EXPECT_NEAR(std::arg(U), std::numbers::pi / 4, 1e-12);
}

TEST(VortexControl, VectorPdReachesTheSetPoint) {
  const PdResult r = runPd(EjectionController::VectorPd, 6.0);
  ASSERT_TRUE(r.ok);
  EXPECT_EQ(r.ejections, 50);
  EXPECT_LT(r.final_error, 0.15);
}

TEST(VortexControl, PdHasNoIntegralTermAndEachEjectionAddsFourRealStates) {
  // the thesis calls its law "PID", but it is PD. A body too heavy to move keeps a constant
  // error e = |z_d| = √2 and ė = 0, so every command must stay Γ = K_p e; an integral term
  // would make it grow with each ejection. Each ejection adds two vortices: four real states.
  VortexSystemSpec s;
  s.body.m = 1e12;   // kg/m: U stays below 1e-12 m/s
  s.ejection.controller = EjectionController::Pd;
  s.ejection.count = 10;
  VortexRun run(s, {1e-8, 1e-10});
  ASSERT_TRUE(run.advanceTo(10.5)) << run.status().message;
  ASSERT_EQ(run.ejections().size(), 10u);
  for (const EjectionRecord& e : run.ejections())
    EXPECT_NEAR(e.gamma, 0.25 * std::sqrt(2.0), 1e-9) << "t = " << e.t;
  EXPECT_EQ(run.state().x().size() + run.state().y().size(), 4u * 10u);
}
