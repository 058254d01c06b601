#pragma once
// Adaptive Dormand–Prince 5(4) integrator with dense output (Hairer, Nørsett & Wanner, DOPRI5).
//
// Samples land at exact times: advanceTo(t) steps until the step interval covers t and then
// evaluates the 4th-order continuous extension there, so frame i is at t0 + i·Δt, never "the
// nearest step". The integrator never fails by throwing: a non-finite state, a step-size
// underflow or too many steps stops it, and status() says when and why. The one exception is a
// stop request (sim/stop.h): advanceTo throws Stopped between two steps.
#include <Eigen/Core>
#include <functional>
#include <limits>
#include <string>

namespace ambient::sim {

struct IntegratorOptions {
  double rtol = 1e-8;                                       // relative tolerance per component
  double atol = 1e-10;                                      // absolute tolerance per component
  double h_initial = 0;                                     // first step; 0 = estimate
  double h_max = std::numeric_limits<double>::infinity();   // largest step
  long max_steps = 20'000'000;                              // accepted + rejected steps cap
};

struct IntegratorStatus {
  bool ok = true;
  double t_fail = 0;      // time at which the run stopped (valid when !ok)
  std::string message;    // why it stopped, naming the time
};

class DormandPrince {
 public:
  // dydt = f(t, y); the callback writes dydt (already sized like y) and must not resize it.
  using Rhs = std::function<void(double t, const Eigen::VectorXd& y, Eigen::VectorXd& dydt)>;

  explicit DormandPrince(Rhs rhs, IntegratorOptions options = {});

  // Starts (or restarts, e.g. after an impulsive event that changes the state) at (t0, y0).
  // The state dimension may differ from the previous run.
  void reset(double t0, const Eigen::VectorXd& y0);

  // Advances to t_target (>= the last target) and writes y(t_target) into y_out. With
  // hard_stop the integrator never steps past t_target (use it before a discontinuity) and
  // y_out is the step's end state exactly. A finite `barrier` (>= t_target) is a time no step
  // goes past either, without a stop at t_target: sampling before a discontinuity of the
  // right-hand side at `barrier` keeps every step on its side. Returns false when the run has
  // failed (see status()).
  bool advanceTo(double t_target, Eigen::VectorXd& y_out, bool hard_stop = false,
                 double barrier = std::numeric_limits<double>::infinity());

  double time() const { return t_; }                   // end of the last accepted step
  const Eigen::VectorXd& state() const { return y_; }  // state at time()
  const IntegratorStatus& status() const { return status_; }
  long rhsEvaluations() const { return n_rhs_; }
  long acceptedSteps() const { return n_accepted_; }
  long rejectedSteps() const { return n_rejected_; }
  double lastStepSize() const { return h_last_; }

 private:
  bool step(double h_limit);
  double errorNorm() const;
  double initialStep();
  void evalDense(double t, Eigen::VectorXd& out) const;
  void fail(double t, const std::string& why);
  void call(double t, const Eigen::VectorXd& y, Eigen::VectorXd& dydt);

  Rhs rhs_;
  IntegratorOptions opt_;
  IntegratorStatus status_;
  double t_ = 0, t_old_ = 0;   // current step interval [t_old_, t_]
  double h_ = 0;               // proposed next step
  double h_last_ = 0;          // last accepted step
  double err_old_ = 1e-4;      // PI controller memory
  bool has_step_ = false;      // dense output available
  bool reject_streak_ = false;
  long n_rhs_ = 0, n_accepted_ = 0, n_rejected_ = 0;
  // stages (k1 = f at step start, FSAL: k7 becomes the next k1), trial state, dense coefficients
  Eigen::VectorXd y_, y_old_, y_new_, k1_, k2_, k3_, k4_, k5_, k6_, k7_, tmp_, err_;
  Eigen::VectorXd r1_, r2_, r3_, r4_, r5_;
};

}  // namespace ambient::sim
