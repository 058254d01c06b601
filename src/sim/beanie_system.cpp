// Beanie platform model: constant mass matrix, constraint rows, the KKT solve (hot path).
#include "sim/beanie_system.h"

#include <Eigen/Dense>
#include <cmath>

namespace ambient::sim {

BeanieSystem::BeanieSystem(BeanieSystemSpec spec) : spec_(std::move(spec)) {
  n_beanies_ = static_cast<int>(spec_.beanies.size());
  n_q_ = 4 * n_beanies_ + 2;
  n_c_ = n_beanies_ + (driven() ? 2 : 0);

  // constant mass matrix of L (beanie velocities relative to the platform): m_i couples
  // (x_i, y_i) with (x_p, y_p); the rotor couples θ_i and φ_i through B_i
  mass_.setZero(n_q_, n_q_);
  const int p = platformIndex();
  double m_total = spec_.platform.M;
  for (int i = 0; i < n_beanies_; ++i) {
    const BeanieParams& b = spec_.beanies[i];
    for (int c = 0; c < 2; ++c) {
      mass_(coord(i, c), coord(i, c)) = b.m;
      mass_(coord(i, c), p + c) = mass_(p + c, coord(i, c)) = b.m;
    }
    mass_(coord(i, 2), coord(i, 2)) = b.B + b.C;
    mass_(coord(i, 2), coord(i, 3)) = mass_(coord(i, 3), coord(i, 2)) = b.B;
    mass_(coord(i, 3), coord(i, 3)) = b.B;
    m_total += b.m;
  }
  mass_(p, p) = mass_(p + 1, p + 1) = m_total;
  mass_inv_ = mass_.inverse();

  // workspace sized once, so rhs() never allocates
  rows_.resize(n_c_);
  cols_.resize(n_c_);
  f_.setZero(n_q_);
  u_.setZero(n_q_);
  qdd_.setZero(n_q_);
  b_.setZero(n_c_);
  rc_.setZero(n_c_);
  nu_.setZero(n_c_);
  minv_e_.setZero(n_q_, n_c_);
  schur_.setZero(n_c_, n_c_);
  lu_ = Eigen::PartialPivLU<Eigen::MatrixXd>(n_c_);
}

bool BeanieSystem::driven() const {
  const PlatformDrive d = spec_.platform.drive;
  return d == PlatformDrive::Servo || d == PlatformDrive::Holonomic || d == PlatformDrive::Accel;
}

void BeanieSystem::buildConstraints(double t, const Eigen::Ref<const Eigen::VectorXd>& q,
                                    const Eigen::Ref<const Eigen::VectorXd>& qd) const {
  // wheel i: −ẋ sin θ + ẏ cos θ − a θ̇ = 0; the row is A_i, and −Ȧ_i q̇ = θ̇ (ẋ cos θ + ẏ sin θ)
  for (int i = 0; i < n_beanies_; ++i) {
    const double th = q[coord(i, 2)], s = std::sin(th), c = std::cos(th);
    Sparse& r = rows_[i];
    r.nnz = 3;
    r.idx = {coord(i, 0), coord(i, 1), coord(i, 2)};
    r.val = {-s, c, -spec_.beanies[i].a};
    cols_[i] = r;
    b_[i] = qd[coord(i, 2)] * (qd[coord(i, 0)] * c + qd[coord(i, 1)] * s);
  }
  if (!driven()) return;

  // drive g = (x_p, y_p) − R(θ_j)[0, A sin ωt] (eq. 3.24) at acceleration level
  const PlatformParams& pl = spec_.platform;
  const int p = platformIndex(), j = coord(pl.target, 2);
  const double A = pl.amplitude, w = pl.omega;
  const double st = std::sin(w * t), ct = std::cos(w * t);
  const double th = q[j], thd = qd[j], s = std::sin(th), c = std::cos(th);
  Sparse& gx = rows_[n_beanies_];
  Sparse& gy = rows_[n_beanies_ + 1];
  if (pl.drive == PlatformDrive::Accel) {
    // θ_j frozen: ẍ_p = Aω² sin ωt sin θ_j, ÿ_p = −Aω² sin ωt cos θ_j
    gx.nnz = gy.nnz = 1;
    gx.idx[0] = p;
    gy.idx[0] = p + 1;
    gx.val[0] = gy.val[0] = 1;
    b_[n_beanies_] = A * w * w * st * s;
    b_[n_beanies_ + 1] = -A * w * w * st * c;
  } else {
    // g̈ = G q̈ + h: G has 1 at x_p (y_p) and A sin ωt cos θ_j (sin θ_j) at θ_j
    gx.nnz = gy.nnz = 2;
    gx.idx = {p, j, 0};
    gy.idx = {p + 1, j, 0};
    gx.val = {1, A * st * c, 0};
    gy.val = {1, A * st * s, 0};
    const double sdd = -w * w * st, sd = w * ct;
    b_[n_beanies_] = -(A * sdd * s + 2 * A * sd * c * thd - A * st * s * thd * thd);
    b_[n_beanies_ + 1] = -(-A * sdd * c + 2 * A * sd * s * thd + A * st * c * thd * thd);
  }
  // servo and accel push on the platform only (columns F); holonomic uses Gᵀ
  if (pl.drive == PlatformDrive::Holonomic) {
    cols_[n_beanies_] = gx;
    cols_[n_beanies_ + 1] = gy;
  } else {
    Sparse fx, fy;
    fx.nnz = fy.nnz = 1;
    fx.idx[0] = p;
    fy.idx[0] = p + 1;
    fx.val[0] = fy.val[0] = 1;
    cols_[n_beanies_] = fx;
    cols_[n_beanies_ + 1] = fy;
  }
}

void BeanieSystem::kkt(double t, const Eigen::VectorXd& y) const {
  const auto q = y.head(n_q_);
  const auto qd = y.tail(n_q_);
  buildConstraints(t, q, qd);

  // generalised forces: rotor springs (and the tether on the platform)
  const int p = platformIndex();
  f_.setZero();
  for (int i = 0; i < n_beanies_; ++i) f_[coord(i, 3)] = -spec_.beanies[i].k * q[coord(i, 3)];
  if (spec_.platform.drive == PlatformDrive::Tethered) {
    const PlatformParams& pl = spec_.platform;
    f_[p] = -pl.K * q[p] - pl.c * qd[p];
    f_[p + 1] = -pl.K * q[p + 1] - pl.c * qd[p + 1];
  }

  // unconstrained accelerations u = M⁻¹ f (f is non-zero only at φ_i and the platform, unless
  // an external force acts)
  u_.setZero();
  for (int i = 0; i < n_beanies_; ++i) u_ += f_[coord(i, 3)] * mass_inv_.col(coord(i, 3));
  u_ += f_[p] * mass_inv_.col(p) + f_[p + 1] * mass_inv_.col(p + 1);
  if (load_.size() == n_q_) u_.noalias() += mass_inv_ * load_;

  // M⁻¹E column by column from the sparse force columns
  for (int c = 0; c < n_c_; ++c) {
    const Sparse& e = cols_[c];
    minv_e_.col(c) = e.val[0] * mass_inv_.col(e.idx[0]);
    for (int k = 1; k < e.nnz; ++k) minv_e_.col(c) += e.val[k] * mass_inv_.col(e.idx[k]);
  }

  // Schur complement S = C M⁻¹ E and its right-hand side b − C u
  for (int r = 0; r < n_c_; ++r) {
    const Sparse& row = rows_[r];
    double cu = 0;
    for (int k = 0; k < row.nnz; ++k) cu += row.val[k] * u_[row.idx[k]];
    rc_[r] = b_[r] - cu;
    for (int c = 0; c < n_c_; ++c) {
      double s = 0;
      for (int k = 0; k < row.nnz; ++k) s += row.val[k] * minv_e_(row.idx[k], c);
      schur_(r, c) = s;
    }
  }

  // multipliers, then q̈ = M⁻¹ (f + E ν)
  lu_.compute(schur_);
  nu_.noalias() = lu_.solve(rc_);
  qdd_ = u_;
  qdd_.noalias() += minv_e_ * nu_;
}

Eigen::VectorXd BeanieSystem::externalLoad(double t) const {
  // a force F at a beanie's centre of mass (world r_p + r_i) does virtual work F·(δr_p + δr_i):
  // F on (x_i, y_i) and on (x_p, y_p); on the platform, F on (x_p, y_p) alone
  Eigen::VectorXd load = Eigen::VectorXd::Zero(n_q_);
  const int p = platformIndex();
  for (const ForceEvent& f : spec_.forces) {
    if (!(f.t <= t && t < f.t + f.duration)) continue;
    load[p] += f.fx;
    load[p + 1] += f.fy;
    if (f.beanie >= 0) {
      load[coord(f.beanie, 0)] += f.fx;
      load[coord(f.beanie, 1)] += f.fy;
    }
  }
  return load;
}

void BeanieSystem::setExternalLoad(const Eigen::VectorXd& load) {
  if (load.isZero(0)) load_.resize(0);  // none: the unforced arithmetic exactly
  else load_ = load;
}

void BeanieSystem::rhs(double t, const Eigen::VectorXd& y, Eigen::VectorXd& dydt) const {
  kkt(t, y);
  dydt.head(n_q_) = y.tail(n_q_);
  dydt.tail(n_q_) = qdd_;
}

KktSolution BeanieSystem::solve(double t, const Eigen::VectorXd& y) const {
  kkt(t, y);
  KktSolution s;
  s.qdd = qdd_;
  s.lambda = nu_.head(n_beanies_);
  s.mu = nu_.tail(n_c_ - n_beanies_);
  return s;
}

void BeanieSystem::projectVelocities(Eigen::VectorXd& y) const {
  // impulsive wheel grip: the smallest change of q̇ in the kinetic-energy metric that satisfies
  // A q̇ = 0; with a driven platform only the beanie coordinates change
  buildConstraints(0.0, y.head(n_q_), y.tail(n_q_));
  const int n = driven() ? 4 * n_beanies_ : n_q_;
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(n_beanies_, n);
  for (int i = 0; i < n_beanies_; ++i)
    for (int k = 0; k < rows_[i].nnz; ++k) a(i, rows_[i].idx[k]) = rows_[i].val[k];
  const Eigen::MatrixXd m_inv = mass_.topLeftCorner(n, n).inverse();
  const Eigen::VectorXd residual = a * y.segment(n_q_, n);
  const Eigen::VectorXd lam = (a * m_inv * a.transpose()).lu().solve(residual);
  y.segment(n_q_, n) -= m_inv * a.transpose() * lam;
}

Eigen::VectorXd BeanieSystem::initialState() const {
  Eigen::VectorXd y = Eigen::VectorXd::Zero(dim());
  for (int i = 0; i < n_beanies_; ++i) {
    const BeanieStart& s = spec_.starts[i];
    const double q[4] = {s.x, s.y, s.theta, s.phi}, qd[4] = {s.xd, s.yd, s.thetad, s.phid};
    for (int c = 0; c < 4; ++c) {
      y[coord(i, c)] = q[c];
      y[n_q_ + coord(i, c)] = qd[c];
    }
  }
  const PlatformParams& pl = spec_.platform;
  const int p = platformIndex();
  if (driven()) {
    // at the drive's phase 0: x_p = 0 and ẋ_p = R(θ_j(0))[0, Aω]
    const double th = spec_.starts[pl.target].theta, v = pl.amplitude * pl.omega;
    y[n_q_ + p] = -v * std::sin(th);
    y[n_q_ + p + 1] = v * std::cos(th);
  } else {
    y[p] = pl.x;
    y[p + 1] = pl.y;
    y[n_q_ + p] = pl.xd;
    y[n_q_ + p + 1] = pl.yd;
  }
  projectVelocities(y);
  return y;
}

BeaniePose BeanieSystem::beanie(const Eigen::VectorXd& y, int i) const {
  const int o = coord(i, 0), v = n_q_ + o;
  return {y[o], y[o + 1], y[o + 2], y[o + 3], y[v], y[v + 1], y[v + 2], y[v + 3]};
}

Eigen::Vector2d BeanieSystem::platformPosition(const Eigen::VectorXd& y) const {
  return y.segment<2>(platformIndex());
}

Eigen::Vector2d BeanieSystem::platformVelocity(const Eigen::VectorXd& y) const {
  return y.segment<2>(n_q_ + platformIndex());
}

}  // namespace ambient::sim
