// Beanie platform diagnostics: energy, momenta (thesis eq. 3.14), constraint residuals.
#include <cmath>

#include "sim/beanie_system.h"

namespace ambient::sim {

BeanieDiagnostics BeanieSystem::diagnostics(double t, const Eigen::VectorXd& y) const {
  const auto q = y.head(n_q_);
  const auto qd = y.tail(n_q_);
  const int p = platformIndex();
  const Eigen::Vector2d vp = qd.segment<2>(p);
  BeanieDiagnostics d;

  // energy: ½ q̇ᵀ M_q q̇ + rotor springs (+ tether spring)
  d.energy = 0.5 * qd.dot(mass_ * qd);
  for (int i = 0; i < n_beanies_; ++i) {
    const double phi = q[coord(i, 3)];
    d.energy += 0.5 * spec_.beanies[i].k * phi * phi;
  }
  if (spec_.platform.drive == PlatformDrive::Tethered)
    d.energy += 0.5 * spec_.platform.K * q.segment<2>(p).squaredNorm();

  // total linear momentum in the world: platform plus every beanie's absolute velocity
  d.momentum = spec_.platform.M * vp;
  d.J_LT.resize(n_beanies_);
  d.J_RW.resize(n_beanies_);
  for (int i = 0; i < n_beanies_; ++i) {
    const BeanieParams& b = spec_.beanies[i];
    const double th = q[coord(i, 2)], s = std::sin(th), c = std::cos(th);
    const Eigen::Vector2d v = qd.segment<2>(coord(i, 0)) + vp;  // world velocity of the CoM
    d.momentum += b.m * v;
    // eq. 3.14 in beanie i's frame
    d.J_LT[i] = b.m * (v.x() * c + v.y() * s);
    d.J_RW[i] = b.m * b.a * (-v.x() * s + v.y() * c) + (b.B + b.C) * qd[coord(i, 2)] +
                b.B * qd[coord(i, 3)];
  }
  const double th1 = q[coord(0, 2)];
  d.J_X = d.momentum.x() * std::cos(th1) + d.momentum.y() * std::sin(th1);
  d.J_Y = -d.momentum.x() * std::sin(th1) + d.momentum.y() * std::cos(th1);

  // wheel constraints at velocity level
  for (int i = 0; i < n_beanies_; ++i) {
    const double th = q[coord(i, 2)];
    const double r = -qd[coord(i, 0)] * std::sin(th) + qd[coord(i, 1)] * std::cos(th) -
                     spec_.beanies[i].a * qd[coord(i, 2)];
    d.constraint_residual = std::max(d.constraint_residual, std::abs(r));
  }

  // the position drive g = x_p − R(θ_j)[0, A sin ωt] and its rate ġ (servo, holonomic)
  const PlatformParams& pl = spec_.platform;
  if (pl.drive == PlatformDrive::Servo || pl.drive == PlatformDrive::Holonomic) {
    const int j = coord(pl.target, 2);
    const double th = q[j], thd = qd[j], s = std::sin(th), c = std::cos(th);
    const double st = std::sin(pl.omega * t), sd = pl.omega * std::cos(pl.omega * t);
    const double A = pl.amplitude;
    const double g[4] = {q[p] + A * st * s, q[p + 1] - A * st * c,
                         qd[p] + A * sd * s + A * st * c * thd,
                         qd[p + 1] - A * sd * c + A * st * s * thd};
    for (double gi : g) d.constraint_residual = std::max(d.constraint_residual, std::abs(gi));
  }
  return d;
}

}  // namespace ambient::sim
