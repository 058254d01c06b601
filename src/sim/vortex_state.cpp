// VortexState: one instant of the cylinder + vortices model; flow field and invariants.
#include <cassert>
#include <cmath>
#include <limits>
#include <numbers>

#include "sim/vortex_kernel.h"
#include "sim/vortex_system.h"

namespace ambient::sim {
namespace {

constexpr double kPi = std::numbers::pi;

// G(z, z') = −(1/2π)[log|z − z'| − log|z − R²/conj(z')| + log|z|], relative positions
double green(std::complex<double> z, std::complex<double> zp, double R) {
  const std::complex<double> img = R * R / std::conj(zp);
  return -(std::log(std::abs(z - zp)) - std::log(std::abs(z - img)) + std::log(std::abs(z))) /
         (2 * kPi);
}

}  // namespace

VortexState::VortexState(const CylinderParams& body, std::complex<double> centre, double heading,
                         std::complex<double> impulse, std::vector<double> x,
                         std::vector<double> y, std::vector<double> kappa)
    : R_(body.R),
      m_(body.m < 0 ? kPi * body.R * body.R : body.m),
      c_(m_ + kPi * body.R * body.R),
      spin_(body.spin),
      zc_(centre),
      L_(impulse),
      theta_(heading),
      x_(std::move(x)),
      y_(std::move(y)),
      kappa_(std::move(kappa)) {
  assert(x_.size() == kappa_.size() && y_.size() == kappa_.size());
  refresh();
}

VortexState VortexState::fromParams(const CylinderParams& body,
                                    const std::vector<PointVortex>& vortices) {
  // build with L = 0, then add c U to the impulse so that U comes out as given
  std::vector<double> x, y, kappa;
  for (const PointVortex& p : vortices) {
    x.push_back(p.x);
    y.push_back(p.y);
    kappa.push_back(p.kappa);
  }
  VortexState s(body, {body.x, body.y}, body.theta, {0, 0}, std::move(x), std::move(y),
                std::move(kappa));
  s.L_ = s.c_ * std::complex<double>(body.u, body.v) + s.Pv_;
  s.U_ = {body.u, body.v};
  return s;
}

void VortexState::refresh() {
  // images, P_v and U = (L − P_v)/c, once per state
  const int n = size();
  ix_.resize(n);
  iy_.resize(n);
  kappa_sum_ = 0;
  for (double k : kappa_) kappa_sum_ += k;
  vortexImages(n, x_.data(), y_.data(), kappa_.data(), zc_.real(), zc_.imag(), R_, ix_.data(),
               iy_.data(), &Pv_);
  U_ = (L_ - Pv_) / c_;
}

void VortexState::vortexVelocities(double* vx, double* vy) const {
  vortexVelocityKernel(size(), x_.data(), y_.data(), kappa_.data(), kappa_sum_, zc_.real(),
                       zc_.imag(), R_, U_, ix_.data(), iy_.data(), vx, vy);
}

std::complex<double> VortexState::fluidVelocity(std::complex<double> z_world) const {
  // inside the body: its rigid motion (the fluid does not exist there)
  const std::complex<double> z = z_world - zc_;
  const std::complex<double> I{0, 1};
  if (std::norm(z) < R_ * R_) return U_ + I * spin_ * z;
  // conj(dw/dz): dipole, every vortex and image, and the centre vortex Σκ
  std::complex<double> dw = U_ * (R_ * R_) / (z * z) - I * kappa_sum_ / (2 * kPi * z);
  for (int j = 0; j < size(); ++j) {
    const std::complex<double> zj{x_[j] - zc_.real(), y_[j] - zc_.imag()};
    const std::complex<double> img{ix_[j], iy_[j]};
    dw += I * kappa_[j] / (2 * kPi) * (1.0 / (z - img) - 1.0 / (z - zj));
  }
  return std::conj(dw);
}

double VortexState::streamFunction(std::complex<double> z_world) const {
  // w_rel = w − conj(U) z: the dipole plus the oncoming stream −U, then the vortices
  const std::complex<double> z = z_world - zc_;
  double psi = std::imag(-U_ * (R_ * R_) / z - std::conj(U_) * z);
  double logs = 0;
  for (int j = 0; j < size(); ++j) {
    const std::complex<double> zj{x_[j] - zc_.real(), y_[j] - zc_.imag()};
    const std::complex<double> img{ix_[j], iy_[j]};
    logs += kappa_[j] * (std::log(std::abs(z - zj)) - std::log(std::abs(z - img)));
  }
  // Im(−(iκ/2π) log ·) = −(κ/2π) log|·|
  psi -= (logs + kappa_sum_ * std::log(std::abs(z))) / (2 * kPi);
  return psi;
}

double VortexState::minGap(int* which) const {
  double gap = std::numeric_limits<double>::infinity();
  int arg = -1;
  for (int k = 0; k < size(); ++k) {
    const double g = std::hypot(x_[k] - zc_.real(), y_[k] - zc_.imag()) - R_;
    if (g < gap) {
      gap = g;
      arg = k;
    }
  }
  if (which) *which = arg;
  return gap;
}

VortexDiagnostics VortexState::diagnostics() const {
  VortexDiagnostics d;
  const int n = size();
  // E = ½c|U|² + Σ_{j<k} κ_j κ_k G(z_j, z_k) + (1/4π) Σ κ_k² log(1 − R²/|z_k|²)
  double e = 0.5 * c_ * std::norm(U_);
  for (int k = 0; k < n; ++k) {
    const std::complex<double> zk{x_[k] - zc_.real(), y_[k] - zc_.imag()};
    e += kappa_[k] * kappa_[k] * std::log(1 - R_ * R_ / std::norm(zk)) / (4 * kPi);
    for (int j = 0; j < k; ++j) {
      const std::complex<double> zj{x_[j] - zc_.real(), y_[j] - zc_.imag()};
      e += kappa_[j] * kappa_[k] * green(zj, zk, R_);
    }
  }
  d.energy = e;
  // L recomputed as c U + P_v from the positions
  std::complex<double> pv{0, 0};
  for (int k = 0; k < n; ++k)
    pv += -std::complex<double>(0, 1) * kappa_[k] *
          (std::complex<double>(x_[k], y_[k]) - std::complex<double>(ix_[k], iy_[k]));
  const std::complex<double> L = c_ * U_ + pv;
  d.Lx = L.real();
  d.Ly = L.imag();
  d.u = U_.real();
  d.v = U_.imag();
  d.n_vortices = n;
  d.min_gap = minGap();
  return d;
}

}  // namespace ambient::sim
