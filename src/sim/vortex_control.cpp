// Ejection timing, the PD laws and the impulsive pair ejection.
#include "sim/vortex_control.h"

#include <cmath>
#include <numbers>

namespace ambient::sim {

std::vector<double> ejectionTimes(const EjectionSpec& spec) {
  std::vector<double> t;
  switch (spec.controller) {
    case EjectionController::None:
      break;
    case EjectionController::Schedule:
      for (const ScheduledEjection& e : spec.schedule) t.push_back(e.t);
      break;
    case EjectionController::Fixed:
    case EjectionController::Pd:
    case EjectionController::VectorPd:
      for (int i = 0; i < spec.count; ++i) t.push_back(spec.first + i * spec.interval);
      break;
  }
  return t;
}

EjectionCommand ejectionCommand(const EjectionSpec& spec, int index, const VortexState& before) {
  const std::complex<double> zd{spec.target_x, spec.target_y};
  const std::complex<double> zc = before.centre(), U = before.bodyVelocity();
  switch (spec.controller) {
    case EjectionController::Fixed:
      return {spec.gamma, spec.alpha};
    case EjectionController::Schedule:
      return {spec.schedule[index].gamma, spec.schedule[index].alpha};
    case EjectionController::Pd: {
      // error and its rate from the current U (no finite differences)
      const std::complex<double> err = zd - zc;
      const double e = std::abs(err);
      const double edot = e > 0 ? -std::real(std::conj(err) * U) / e : 0.0;
      return {spec.kp * e + spec.kd * edot, std::arg(-err) - before.heading()};
    }
    case EjectionController::VectorPd: {
      const std::complex<double> J = spec.kp * (zd - zc) - spec.kd * U;
      return {std::abs(J), std::arg(-J) - before.heading()};
    }
    case EjectionController::None:
      break;
  }
  return {};
}

VortexState ejectPair(const VortexState& before, double gamma, double alpha, double delta_alpha,
                      double d) {
  // a negative command ejects |Γ| the other way
  if (gamma < 0) {
    gamma = -gamma;
    alpha += std::numbers::pi;
  }
  const double r = before.radius() + d;
  const double phi = before.heading() + alpha;
  const std::complex<double> zc = before.centre();
  const std::complex<double> zp = zc + std::polar(r, phi + delta_alpha);
  const std::complex<double> zm = zc + std::polar(r, phi - delta_alpha);
  // append (+Γ, −Γ); the impulse is internal to the system, so L is kept
  std::vector<double> x = before.x(), y = before.y(), kappa = before.kappa();
  x.insert(x.end(), {zp.real(), zm.real()});
  y.insert(y.end(), {zp.imag(), zm.imag()});
  kappa.insert(kappa.end(), {gamma, -gamma});
  CylinderParams body;
  body.R = before.radius();
  body.m = before.mass();
  body.spin = before.spin();
  return VortexState(body, zc, before.heading(), before.impulse(), std::move(x), std::move(y),
                     std::move(kappa));
}

VortexState dropVortex(const VortexState& before, double x, double y, double gamma) {
  std::vector<double> xs = before.x(), ys = before.y(), kappa = before.kappa();
  xs.push_back(x);
  ys.push_back(y);
  kappa.push_back(gamma);
  CylinderParams body;
  body.R = before.radius();
  body.m = before.mass();
  body.spin = before.spin();
  // U = (L − P_v)/c continuous: L + the new vortex's share of P_v
  const VortexState same_l(body, before.centre(), before.heading(), before.impulse(), xs, ys, kappa);
  const std::complex<double> L = before.impulse() + same_l.vortexImpulse() - before.vortexImpulse();
  return VortexState(body, before.centre(), before.heading(), L, std::move(xs), std::move(ys), std::move(kappa));
}

}  // namespace ambient::sim
