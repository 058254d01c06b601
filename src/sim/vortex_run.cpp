// VortexRun: the cylinder + vortices model driven by Dormand–Prince, piecewise between ejections.
#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <sstream>

#include "sim/vortex_control.h"
#include "sim/vortex_kernel.h"
#include "sim/vortex_system.h"

namespace ambient::sim {
namespace {

std::string number(double v) {
  std::ostringstream s;
  s.precision(10);
  s << v;
  return s.str();
}

// the state just after set-up: the body as given, plus the neighbour's pair if enabled
VortexState initialState(const VortexSystemSpec& spec) {
  const VortexState s0 = VortexState::fromParams(spec.body, spec.vortices);
  const NeighbourSpec& nb = spec.neighbour;
  if (!nb.enabled) return s0;
  // the pair leaves the neighbour towards the cylinder, turned by the impact angle
  const std::complex<double> znb{nb.x, nb.y}, I{0, 1};
  const double beta = std::arg(s0.centre() - znb) + nb.impact_angle;
  const double r = spec.body.R + nb.d;
  const std::complex<double> zp = znb + std::polar(r, beta + nb.delta_alpha);
  const std::complex<double> zm = znb + std::polar(r, beta - nb.delta_alpha);
  std::vector<double> x = s0.x(), y = s0.y(), kappa = s0.kappa();
  x.insert(x.end(), {zp.real(), zm.real()});
  y.insert(y.end(), {zp.imag(), zm.imag()});
  kappa.insert(kappa.end(), {nb.kappa, -nb.kappa});
  // free space: the pair came from far away, carrying its free-space impulse −i Σ κ ζ; rest: the
  // body has exactly its given velocity now, which leaves a spurious drift after the encounter
  const std::complex<double> pair_impulse = -I * nb.kappa * (zp - zm);
  VortexState s(spec.body, s0.centre(), s0.heading(), s0.impulse() + pair_impulse, x, y, kappa);
  if (nb.start_free_space) return s;
  const std::complex<double> L =
      s.totalMass() * std::complex<double>(spec.body.u, spec.body.v) + s.vortexImpulse();
  return VortexState(spec.body, s0.centre(), s0.heading(), L, std::move(x), std::move(y),
                     std::move(kappa));
}

}  // namespace

// one jump of the state: a controller's ejection, a manual one, or a vortex put in
struct Jump {
  enum Kind { Controller, Manual, Drop } kind;
  int index;  // the controller's ejection number, or the event's in its list
};

struct VortexRun::Impl {
  VortexSystemSpec spec;
  CylinderParams body;              // radius, mass, spin of the state (positions live in y)
  std::vector<double> times;        // jump times, ascending
  std::vector<Jump> jumps;          // what happens at each
  int next = 0;                     // first jump not yet applied
  // constants of the current piece, read by the right-hand side
  std::complex<double> L;
  double c = 1;                     // m + πR²
  double kappa_sum = 0;
  std::vector<double> kappa, ix, iy;
  long n_rhs = 0;
  int bad = -1;                     // a vortex on/inside the wall seen by the rhs (0-based)
  double t_bad = 0;
  // the trajectory
  DormandPrince dp;
  double t = 0;
  Eigen::VectorXd y;                // [x_c, y_c, θ_c, x_1..x_N, y_1..y_N] at t
  VortexState state;
  IntegratorStatus status;
  std::vector<EjectionRecord> records;

  Impl(VortexSystemSpec s, IntegratorOptions opt)
      : spec(std::move(s)),
        dp([this](double tt, const Eigen::VectorXd& q, Eigen::VectorXd& dq) { rhs(tt, q, dq); },
           opt) {}

  void rhs(double tt, const Eigen::VectorXd& q, Eigen::VectorXd& dq) {
    // images and U = (L − P_v)/c, then the O(N²) vortex velocities, straight on the state vector
    ++n_rhs;
    const int n = static_cast<int>(kappa.size());
    const double* x = q.data() + 3;
    const double* yv = x + n;
    std::complex<double> pv;
    const int k = vortexImages(n, x, yv, kappa.data(), q[0], q[1], body.R, ix.data(), iy.data(), &pv);
    if (k >= 0) {
      // a trial state through the wall: NaN makes the integrator reject and shorten the step
      bad = k;
      t_bad = tt;
      dq.setConstant(std::numeric_limits<double>::quiet_NaN());
      return;
    }
    const std::complex<double> U = (L - pv) / c;
    dq[0] = U.real();
    dq[1] = U.imag();
    dq[2] = body.spin;
    vortexVelocityKernel(n, x, yv, kappa.data(), kappa_sum, q[0], q[1], body.R, U, ix.data(),
                         iy.data(), dq.data() + 3, dq.data() + 3 + n);
  }

  // adopt a state (at set-up or after an ejection): constants for the rhs, the ODE vector
  void adopt(const VortexState& s) {
    state = s;
    L = s.impulse();
    c = s.totalMass();
    kappa = s.kappa();
    kappa_sum = 0;
    for (double kk : kappa) kappa_sum += kk;
    const int n = s.size();
    ix.assign(n, 0);
    iy.assign(n, 0);
    y.resize(3 + 2 * n);
    y[0] = s.centre().real();
    y[1] = s.centre().imag();
    y[2] = s.heading();
    for (int k = 0; k < n; ++k) {
      y[3 + k] = s.x()[k];
      y[3 + n + k] = s.y()[k];
    }
  }

  VortexState stateOf(const Eigen::VectorXd& q) const {
    const int n = static_cast<int>(kappa.size());
    return VortexState(body, {q[0], q[1]}, q[2], L, std::vector<double>(q.data() + 3, q.data() + 3 + n),
                       std::vector<double>(q.data() + 3 + n, q.data() + 3 + 2 * n), kappa);
  }

  void fail(double at, const std::string& why) {
    status.ok = false;
    status.t_fail = at;
    status.message = why;
  }

  // a vortex on or inside the body ends the run (never reflect, merge or delete)
  bool checkOutside(const VortexState& s) {
    int k = -1;
    const double gap = s.minGap(&k);
    if (!(gap <= 0)) return true;
    fail(t, "vortex " + std::to_string(k + 1) + " is inside the body (|z| - R = " + number(gap) +
                ") at t = " + number(t));
    return false;
  }

  bool integrate(double target, bool hard_stop);
  bool jump();
  void scheduleJumps();
};

void VortexRun::Impl::scheduleJumps() {
  // the controller's ejections, then the events, each in time order (a stable sort keeps the
  // controller's first at equal times, and the events in the order the scene gives them)
  std::vector<std::pair<double, Jump>> all;
  const std::vector<double> controller = ejectionTimes(spec.ejection);
  for (size_t i = 0; i < controller.size(); ++i) all.push_back({controller[i], {Jump::Controller, int(i)}});
  for (size_t i = 0; i < spec.manual_ejections.size(); ++i)
    all.push_back({spec.manual_ejections[i].t, {Jump::Manual, int(i)}});
  for (size_t i = 0; i < spec.drops.size(); ++i) all.push_back({spec.drops[i].t, {Jump::Drop, int(i)}});
  std::stable_sort(all.begin(), all.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  for (const auto& [t, j] : all) {
    times.push_back(t);
    jumps.push_back(j);
  }
}

bool VortexRun::Impl::integrate(double target, bool hard_stop) {
  bad = -1;
  bool ok;
  IntegratorStatus why;
  if (hard_stop || next >= static_cast<int>(times.size())) {
    ok = dp.advanceTo(target, y, hard_stop);
    why = dp.status();
  } else {
    // a sample before the next ejection: a probe copy may step past the ejection for its dense
    // output; the trajectory itself moves on only if it did not, so it never crosses one
    DormandPrince probe = dp;
    ok = probe.advanceTo(target, y, false);
    why = probe.status();
    if (ok && probe.time() <= times[next]) dp = std::move(probe);
  }
  if (!ok) {
    const IntegratorStatus& s = why;
    const double at = s.ok ? target : s.t_fail;
    if (bad >= 0)
      fail(at, "vortex " + std::to_string(bad + 1) + " reached the body surface (|z| <= R) near t = " +
                   number(t_bad) + "; tighten rtol/atol (integrator: " + s.message + ")");
    else
      fail(at, s.message);
    return false;
  }
  t = target;
  state = stateOf(y);
  return checkOutside(state);
}

bool VortexRun::Impl::jump() {
  // an ejection (L kept) commanded from the state just before, or a vortex put in (U kept);
  // then the integrator restarts on the new state
  const Jump j = jumps[next++];
  if (j.kind == Jump::Drop) {
    const VortexDrop& d = spec.drops[j.index];
    adopt(dropVortex(state, d.x, d.y, d.gamma));
  } else {
    EjectionCommand cmd;
    if (j.kind == Jump::Controller) cmd = ejectionCommand(spec.ejection, j.index, state);
    else cmd = {spec.manual_ejections[j.index].gamma, spec.manual_ejections[j.index].alpha};
    records.push_back({t, cmd.gamma, cmd.alpha});
    adopt(ejectPair(state, cmd.gamma, cmd.alpha, spec.ejection.delta_alpha, spec.ejection.d));
  }
  if (!checkOutside(state)) return false;
  dp.reset(t, y);
  if (!dp.status().ok) {
    fail(t, dp.status().message);
    return false;
  }
  return true;
}

VortexRun::VortexRun(VortexSystemSpec spec, IntegratorOptions options)
    : impl_(std::make_unique<Impl>(std::move(spec), options)) {
  Impl& m = *impl_;
  // a stable time order for scheduled ejections
  std::stable_sort(m.spec.ejection.schedule.begin(), m.spec.ejection.schedule.end(),
                   [](const ScheduledEjection& a, const ScheduledEjection& b) { return a.t < b.t; });
  m.scheduleJumps();
  m.body.R = m.spec.body.R;
  m.body.m = m.spec.body.m;
  m.body.spin = m.spec.body.spin;
  m.adopt(initialState(m.spec));
  if (m.checkOutside(m.state)) m.dp.reset(0.0, m.y);
}

bool VortexRun::continueWith(VortexSystemSpec spec) {
  Impl& m = *impl_;
  // the vortices' places are relative to the body's radius: a new radius has no such state
  if (!m.status.ok || spec.body.R != m.body.R) return false;
  std::stable_sort(spec.ejection.schedule.begin(), spec.ejection.schedule.end(),
                   [](const ScheduledEjection& a, const ScheduledEjection& b) { return a.t < b.t; });
  m.spec = std::move(spec);
  // the new jump times (ejections, events); those up to now count as applied
  m.times.clear();
  m.jumps.clear();
  m.scheduleJumps();
  m.next = static_cast<int>(std::upper_bound(m.times.begin(), m.times.end(), m.t) - m.times.begin());
  // the same vortices, centre, heading and impulse L; the body's mass and spin are the new ones
  m.body.m = m.spec.body.m;
  m.body.spin = m.spec.body.spin;
  const VortexState& s = m.state;
  m.adopt(VortexState(m.body, s.centre(), s.heading(), s.impulse(), s.x(), s.y(), s.kappa()));
  m.dp.reset(m.t, m.y);
  return m.dp.status().ok;
}

VortexRun::~VortexRun() = default;
VortexRun::VortexRun(VortexRun&&) noexcept = default;
VortexRun& VortexRun::operator=(VortexRun&&) noexcept = default;

bool VortexRun::advanceTo(double t) {
  Impl& m = *impl_;
  if (!m.status.ok) return false;
  assert(t >= m.t);
  // every jump up to t: hard stop on it, jump, restart (one before the start applies at once)
  while (m.next < static_cast<int>(m.times.size()) && m.times[m.next] <= t) {
    if (m.times[m.next] > m.t && !m.integrate(m.times[m.next], true)) return false;
    if (!m.jump()) return false;
  }
  if (t > m.t && !m.integrate(t, false)) return false;
  return true;
}

double VortexRun::time() const { return impl_->t; }
const VortexState& VortexRun::state() const { return impl_->state; }
const IntegratorStatus& VortexRun::status() const { return impl_->status; }
const std::vector<EjectionRecord>& VortexRun::ejections() const { return impl_->records; }
long VortexRun::rhsEvaluations() const { return impl_->n_rhs; }
double VortexRun::lastStepSize() const { return impl_->dp.lastStepSize(); }
const VortexSystemSpec& VortexRun::spec() const { return impl_->spec; }

double VortexRun::nextEjectionTime() const {
  const Impl& m = *impl_;
  return m.next < static_cast<int>(m.times.size()) ? m.times[m.next]
                                                    : std::numeric_limits<double>::infinity();
}

}  // namespace ambient::sim
