// The body's motion against quantities computed here from positions alone: the impulse
// c ż_c + P_v with ż_c by finite differences of the sampled centre (not the model's U), and
// Newton's law m z̈_c = F with F the pressure force of the Euler equations integrated round the
// wall. With Σκ ≠ 0 the second separates P_v's world-frame ζ_k from the all-relative z_k, which
// energy conservation and translation invariance cannot.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>
#include <vector>

#include "sim/vortex_system.h"

using namespace ambient::sim;
using C = std::complex<double>;

namespace {

constexpr double kPi = std::numbers::pi;
const IntegratorOptions kTight{1e-10, 1e-12};
const C kI{0, 1};

// three vortices, Σκ = 0.8 ≠ 0, round a free moving body (R = 1, m = π, c = 2π)
VortexSystemSpec threeVortices() {
  VortexSystemSpec s;
  s.body.u = 0.1;
  s.body.v = -0.05;
  s.vortices = {{1.5, 0.2, 1.0}, {-1.3, 0.9, -0.7}, {0.3, -2.0, 0.5}};
  return s;
}

// what a sample gives: the centre and the vortices' world positions
struct Snapshot {
  C zc;
  std::vector<C> zeta;
};

// samples at t0 + j h for j = −n … n, by the run's dense output
std::vector<Snapshot> sample(VortexRun& run, double t0, double h, int n) {
  std::vector<Snapshot> out;
  for (int j = -n; j <= n; ++j) {
    EXPECT_TRUE(run.advanceTo(t0 + j * h)) << run.status().message;
    const VortexState& s = run.state();
    Snapshot p{s.centre(), {}};
    for (int k = 0; k < s.size(); ++k) p.zeta.push_back({s.x()[k], s.y()[k]});
    out.push_back(p);
  }
  return out;
}

// fourth-order central difference of f at the middle of five points spaced h
template <class T>
T derivative5(const T& m2, const T& m1, const T& p1, const T& p2, double h) {
  return (m2 - p2 + 8.0 * (p1 - m1)) / (12.0 * h);
}

// ż_c at sample i (needs samples i ± 2)
C velocity(const std::vector<Snapshot>& s, int i, double h) {
  return derivative5(s[i - 2].zc, s[i - 1].zc, s[i + 1].zc, s[i + 2].zc, h);
}

// P_v = −i Σ κ_k (ζ_k − R²/conj(z_k)), R = 1: world ζ_k in the first term
C vortexImpulse(const Snapshot& s, const std::vector<double>& kappa) {
  C p = 0;
  for (size_t k = 0; k < kappa.size(); ++k)
    p += -kI * kappa[k] * (s.zeta[k] - 1.0 / std::conj(s.zeta[k] - s.zc));
  return p;
}

// w(Z) − w'(Z) at a world point Z between two snapshots (a, U) and (b, V) of the potential
// w(z) = −U/z − Σ (iκ/2π)[log(z − z_k) − log(z − 1/conj(z_k)) + log z], z = Z − z_c, R = 1.
// Each log is taken of a ratio close to 1, which keeps the branch continuous in time.
C potentialChange(C Z, const Snapshot& a, C U, const Snapshot& b, C V,
                  const std::vector<double>& kappa) {
  const C za = Z - a.zc, zb = Z - b.zc;
  C dw = -U / za + V / zb;
  for (size_t k = 0; k < kappa.size(); ++k) {
    const C ka = a.zeta[k] - a.zc, kb = b.zeta[k] - b.zc;
    const C logs = std::log((za - ka) / (zb - kb)) - std::log((za - 1.0 / std::conj(ka)) /
                                                              (zb - 1.0 / std::conj(kb))) +
                   std::log(za / zb);
    dw -= kI * kappa[k] / (2 * kPi) * logs;
  }
  return dw;
}

// the fluid velocity u + iv = conj(dw/dz) at z relative to the centre
C fluidVelocity(C z, const Snapshot& s, C U, const std::vector<double>& kappa) {
  C dwdz = U / (z * z);
  for (size_t k = 0; k < kappa.size(); ++k) {
    const C zk = s.zeta[k] - s.zc;
    dwdz -= kI * kappa[k] / (2 * kPi) * (1.0 / (z - zk) - 1.0 / (z - 1.0 / std::conj(zk)) + 1.0 / z);
  }
  return std::conj(dwdz);
}

// F = ∮ (∂Φ/∂t + ½|u|²) n ds (ρ = 1, p = −∂Φ/∂t − ½|u|² + const) on |z| = 1 at the middle
// sample c, Φ = Re w, ∂Φ/∂t at fixed world points by the five-point difference; trapezoid rule
C pressureForce(const std::vector<Snapshot>& s, int c, double h, const std::vector<double>& kappa) {
  const int n = 512;
  C U[5];
  for (int j = 0; j < 5; ++j) U[j] = velocity(s, c - 2 + j, h);
  C F = 0;
  for (int i = 0; i < n; ++i) {
    const C nrm = std::polar(1.0, 2 * kPi * i / n), Z = s[c].zc + nrm;
    C dw[5];
    for (int j = 0; j < 5; ++j) dw[j] = potentialChange(Z, s[c - 2 + j], U[j], s[c], U[2], kappa);
    const double phi_t = derivative5(dw[0], dw[1], dw[3], dw[4], h).real();
    const double q = 0.5 * std::norm(fluidVelocity(nrm, s[c], U[2], kappa));
    F += (phi_t + q) * nrm * (2 * kPi / n);
  }
  return F;
}

}  // namespace

TEST(VortexNewton, ImpulseFromFiniteDifferencesIsConstant) {
  // L = c ż_c + P_v with ż_c differenced from the sampled centre, every 0.5 s over 20 s: the
  // model's U must be the centre's real velocity and keep this L constant (measured drift 9e-10)
  VortexRun run(threeVortices(), kTight);
  const std::vector<double> kappa = run.state().kappa();
  const double h = 0.01, c = 2 * kPi;
  C L0 = 0;
  double worst = 0;
  for (int step = 0; step <= 40; ++step) {
    const std::vector<Snapshot> s = sample(run, 0.5 + 0.5 * step, h, 2);
    const C L = c * velocity(s, 2, h) + vortexImpulse(s[2], kappa);
    if (step == 0) L0 = L;
    worst = std::max(worst, std::abs(L - L0));
  }
  EXPECT_GT(std::abs(run.state().centre() - C(0, 0)), 0.5);  // the body did move
  EXPECT_LT(worst, 1e-7);
}

TEST(VortexNewton, PressureForceIsMassTimesAccelerationWithNetCirculation) {
  // m z̈_c against the pressure force round the wall, both from sampled positions only, at
  // four instants of a run with Σκ = 0.8 (measured: |m z̈ − F| ≤ 2.4e-8 for |F| ≈ 0.03 N/m;
  // P_v with relative z_k in place of ζ_k breaks this)
  VortexRun run(threeVortices(), kTight);
  const std::vector<double> kappa = run.state().kappa();
  const double h = 0.02, m = kPi;
  for (double t : {1.0, 4.0, 8.0, 12.0}) {
    const std::vector<Snapshot> s = sample(run, t, h, 4);
    C U[5];
    for (int j = 0; j < 5; ++j) U[j] = velocity(s, 2 + j, h);
    const C accel = derivative5(U[0], U[1], U[3], U[4], h);
    const C F = pressureForce(s, 4, h, kappa);
    EXPECT_GT(std::abs(F), 1e-3) << "t = " << t;   // a real force, not 0 = 0
    EXPECT_LT(std::abs(m * accel - F), 1e-6) << "t = " << t << ": m z̈ = " << m * accel
                                              << ", F = " << F;
  }
}
