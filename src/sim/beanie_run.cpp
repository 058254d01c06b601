// BeanieRun: a beanie system driven by the Dormand–Prince integrator.
#include <utility>

#include "sim/beanie_system.h"

namespace ambient::sim {

BeanieRun::BeanieRun(BeanieSystemSpec spec, IntegratorOptions options)
    : system_(std::move(spec)),
      dp_([this](double t, const Eigen::VectorXd& y, Eigen::VectorXd& dydt) {
            system_.rhs(t, y, dydt);
          },
          options) {
  y_ = system_.initialState();
  // a non-finite first derivative (e.g. a NaN parameter) would give the integrator a NaN
  // initial step; report it here instead of stepping
  Eigen::VectorXd dydt(y_.size());
  if (y_.allFinite()) system_.rhs(0.0, y_, dydt);
  if (!y_.allFinite() || !dydt.allFinite()) {
    start_status_.ok = false;
    start_status_.t_fail = 0;
    start_status_.message = y_.allFinite() ? "non-finite right-hand side at t = 0"
                                           : "non-finite initial state at t = 0";
    return;
  }
  dp_.reset(0.0, y_);
}

bool BeanieRun::advanceTo(double t) {
  if (!status().ok) return false;
  if (!dp_.advanceTo(t, y_)) return false;
  t_ = t;
  return true;
}

bool BeanieRun::continueWith(BeanieSystemSpec spec) {
  if (spec.beanies.size() != system_.spec().beanies.size() || !status().ok) return false;
  // the integrator's right-hand side calls system_, so replacing it changes the dynamics
  system_ = BeanieSystem(std::move(spec));
  dp_.reset(t_, y_);
  return dp_.status().ok;
}

const IntegratorStatus& BeanieRun::status() const {
  return start_status_.ok ? dp_.status() : start_status_;
}

}  // namespace ambient::sim
