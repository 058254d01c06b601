// Two beanies with different rotors (B_1 ≠ B_2) against the Lagrangian written out term by term
// in this file: the energy, and q̈ and the wheel forces from Euler–Lagrange with the mass matrix
// and the spring forces taken by finite differences of L. The thesis' eq. 4.1 writes B_1 for
// the second rotor; a model built that way conserves its own energy as well as the right one
// does, so only a computation independent of the model's mass matrix can tell them apart.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>

#include "sim/beanie_system.h"

using namespace ambient::sim;

namespace {

// q = (x_1, y_1, θ_1, φ_1, x_2, y_2, θ_2, φ_2, x_p, y_p), as the model stacks it
constexpr int kQ = 10;
using Vec = Eigen::Matrix<double, kQ, 1>;

BeanieSystemSpec twoDifferentBeanies() {
  // m, B, C, a, k per beanie: B_1 = 0.7, B_2 = 1.1
  BeanieSystemSpec spec;
  spec.platform.M = 1.7;
  spec.beanies = {{1.2, 0.7, 0.9, 0.8, 1.5}, {0.8, 1.1, 0.5, 1.3, 0.6}};
  spec.starts.resize(2);
  return spec;
}

// L = Σ_i [½ m_i |v_i + v_p|² + ½ C_i θ̇_i² + ½ B_i (θ̇_i + φ̇_i)² − ½ k_i φ_i²] + ½ M |v_p|², J
double lagrangian(const BeanieSystemSpec& s, const Vec& q, const Vec& qd) {
  const double xp = qd[8], yp = qd[9];
  double L = 0.5 * s.platform.M * (xp * xp + yp * yp);
  for (int i = 0; i < 2; ++i) {
    const BeanieParams& b = s.beanies[i];
    const double xd = qd[4 * i], yd = qd[4 * i + 1], th = qd[4 * i + 2], ph = qd[4 * i + 3];
    L += 0.5 * b.m * ((xd + xp) * (xd + xp) + (yd + yp) * (yd + yp));
    L += 0.5 * b.C * th * th + 0.5 * b.B * (th + ph) * (th + ph);
    L -= 0.5 * b.k * q[4 * i + 3] * q[4 * i + 3];
  }
  return L;
}

// total energy T + V = Σ q̇_a ∂L/∂q̇_a − L, the kinetic part being quadratic in q̇: 2T − (T − V)
double energy(const BeanieSystemSpec& s, const Vec& q, const Vec& qd) {
  const double T = lagrangian(s, Vec::Zero(), qd);
  return 2 * T - lagrangian(s, q, qd);
}

// ∂²L/∂q̇_a∂q̇_b by central differences (exact up to round-off: L is quadratic in q̇)
Eigen::Matrix<double, kQ, kQ> massFromL(const BeanieSystemSpec& s, const Vec& q) {
  const double h = 0.5;
  Eigen::Matrix<double, kQ, kQ> M;
  for (int a = 0; a < kQ; ++a)
    for (int b = 0; b < kQ; ++b) {
      const Vec ea = h * Vec::Unit(a), eb = h * Vec::Unit(b);
      M(a, b) = (lagrangian(s, q, ea + eb) - lagrangian(s, q, ea - eb) -
                 lagrangian(s, q, -ea + eb) + lagrangian(s, q, -ea - eb)) / (4 * h * h);
    }
  return M;
}

// ∂L/∂q by central differences (exact up to round-off: L is quadratic in q)
Vec forceFromL(const BeanieSystemSpec& s, const Vec& q, const Vec& qd) {
  const double h = 0.5;
  Vec f;
  for (int a = 0; a < kQ; ++a)
    f[a] = (lagrangian(s, q + h * Vec::Unit(a), qd) - lagrangian(s, q - h * Vec::Unit(a), qd)) /
           (2 * h);
  return f;
}

// Lagrange–d'Alembert: M q̈ = ∂L/∂q + Aᵀλ with the wheels −ẋ_i sin θ_i + ẏ_i cos θ_i − a_i θ̇_i = 0
// differentiated once: A_i q̈ = θ̇_i (ẋ_i cos θ_i + ẏ_i sin θ_i). Returns (q̈, λ_1, λ_2).
Eigen::Matrix<double, kQ + 2, 1> eulerLagrange(const BeanieSystemSpec& s, const Vec& q,
                                               const Vec& qd) {
  Eigen::Matrix<double, kQ + 2, kQ + 2> K = Eigen::Matrix<double, kQ + 2, kQ + 2>::Zero();
  Eigen::Matrix<double, kQ + 2, 1> rhs;
  K.topLeftCorner<kQ, kQ>() = massFromL(s, q);
  rhs.head<kQ>() = forceFromL(s, q, qd);
  for (int i = 0; i < 2; ++i) {
    const double th = q[4 * i + 2], sn = std::sin(th), cs = std::cos(th);
    const double row[3] = {-sn, cs, -s.beanies[i].a};
    for (int c = 0; c < 3; ++c) {
      K(kQ + i, 4 * i + c) = row[c];
      K(4 * i + c, kQ + i) = -row[c];
    }
    rhs[kQ + i] = qd[4 * i + 2] * (qd[4 * i] * cs + qd[4 * i + 1] * sn);
  }
  return K.fullPivLu().solve(rhs);
}

// a generic state with both rotors spinning relative to their bodies
Eigen::VectorXd genericState() {
  Eigen::VectorXd y(2 * kQ);
  y << 0.3, -0.2, 0.4, 0.9, -0.5, 0.7, -1.1, -0.4, 0.1, 0.2,   // q
      0.3, 0.5, 0.2, -0.5, -0.2, 0.4, -0.3, 0.7, 0.2, -0.1;    // q̇
  return y;
}

}  // namespace

TEST(BeanieLagrangian, TwoRotorsOfDifferentInertiaEnergyTermByTerm) {
  // the model's energy against T + V of the written-out L (B_1 for both rotors: off by
  // ½ (B_2 − B_1)(θ̇_2 + φ̇_2)² = 0.032 J here)
  const BeanieSystemSpec spec = twoDifferentBeanies();
  const BeanieSystem sys(spec);
  const Eigen::VectorXd y = genericState();
  const Vec q = y.head<kQ>(), qd = y.tail<kQ>();
  EXPECT_NEAR(sys.diagnostics(0, y).energy, energy(spec, q, qd), 1e-13);
}

TEST(BeanieLagrangian, TwoRotorsOfDifferentInertiaAccelerationsFromEulerLagrange) {
  // q̈ and the wheel forces λ (N) of the model's KKT solve against Euler–Lagrange of the
  // written-out L, solved here with a dense LU
  const BeanieSystemSpec spec = twoDifferentBeanies();
  const BeanieSystem sys(spec);
  const Eigen::VectorXd y = genericState();
  const Eigen::Matrix<double, kQ + 2, 1> expected = eulerLagrange(spec, y.head<kQ>(), y.tail<kQ>());
  const KktSolution got = sys.solve(0, y);
  for (int a = 0; a < kQ; ++a) EXPECT_NEAR(got.qdd[a], expected[a], 1e-12) << "q̈ index " << a;
  for (int i = 0; i < 2; ++i) EXPECT_NEAR(got.lambda[i], expected[kQ + i], 1e-12) << "λ " << i;
}
