// The Chaplygin sleigh's equations of motion and their fixed-step integration (sleigh_model.h).
#include "systems/sleigh/sleigh_model.h"

#include <algorithm>
#include <cmath>

namespace ambient::sleigh {

SleighRun::SleighRun(SleighSpec spec) : spec_(std::move(spec)), y_{0, 0, spec_.theta0, spec_.v0, spec_.omega0} {}

SleighState SleighRun::rate(double t, const SleighState& y) {
  ++evaluations_;
  // the pushes acting at t (the step's middle), summed (N, world)
  double fx = 0, fy = 0;
  for (const Push& p : spec_.pushes)
    if (t >= p.t && t < p.t + p.duration) fx += p.fx, fy += p.fy;
  const double c = std::cos(y[2]), s = std::sin(y[2]);
  const double f1 = fx * c + fy * s, f2 = -fx * s + fy * c;  // along e1, e2
  const double m = spec_.m, b = spec_.b, J = spec_.I + m * b * b;
  return {y[3] * c, y[3] * s, y[4], b * y[4] * y[4] + f1 / m, (-m * b * y[3] * y[4] + b * f2) / J};
}

bool SleighRun::advanceTo(double t) {
  // classical RK4 steps of at most 1 ms, the last one ending at t exactly
  constexpr double kStep = 1e-3;  // s
  while (t_ < t) {
    // a step never crosses a push's start or end, so each step's force is constant (the one
    // at its middle): the impulse of a push is exact
    double h = std::min(kStep, t - t_);
    for (const Push& p : spec_.pushes)
      for (double edge : {p.t, p.t + p.duration})
        if (edge > t_ && edge < t_ + h) h = edge - t_;
    const double mid = t_ + h / 2;
    const auto at = [&](const SleighState& k, double f) {
      SleighState out;
      for (size_t i = 0; i < out.size(); ++i) out[i] = y_[i] + f * h * k[i];
      return out;
    };
    const SleighState k1 = rate(mid, y_), k2 = rate(mid, at(k1, 0.5)), k3 = rate(mid, at(k2, 0.5)),
                      k4 = rate(mid, at(k3, 1));
    for (size_t i = 0; i < y_.size(); ++i) y_[i] += h / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
    t_ += h;
    if (!std::all_of(y_.begin(), y_.end(), [](double v) { return std::isfinite(v); })) {
      failure_ = "the sleigh's state is not finite at t = " + std::to_string(t_) + " s";
      return false;
    }
  }
  return true;
}

double SleighRun::energy() const {
  const double J = spec_.I + spec_.m * spec_.b * spec_.b;
  return 0.5 * spec_.m * y_[3] * y_[3] + 0.5 * J * y_[4] * y_[4];
}

}  // namespace ambient::sleigh
