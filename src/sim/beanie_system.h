#pragma once
// Chaplygin beanies on a translating platform (thesis Ch. 3 and 4; the model and where it
// corrects the thesis' printed equations: docs/model/beanie.md).
//
// Coordinates: q = (x_1, y_1, θ_1, φ_1, …, x_N, y_N, θ_N, φ_N, x_p, y_p) with (x_i, y_i) the
// centre of mass of beanie i relative to the platform, θ_i its heading, φ_i its rotor angle
// relative to the body, and (x_p, y_p) the platform position in the world. The state is
// y = [q; q̇]. The mass matrix is constant, so every right-hand side is one KKT solve
//   M_q q̈ = f + Aᵀλ (+ Eμ),   A q̈ = −Ȧ q̇   (and G q̈ = −(velocity terms of g̈) when driven),
// done here by a Schur complement on the constraint rows with M_q⁻¹ precomputed.
#include <Eigen/Core>
#include <Eigen/LU>
#include <array>
#include <vector>

#include "sim/integrator.h"

namespace ambient::sim {

// One beanie. Units are consistent SI-like units (kg, m, s); any consistent set works.
struct BeanieParams {
  double m = 1;  // mass of body + rotor, kg
  double B = 1;  // rotor moment of inertia about its axis, kg·m²
  double C = 1;  // body moment of inertia about the centre of mass, kg·m²
  double a = 1;  // distance of the wheel behind the centre of mass, m
  double k = 1;  // torsional spring between rotor and body, N·m/rad
};

// Initial state of one beanie, relative to the platform.
struct BeanieStart {
  double x = 0, y = 0;      // centre of mass, m, platform frame
  double theta = 0;         // heading, rad
  double phi = 0;           // rotor angle relative to the body, rad
  double xd = 0, yd = 0;    // centre-of-mass velocity relative to the platform, m/s
  double thetad = 0;        // rad/s
  double phid = 0;          // rad/s
};

// How the platform moves.
//  Free:      passive platform of mass M (Ch. 3.1, Ch. 4).
//  Servo:     position prescribed from the target's heading, (x_p, y_p) = R(θ_j)[0, A sin ωt]
//             (eq. 3.24), enforced by a force on the platform only; independent of M.
//  Holonomic: the same x_p(θ_j, t) substituted into L (constraint force Gᵀμ); depends on M.
//  Accel:     platform acceleration prescribed with θ_j frozen, ẍ_p = Aω² sin ωt sin θ_j,
//             ÿ_p = −Aω² sin ωt cos θ_j.
//  Tethered:  free platform tied to the world origin by a spring K and a damper c.
enum class PlatformDrive { Free, Servo, Holonomic, Accel, Tethered };

struct PlatformParams {
  double M = 1;                             // platform mass, kg
  PlatformDrive drive = PlatformDrive::Free;
  double amplitude = 1, omega = 1;          // drive amplitude A, m, and frequency ω, rad/s
  int target = 0;                           // 0-based beanie whose heading steers the drive
  double K = 1, c = 0;                      // tether spring, N/m, and damper, N·s/m
  double x = 0, y = 0, xd = 0, yd = 0;      // initial position, m, and velocity, m/s, world
                                            // (free and tethered only)
};

// A constant force over [t, t + duration) on the platform or on a beanie's centre of mass,
// world frame (a timed event of the scene; a spring pull is a sequence of them). The run stops
// the integrator at both ends, so the force switches exactly there (docs/model/beanie.md).
struct ForceEvent {
  int beanie = -1;              // 0-based beanie, or -1: the platform
  double t = 0, duration = 0;   // s
  double fx = 0, fy = 0;        // N, world
};

struct BeanieSystemSpec {
  PlatformParams platform;
  std::vector<BeanieParams> beanies;
  std::vector<BeanieStart> starts;  // same length as beanies
  std::vector<ForceEvent> forces;   // timed external forces, any order
};

struct BeanieDiagnostics {
  double energy = 0;                  // kinetic + rotor springs (+ tether spring), J
  Eigen::Vector2d momentum = Eigen::Vector2d::Zero();  // total linear momentum, world, kg·m/s
  std::vector<double> J_LT, J_RW;     // per beanie, eq. 3.14 in that beanie's frame
  double J_X = 0, J_Y = 0;            // total momentum along / across beanie 1's heading
  double constraint_residual = 0;     // max |wheel constraint| (velocity level), and |g|, |ġ|
                                      // of the servo / holonomic drive
};

struct BeaniePose {
  double x, y, theta, phi, xd, yd, thetad, phid;  // relative to the platform (see BeanieStart)
};

struct KktSolution {
  Eigen::VectorXd qdd;     // generalised accelerations, same layout as q
  Eigen::VectorXd lambda;  // wheel multipliers (lateral wheel force), one per beanie, N
  Eigen::VectorXd mu;      // drive force multipliers (2; empty for free / tethered)
};

// The model. rhs() does not allocate; it uses mutable workspace, so a BeanieSystem must not be
// shared between threads that integrate concurrently (use one per thread; copying is cheap).
class BeanieSystem {
 public:
  // Assumes a validated spec (scene/ validates): starts.size() == beanies.size() >= 1, a valid
  // target index, positive masses and inertias.
  explicit BeanieSystem(BeanieSystemSpec spec);

  int beanieCount() const { return n_beanies_; }
  int dim() const { return 2 * n_q_; }  // size of y = [q; q̇]

  // The starts relative to the platform. Free / tethered: the platform at (x, y) with velocity
  // (xd, yd); the relative velocities are projected onto the wheel constraints (an impulsive
  // grip, momentum-conserving; a no-op for consistent starts). Driven: x_p = y_p = 0, platform
  // velocity R(θ_j(0))[0, Aω], relative velocities projected with the platform held.
  Eigen::VectorXd initialState() const;

  void rhs(double t, const Eigen::VectorXd& y, Eigen::VectorXd& dydt) const;
  // The generalised forces of the external forces acting during the piece of the run that
  // starts at t (ForceEvents with t_start <= t < t_start + duration), and setting them as the
  // ones rhs() adds until the next call (BeanieRun switches them at the pieces' ends).
  Eigen::VectorXd externalLoad(double t) const;
  void setExternalLoad(const Eigen::VectorXd& load);
  KktSolution solve(double t, const Eigen::VectorXd& y) const;  // the KKT solve alone

  BeaniePose beanie(const Eigen::VectorXd& y, int i) const;
  Eigen::Vector2d platformPosition(const Eigen::VectorXd& y) const;  // world, m
  Eigen::Vector2d platformVelocity(const Eigen::VectorXd& y) const;  // world, m/s
  BeanieDiagnostics diagnostics(double t, const Eigen::VectorXd& y) const;
  const BeanieSystemSpec& spec() const { return spec_; }

  // index of coordinate `c` (0 x, 1 y, 2 θ, 3 φ) of beanie i, and of the platform's x_p, in q
  static int coord(int i, int c) { return 4 * i + c; }
  int platformIndex() const { return 4 * n_beanies_; }

 private:
  // a sparse row of a constraint or a sparse column of a force (at most 3 entries)
  struct Sparse {
    std::array<int, 3> idx{};
    std::array<double, 3> val{};
    int nnz = 0;
  };
  bool driven() const;
  void buildConstraints(double t, const Eigen::Ref<const Eigen::VectorXd>& q,
                        const Eigen::Ref<const Eigen::VectorXd>& qd) const;
  void kkt(double t, const Eigen::VectorXd& y) const;  // fills qdd_ and nu_
  void projectVelocities(Eigen::VectorXd& y) const;

  BeanieSystemSpec spec_;
  int n_beanies_ = 0, n_q_ = 0, n_c_ = 0;  // beanies, coordinates, constraint rows
  Eigen::MatrixXd mass_, mass_inv_;        // constant M_q and its inverse
  // per-call workspace (mutable: see the class comment)
  mutable std::vector<Sparse> rows_, cols_;  // constraint rows C, force columns E
  mutable Eigen::VectorXd f_, u_, b_, rc_, nu_, qdd_;
  mutable Eigen::MatrixXd minv_e_, schur_;
  mutable Eigen::PartialPivLU<Eigen::MatrixXd> lu_;
  Eigen::VectorXd load_;          // external generalised forces of the current piece (or empty)
};

// A simulation in progress: system + integrator, sampled at exact times (dense output).
class BeanieRun {
 public:
  BeanieRun(BeanieSystemSpec spec, IntegratorOptions options);
  BeanieRun(const BeanieRun&) = delete;  // the integrator holds a pointer to system_
  BeanieRun& operator=(const BeanieRun&) = delete;

  // Advances to t >= time(); false on failure, and status() says when and why (a non-finite
  // right-hand side at the start is reported too, instead of stepping with a NaN step size).
  bool advanceTo(double t);
  double time() const { return t_; }                    // time of state()
  const Eigen::VectorXd& state() const { return y_; }   // y at time()
  const IntegratorStatus& status() const;
  const BeanieSystem& system() const { return system_; }
  long rhsEvaluations() const { return dp_.rhsEvaluations(); }
  double lastStepSize() const { return dp_.lastStepSize(); }  // s, the last accepted step
  // Continues from the state at time() with `spec`'s parameters (a branch: the starts in `spec`
  // are ignored; a driven platform keeps its position and velocity, and its acceleration follows
  // the new drive). False, and nothing changed, when `spec` has another number of beanies.
  bool continueWith(BeanieSystemSpec spec);

 private:
  void scheduleForces();           // boundaries_ from the spec's forces, from time() on
  bool crossBoundaries(double t);  // every force switch up to t: hard stop, new load, restart

  BeanieSystem system_;
  std::vector<double> boundaries_;  // the force switches, ascending, unique
  size_t next_boundary_ = 0;
  DormandPrince dp_;
  IntegratorStatus start_status_;  // set when the start itself is bad
  double t_ = 0;
  Eigen::VectorXd y_;
};

}  // namespace ambient::sim
