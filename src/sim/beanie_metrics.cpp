// Mean forward speed (Figs 3.5/3.6) and asymptotic headings (Ch. 4) from beanie runs.
#include "sim/beanie_metrics.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "sim/parallel.h"

namespace ambient::sim {
namespace {

constexpr int kSamplesPerPeriod = 400;  // Simpson intervals per drive period (even)
constexpr double kCheckInterval = 0.25;  // s, heading convergence checks
constexpr double kSettleWindow = 20;     // s

double forwardSpeed(const BeanieSystem& sys, const Eigen::VectorXd& y, SpeedFrame frame, int i) {
  const BeaniePose b = sys.beanie(y, i);
  Eigen::Vector2d v(b.xd, b.yd);
  if (frame == SpeedFrame::World) v += sys.platformVelocity(y);
  return v.x() * std::cos(b.theta) + v.y() * std::sin(b.theta);
}

}  // namespace

ForwardSpeedResult meanForwardSpeed(const BeanieSystemSpec& spec, const IntegratorOptions& options,
                                    double T, int periods, SpeedFrame frame, int beanie) {
  ForwardSpeedResult r;
  r.T = T;
  // the averaging window [t0, T]
  const double omega = spec.platform.omega;
  const double t0 = T - periods * 2 * std::numbers::pi / omega;
  if (beanie < 0 || beanie >= static_cast<int>(spec.beanies.size()) || periods < 1 ||
      !(omega > 0) || !(t0 >= 0)) {
    r.ok = false;
    r.error = "meanForwardSpeed: need a valid beanie, periods >= 1, omega > 0 and T >= the window";
    return r;
  }
  BeanieRun run(spec, options);

  // composite Simpson over dense samples of ξ
  const int n = kSamplesPerPeriod * periods;
  const double h = (T - t0) / n;
  double sum = 0;
  for (int k = 0; k <= n; ++k) {
    const double t = k == n ? T : t0 + k * h;
    if (!run.advanceTo(t)) {
      r.ok = false;
      r.error = run.status().message;
      break;
    }
    const double w = (k == 0 || k == n) ? 1 : (k % 2 ? 4 : 2);
    sum += w * forwardSpeed(run.system(), run.state(), frame, beanie);
  }
  r.xi_mean = r.ok ? sum * h / 3 / (T - t0) : 0;
  r.rhs_evaluations = run.rhsEvaluations();
  return r;
}

std::vector<ForwardSpeedResult> forwardSpeedSweep(const BeanieSystemSpec& spec,
                                                  const IntegratorOptions& options,
                                                  const std::vector<double>& omegas, double T,
                                                  int periods, SpeedFrame frame, int beanie,
                                                  int jobs) {
  std::vector<ForwardSpeedResult> out(omegas.size());
  parallelFor(static_cast<int>(omegas.size()), jobs, [&](int i) {
    BeanieSystemSpec s = spec;
    s.platform.omega = omegas[i];
    out[i] = meanForwardSpeed(s, options, T, periods, frame, beanie);
  });
  return out;
}

HeadingsResult asymptoticHeadings(const BeanieSystemSpec& spec, const IntegratorOptions& options,
                                  double tol, double t_max) {
  HeadingsResult r;
  BeanieRun run(spec, options);
  const BeanieSystem& sys = run.system();
  const int n = sys.beanieCount();
  const int window = static_cast<int>(std::lround(kSettleWindow / kCheckInterval));
  std::vector<std::vector<double>> history;  // headings at every check, t = (k+1)·interval
  std::vector<double> theta(n);
  double quiet_since = -1;  // start of the current stretch with every rate below tol

  for (int step = 1;; ++step) {
    const double t = std::min(step * kCheckInterval, t_max);
    if (!run.advanceTo(t)) {
      r.ok = false;
      r.error = run.status().message;
      break;
    }
    // largest rate, and the headings now
    double rate = 0;
    for (int i = 0; i < n; ++i) {
      const BeaniePose b = sys.beanie(run.state(), i);
      rate = std::max({rate, std::abs(b.thetad), std::abs(b.phi), std::abs(b.phid)});
      theta[i] = b.theta;
    }
    history.push_back(theta);
    if (!(rate < tol)) quiet_since = -1;
    else if (quiet_since < 0) quiet_since = t;

    // converged when quiet for a window and the headings did not move over it
    if (quiet_since >= 0 && t - quiet_since >= kSettleWindow &&
        static_cast<int>(history.size()) > window) {
      const std::vector<double>& before = history[history.size() - 1 - window];
      double moved = 0;
      for (int i = 0; i < n; ++i) moved = std::max(moved, std::abs(theta[i] - before[i]));
      if (moved < tol) {
        r.converged = true;
        break;
      }
    }
    if (t >= t_max) break;
  }

  // settled: from the first check after which every heading stays within tol of θ_inf
  r.theta_inf = theta;
  r.dtheta = n > 1 ? theta[n - 1] - theta[0] : 0;
  std::size_t k = history.size();
  while (k > 0) {
    double off = 0;
    for (int i = 0; i < n; ++i) off = std::max(off, std::abs(history[k - 1][i] - theta[i]));
    if (!(off < tol)) break;
    --k;
  }
  r.t_settle = std::min(static_cast<double>(k + 1) * kCheckInterval, run.time());
  r.rhs_evaluations = run.rhsEvaluations();
  return r;
}

}  // namespace ambient::sim
