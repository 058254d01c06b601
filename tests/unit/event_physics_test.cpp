// Timed events act on the equations as the model says (docs/model/*.md, "Timed events"): a force
// F on the free platform or on a beanie changes the total linear momentum by F·Δt and nothing
// else does, switching exactly at its ends however the run is sampled; a vortex put in adds its
// share of the impulse with the body's velocity kept, and everything is conserved afterwards; a
// manual ejection is the controller's ejection with the same (Γ, α).
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <string>

#include "scene/load_scene.h"
#include "sim/beanie_system.h"
#include "sim/vortex_system.h"

namespace ambient {
namespace {

scene::SceneSpec fromText(const std::string& text, const std::vector<std::string>& sets = {}) {
  return scene::SceneDocument::fromText("events.toml", text).spec(sets);
}

// two beanies on a free platform, already moving
const std::string kBeanies = R"(
[scene]
system = "beanie"
[simulate]
t_end = 4.0
[platform]
M = 2.0
[[beanie]]
x = 0.5
thetad = 0.3
phid = 1.0
[[beanie]]
x = -0.5
theta = 1.0
phi = 0.4
)";

Eigen::Vector2d momentumAt(sim::BeanieRun& run, double t) {
  EXPECT_TRUE(run.advanceTo(t)) << run.status().message;
  return run.system().diagnostics(t, run.state()).momentum;
}

void expectNear(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double tol, const std::string& what) {
  EXPECT_NEAR(a.x(), b.x(), tol) << what;
  EXPECT_NEAR(a.y(), b.y(), tol) << what;
}

void checkImpulseOfAForce(const std::string& target) {
  // F = (1.5, -0.8) N during [1, 1.6) s
  const scene::SceneSpec spec = fromText(kBeanies + "[[event]]\nkind = \"force\"\nt = 1.0\nduration = 0.6\nfx = 1.5\nfy = -0.8\n" + target);
  sim::BeanieRun run(spec.beanie(), spec.simulate.integrator());
  const Eigen::Vector2d F(1.5, -0.8);
  const Eigen::Vector2d j0 = momentumAt(run, 0);
  const Eigen::Vector2d before = momentumAt(run, 0.999);
  const Eigen::Vector2d inside = momentumAt(run, 1.25);  // a sample inside the interval
  const Eigen::Vector2d after = momentumAt(run, 1.6);
  const Eigen::Vector2d end = momentumAt(run, 4.0);
  const double tol = 1e-7;
  expectNear(before, j0, tol, "conserved before the force");
  expectNear(inside, j0 + F * 0.25, tol, "F·(t − t0) inside the interval");
  expectNear(after, j0 + F * 0.6, tol, "F·Δt after the interval");
  expectNear(end, after, tol, "conserved after the force");
  EXPECT_GT((after - j0).norm(), 0.5);
}

TEST(ForceEvent, OnTheFreePlatformChangesTheMomentumByFTimesDt) { checkImpulseOfAForce("target = \"platform\"\n"); }

TEST(ForceEvent, OnABeanieChangesTheMomentumByFTimesDt) { checkImpulseOfAForce("target = \"beanie\"\nbeanie = 2\n"); }

TEST(ForceEvent, OnABeanieMovesThatBeanieMostAndChangesItsPath) {
  const scene::SceneSpec plain = fromText(kBeanies);
  const scene::SceneSpec pushed = fromText(kBeanies + "[[event]]\nkind = \"force\"\ntarget = \"beanie\"\nbeanie = 2\nt = 1.0\nduration = 0.5\nfy = 3.0\n");
  sim::BeanieRun a(plain.beanie(), plain.simulate.integrator()), b(pushed.beanie(), pushed.simulate.integrator());
  ASSERT_TRUE(a.advanceTo(0.9) && b.advanceTo(0.9));
  // nothing happens before the event (the steps just before it end at its start instead)
  EXPECT_LT((a.state() - b.state()).lpNorm<Eigen::Infinity>(), 1e-8);
  ASSERT_TRUE(a.advanceTo(3) && b.advanceTo(3));
  const Eigen::Vector2d pa = b.system().platformPosition(a.state()), pb = b.system().platformPosition(b.state());
  const sim::BeaniePose a2 = a.system().beanie(a.state(), 1), b2 = b.system().beanie(b.state(), 1);
  EXPECT_GT(std::hypot(pb.x() + b2.x - pa.x() - a2.x, pb.y() + b2.y - pa.y() - a2.y), 0.1);
}

TEST(ForceEvent, SwitchesExactlyAtItsEndsHoweverTheRunIsSampled) {
  // one sample at the end, or a sample every 7 ms (steps cut at other places): the same state,
  // as every piece of the run ends at a switch of the force
  const scene::SceneSpec spec = fromText(kBeanies + "[[event]]\nkind = \"force\"\nt = 1.003\nduration = 0.61\nfx = 2.0\n");
  sim::BeanieRun coarse(spec.beanie(), spec.simulate.integrator()), fine(spec.beanie(), spec.simulate.integrator());
  for (double t = 0; t < 4; t += 0.007) ASSERT_TRUE(fine.advanceTo(t));
  ASSERT_TRUE(fine.advanceTo(4) && coarse.advanceTo(4));
  EXPECT_LT((fine.state() - coarse.state()).lpNorm<Eigen::Infinity>(), 1e-7);
}

// a cylinder at rest with one vortex, no controller
const std::string kVortex = R"(
[scene]
system = "vortex"
[simulate]
t_end = 4.0
[body]
R = 1.0
u = 0.2
[[vortex]]
x = 2.5
y = 1.0
kappa = 0.5
[ejection]
controller = "none"
)";

TEST(VortexEvent, AddsItsShareOfTheImpulseAndKeepsTheBodysVelocity) {
  const double gamma = 0.8;
  const scene::SceneSpec spec = fromText(kVortex + "[[event]]\nkind = \"vortex\"\nt = 1.5\nx = -2.0\ny = 0.7\ngamma = 0.8\n");
  sim::VortexRun run(spec.vortex(), spec.simulate.integrator());
  ASSERT_TRUE(run.advanceTo(0));
  const std::complex<double> L0 = run.state().impulse();
  ASSERT_TRUE(run.advanceTo(1.4999999));
  const sim::VortexState before = run.state();
  EXPECT_NEAR(std::abs(before.impulse() - L0), 0, 1e-12);
  ASSERT_TRUE(run.advanceTo(1.5));
  const sim::VortexState at = run.state();
  ASSERT_EQ(at.size(), 2);
  EXPECT_DOUBLE_EQ(at.kappa()[1], gamma);
  // the Kelvin impulse of the new vortex and its image, −iΓ(ζ − R²/conj(ζ − z_c)), at the
  // centre of the moment (the centre barely moves in 0.1 µs)
  const std::complex<double> zeta{-2.0, 0.7}, I{0, 1};
  const std::complex<double> expected = -I * gamma * (zeta - at.radius() * at.radius() / std::conj(zeta - at.centre()));
  const sim::VortexDiagnostics d = at.diagnostics();
  EXPECT_NEAR(d.Lx - L0.real(), expected.real(), 1e-6);
  EXPECT_NEAR(d.Ly - L0.imag(), expected.imag(), 1e-6);
  EXPECT_NEAR(std::abs(at.bodyVelocity() - before.bodyVelocity()), 0, 1e-6);
  // conserved afterwards: impulse, energy, circulation
  ASSERT_TRUE(run.advanceTo(4));
  const sim::VortexDiagnostics e = run.state().diagnostics();
  EXPECT_NEAR(e.Lx, d.Lx, 1e-8);
  EXPECT_NEAR(e.Ly, d.Ly, 1e-8);
  EXPECT_NEAR(e.energy, d.energy, 1e-6 * std::abs(d.energy));
  EXPECT_DOUBLE_EQ(run.state().kappa()[0] + run.state().kappa()[1], 0.5 + gamma);
}

TEST(EjectionEvent, IsTheControllersEjectionWithTheSameGammaAndAlpha) {
  const std::string body = "[scene]\nsystem = \"vortex\"\n[simulate]\nt_end = 3.0\n[body]\nu = 0.3\n";
  const scene::SceneSpec controller = fromText(
      body + "[ejection]\ncontroller = \"schedule\"\nd = 0.2\nschedule = [{t = 1.25, gamma = 0.7, alpha = 0.4}]\n");
  const scene::SceneSpec manual = fromText(
      body + "[ejection]\ncontroller = \"none\"\nd = 0.2\n[[event]]\nkind = \"ejection\"\nt = 1.25\ngamma = 0.7\nalpha = 0.4\n");
  sim::VortexRun a(controller.vortex(), controller.simulate.integrator());
  sim::VortexRun b(manual.vortex(), manual.simulate.integrator());
  for (double t : {1.0, 1.25, 2.0, 3.0}) {
    ASSERT_TRUE(a.advanceTo(t) && b.advanceTo(t));
    EXPECT_EQ(a.state().x(), b.state().x()) << t;
    EXPECT_EQ(a.state().y(), b.state().y()) << t;
    EXPECT_EQ(a.state().centre(), b.state().centre()) << t;
    EXPECT_EQ(a.state().impulse(), b.state().impulse()) << t;
  }
  ASSERT_EQ(b.ejections().size(), 1u);
  EXPECT_EQ(b.ejections()[0].t, 1.25);
  EXPECT_EQ(b.ejections()[0].gamma, 0.7);
  EXPECT_EQ(a.state().size(), 2);
}

TEST(EjectionEvent, TakesTheScenesGammaAndAlphaByDefault) {
  const scene::SceneSpec spec = fromText(
      "[scene]\nsystem = \"vortex\"\n[simulate]\nt_end = 3.0\n[ejection]\ncontroller = \"fixed\"\ngamma = 0.9\n"
      "alpha = 1.1\ncount = 0\n[[event]]\nkind = \"ejection\"\nt = 2.0\n");
  ASSERT_EQ(spec.vortex().manual_ejections.size(), 1u);
  EXPECT_EQ(spec.vortex().manual_ejections[0].gamma, 0.9);
  EXPECT_EQ(spec.vortex().manual_ejections[0].alpha, 1.1);
}

// A branch (continueWith) takes the new spec's events from the branch time on: continued with
// the same spec, before or inside a force, the run ends where the unbranched one does; with a
// force added, the momentum changes by the part of F·Δt after the branch time.
TEST(EventsAcrossABranch, AForceHoldsFromTheBranchTimeOn) {
  const std::string force = "[[event]]\nkind = \"force\"\nt = 1.0\nduration = 0.6\nfx = 1.5\nfy = -0.8\ntarget = \"platform\"\n";
  const scene::SceneSpec plain = fromText(kBeanies), forced = fromText(kBeanies + force);
  sim::BeanieRun straight(forced.beanie(), forced.simulate.integrator());
  ASSERT_TRUE(straight.advanceTo(4));
  for (double at : {0.5, 1.25}) {
    sim::BeanieRun run(forced.beanie(), forced.simulate.integrator());
    ASSERT_TRUE(run.advanceTo(at));
    ASSERT_TRUE(run.continueWith(forced.beanie()));
    ASSERT_TRUE(run.advanceTo(4));
    EXPECT_LT((run.state() - straight.state()).lpNorm<Eigen::Infinity>(), 1e-6) << "branch at " << at;
  }
  // no force before the branch at 1.25, the force after it: F·(1.6 − 1.25)
  sim::BeanieRun late(plain.beanie(), plain.simulate.integrator());
  const Eigen::Vector2d j0 = momentumAt(late, 1.25);
  ASSERT_TRUE(late.continueWith(forced.beanie()));
  expectNear(momentumAt(late, 4.0) - j0, 0.35 * Eigen::Vector2d(1.5, -0.8), 1e-6, "late force");
}

TEST(EventsAcrossABranch, AVortexPutInAfterTheBranchTimeIsPutIn) {
  const std::string drop = "[[event]]\nkind = \"vortex\"\nt = 1.5\nx = -2.0\ny = 0.7\ngamma = 0.8\n";
  const scene::SceneSpec plain = fromText(kVortex), dropped = fromText(kVortex + drop);
  // before the event's time: it happens after the branch; after it: it counts as done
  for (double at : {1.0, 2.0}) {
    sim::VortexRun run(plain.vortex(), plain.simulate.integrator());
    ASSERT_TRUE(run.advanceTo(at));
    ASSERT_TRUE(run.continueWith(dropped.vortex()));
    ASSERT_TRUE(run.advanceTo(4));
    EXPECT_EQ(run.state().size(), at < 1.5 ? 2 : 1) << "branch at " << at;
  }
}

}  // namespace
}  // namespace ambient
