// BeanieRun: a beanie system driven by the Dormand–Prince integrator, piecewise between the
// times where an external force switches on or off.
#include <algorithm>
#include <limits>
#include <utility>

#include "sim/beanie_system.h"

namespace ambient::sim {

BeanieRun::BeanieRun(BeanieSystemSpec spec, IntegratorOptions options)
    : system_(std::move(spec)),
      dp_([this](double t, const Eigen::VectorXd& y, Eigen::VectorXd& dydt) {
            system_.rhs(t, y, dydt);
          },
          options) {
  scheduleForces();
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

void BeanieRun::scheduleForces() {
  // the force switches, each a stop of the integrator; those up to time() count as crossed,
  // and the load at time() holds until the next (at t = 0 none is crossed yet)
  boundaries_.clear();
  for (const ForceEvent& f : system_.spec().forces)
    for (double b : {f.t, f.t + f.duration}) boundaries_.push_back(b);
  std::sort(boundaries_.begin(), boundaries_.end());
  boundaries_.erase(std::unique(boundaries_.begin(), boundaries_.end()), boundaries_.end());
  next_boundary_ = 0;
  if (t_ > 0) {
    next_boundary_ = std::upper_bound(boundaries_.begin(), boundaries_.end(), t_) - boundaries_.begin();
    system_.setExternalLoad(system_.externalLoad(t_));
  }
}

bool BeanieRun::crossBoundaries(double t) {
  // the piece ends exactly at the switch; the new load holds from there (the state is
  // continuous, its acceleration jumps), and the integrator restarts on it
  while (next_boundary_ < boundaries_.size() && boundaries_[next_boundary_] <= t) {
    const double b = boundaries_[next_boundary_++];
    if (b > t_) {
      if (!dp_.advanceTo(b, y_, true)) return false;
      t_ = b;
    }
    system_.setExternalLoad(system_.externalLoad(b));
    dp_.reset(t_, y_);
    if (!dp_.status().ok) return false;
  }
  return true;
}

bool BeanieRun::advanceTo(double t) {
  if (!status().ok) return false;
  if (!crossBoundaries(t)) return false;
  // a sample before the next switch: no step goes past it (dense output on its side)
  const double barrier = next_boundary_ < boundaries_.size() ? boundaries_[next_boundary_]
                                                             : std::numeric_limits<double>::infinity();
  if (!dp_.advanceTo(t, y_, false, barrier)) return false;
  t_ = t;
  return true;
}

bool BeanieRun::continueWith(BeanieSystemSpec spec) {
  if (spec.beanies.size() != system_.spec().beanies.size() || !status().ok) return false;
  // the integrator's right-hand side calls system_, so replacing it changes the dynamics
  system_ = BeanieSystem(std::move(spec));
  scheduleForces();  // the new spec's forces, from time() on
  dp_.reset(t_, y_);
  return dp_.status().ok;
}

const IntegratorStatus& BeanieRun::status() const {
  return start_status_.ok ? dp_.status() : start_status_;
}

}  // namespace ambient::sim
