// Dormand–Prince 5(4) with PI step control and the DOPRI5 4th-order dense output.
#include "sim/integrator.h"
#include "sim/stop.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace ambient::sim {
namespace {

// Butcher tableau of DOPRI5 (Dormand & Prince 1980)
constexpr double c2 = 1.0 / 5, c3 = 3.0 / 10, c4 = 4.0 / 5, c5 = 8.0 / 9;
constexpr double a21 = 1.0 / 5;
constexpr double a31 = 3.0 / 40, a32 = 9.0 / 40;
constexpr double a41 = 44.0 / 45, a42 = -56.0 / 15, a43 = 32.0 / 9;
constexpr double a51 = 19372.0 / 6561, a52 = -25360.0 / 2187, a53 = 64448.0 / 6561,
                 a54 = -212.0 / 729;
constexpr double a61 = 9017.0 / 3168, a62 = -355.0 / 33, a63 = 46732.0 / 5247, a64 = 49.0 / 176,
                 a65 = -5103.0 / 18656;
constexpr double a71 = 35.0 / 384, a73 = 500.0 / 1113, a74 = 125.0 / 192, a75 = -2187.0 / 6784,
                 a76 = 11.0 / 84;
// difference between the 5th- and 4th-order weights: the local error estimate
constexpr double e1 = 71.0 / 57600, e3 = -71.0 / 16695, e4 = 71.0 / 1920, e5 = -17253.0 / 339200,
                 e6 = 22.0 / 525, e7 = -1.0 / 40;
// dense-output weights (Hairer's contd5)
constexpr double d1 = -12715105075.0 / 11282082432, d3 = 87487479700.0 / 32700410799,
                 d4 = -10690763975.0 / 1880347072, d5 = 701980252875.0 / 199316789632,
                 d6 = -1453857185.0 / 822651844, d7 = 69997945.0 / 29380423;

// step-size controller (Hairer's defaults)
constexpr double kSafety = 0.9, kFacMin = 0.2, kFacMax = 10.0, kBeta = 0.04;

std::string timeText(double t) {
  std::ostringstream s;
  s.precision(10);
  s << t;
  return s.str();
}

}  // namespace

DormandPrince::DormandPrince(Rhs rhs, IntegratorOptions options)
    : rhs_(std::move(rhs)), opt_(options) {}

void DormandPrince::call(double t, const Eigen::VectorXd& y, Eigen::VectorXd& dydt) {
  rhs_(t, y, dydt);
  ++n_rhs_;
}

void DormandPrince::reset(double t0, const Eigen::VectorXd& y0) {
  // size every work vector for this run's dimension once, so stepping never allocates
  const Eigen::Index n = y0.size();
  for (Eigen::VectorXd* v : {&y_, &y_old_, &y_new_, &k1_, &k2_, &k3_, &k4_, &k5_, &k6_, &k7_,
                             &tmp_, &err_, &r1_, &r2_, &r3_, &r4_, &r5_})
    v->setZero(n);
  y_ = y0;
  t_ = t_old_ = t0;
  status_ = {};
  has_step_ = false;
  reject_streak_ = false;
  err_old_ = 1e-4;
  if (!y0.allFinite()) {
    fail(t0, "non-finite initial state");
    return;
  }
  call(t_, y_, k1_);
  if (!k1_.allFinite()) {
    fail(t0, "non-finite right-hand side");
    return;
  }
  h_ = opt_.h_initial > 0 ? opt_.h_initial : initialStep();
}

double DormandPrince::initialStep() {
  // Hairer's estimate: a step whose explicit Euler change is ~1 % of the scale,
  // refined by a second-derivative estimate
  const Eigen::ArrayXd scale = opt_.atol + opt_.rtol * y_.array().abs();
  const double d0 = std::sqrt((y_.array() / scale).square().mean());
  const double d1n = std::sqrt((k1_.array() / scale).square().mean());
  double h0 = (d0 < 1e-5 || d1n < 1e-5) ? 1e-6 : 0.01 * d0 / d1n;
  h0 = std::min(h0, opt_.h_max);
  tmp_ = y_ + h0 * k1_;
  call(t_ + h0, tmp_, k2_);
  const double d2 = std::sqrt(((k2_ - k1_).array() / scale).square().mean()) / h0;
  const double dmax = std::max(d1n, d2);
  const double h1 = dmax <= 1e-15 ? std::max(1e-6, h0 * 1e-3) : std::pow(0.01 / dmax, 1.0 / 5);
  return std::min({100 * h0, h1, opt_.h_max});
}

double DormandPrince::errorNorm() const {
  // RMS of the error estimate scaled by atol + rtol·max(|y_old|, |y_new|)
  double sum = 0;
  for (Eigen::Index i = 0; i < err_.size(); ++i) {
    const double sc = opt_.atol + opt_.rtol * std::max(std::abs(y_[i]), std::abs(y_new_[i]));
    const double r = err_[i] / sc;
    sum += r * r;
  }
  return err_.size() ? std::sqrt(sum / static_cast<double>(err_.size())) : 0.0;
}

void DormandPrince::fail(double t, const std::string& why) {
  status_.ok = false;
  status_.t_fail = t;
  status_.message = why + " at t = " + timeText(t);
}

bool DormandPrince::step(double h_limit) {
  // one accepted step of at most h_limit; retries with smaller steps on rejection
  for (;;) {
    if (n_accepted_ + n_rejected_ >= opt_.max_steps) {
      fail(t_, "too many steps (" + std::to_string(opt_.max_steps) +
                   "; a near-singular state: tighten rtol/atol, or raise max_steps)");
      return false;
    }
    const double h = std::min(h_, h_limit);
    if (!(h > 1e-14 * std::max(1.0, std::abs(t_)))) {
      fail(t_, "step size underflow (the solution is stiff, singular or blowing up)");
      return false;
    }
    // the six new stages
    tmp_ = y_ + h * a21 * k1_;
    call(t_ + c2 * h, tmp_, k2_);
    tmp_ = y_ + h * (a31 * k1_ + a32 * k2_);
    call(t_ + c3 * h, tmp_, k3_);
    tmp_ = y_ + h * (a41 * k1_ + a42 * k2_ + a43 * k3_);
    call(t_ + c4 * h, tmp_, k4_);
    tmp_ = y_ + h * (a51 * k1_ + a52 * k2_ + a53 * k3_ + a54 * k4_);
    call(t_ + c5 * h, tmp_, k5_);
    tmp_ = y_ + h * (a61 * k1_ + a62 * k2_ + a63 * k3_ + a64 * k4_ + a65 * k5_);
    call(t_ + h, tmp_, k6_);
    y_new_ = y_ + h * (a71 * k1_ + a73 * k3_ + a74 * k4_ + a75 * k5_ + a76 * k6_);
    call(t_ + h, y_new_, k7_);
    err_ = h * (e1 * k1_ + e3 * k3_ + e4 * k4_ + e5 * k5_ + e6 * k6_ + e7 * k7_);
    const double err = errorNorm();

    // a NaN error (overflow inside the step) counts as a rejection with the largest cut
    if (!std::isfinite(err) || err > 1.0) {
      ++n_rejected_;
      const double fac = std::isfinite(err) ? std::max(kFacMin, kSafety * std::pow(err, -0.2))
                                            : kFacMin;
      h_ = h * fac;
      reject_streak_ = true;
      continue;
    }

    // accepted: dense-output coefficients on [t, t+h], then move on (FSAL)
    const Eigen::VectorXd& ydiff = tmp_ = y_new_ - y_;
    r1_ = y_;
    r2_ = ydiff;
    r3_ = h * k1_ - ydiff;
    r4_ = ydiff - h * k7_ - r3_;
    r5_ = h * (d1 * k1_ + d3 * k3_ + d4 * k4_ + d5 * k5_ + d6 * k6_ + d7 * k7_);
    t_old_ = t_;
    y_old_.swap(y_);
    y_.swap(y_new_);
    k1_.swap(k7_);
    t_ += h;
    h_last_ = h;
    ++n_accepted_;
    has_step_ = true;
    if (!y_.allFinite()) {
      fail(t_, "non-finite state");
      return false;
    }

    // PI controller for the next step; no growth right after a rejection
    const double fac11 = std::pow(std::max(err, 1e-10), 0.2 - kBeta * 0.75);
    double fac = fac11 / std::pow(err_old_, kBeta) / kSafety;
    fac = std::clamp(fac, 1.0 / kFacMax, 1.0 / kFacMin);
    double h_next = h / fac;
    if (reject_streak_) h_next = std::min(h_next, h);
    err_old_ = std::max(err, 1e-4);
    reject_streak_ = false;
    h_ = std::min(h_next, opt_.h_max);
    return true;
  }
}

void DormandPrince::evalDense(double t, Eigen::VectorXd& out) const {
  const double h = t_ - t_old_;
  const double th = (t - t_old_) / h, th1 = 1 - th;
  out = r1_ + th * (r2_ + th1 * (r3_ + th * (r4_ + th1 * r5_)));
}

bool DormandPrince::advanceTo(double t_target, Eigen::VectorXd& y_out, bool hard_stop, double barrier) {
  if (!status_.ok) return false;
  // step until the last step covers the target, stopping between steps on a signal (stop.h)
  throwIfStopRequested();
  const double stop_at = hard_stop ? t_target : barrier;
  const bool stops = hard_stop || std::isfinite(barrier);
  while (t_ < t_target) {
    throwIfStopRequested();
    const double remaining = stop_at - t_;
    const double limit = stops ? remaining : std::numeric_limits<double>::infinity();
    // avoid a sliver of a step just before a hard stop (or the barrier)
    if (stops && h_ < remaining && h_ > 0.5 * remaining) h_ = 0.5 * remaining + 1e-300;
    if (!step(limit)) return false;
    if (stops && stop_at - t_ <= 1e-13 * std::max(1.0, std::abs(stop_at))) t_ = stop_at;
  }
  if (t_target == t_ || !has_step_) {
    y_out = y_;
  } else {
    evalDense(t_target, y_out);
  }
  return true;
}

}  // namespace ambient::sim
