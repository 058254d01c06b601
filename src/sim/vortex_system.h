#pragma once
// A rigid circular cylinder in an ideal fluid (ρ = 1) with N point vortices: the standard model
// (Shashikanth, Marsden, Burdick & Kelly 2002; Milne-Thomson's circle theorem), which corrects
// the thesis' Chapter 5 formulas; see docs/model/vortex.md.
//
// State: body centre z_c, heading θ_c and the inertial vortex positions ζ_k (world frame). The
// linear impulse L = c U + P_v is constant between ejections and kept outside the ODE state; the
// body velocity is algebraic, U = (L − P_v)/c with c = m + πR². The body feels no torque, so its
// spin θ̇_c never changes. Vortices are numbered 1-based in messages: the initial vortices first,
// then the neighbour pair (+κ, −κ), then two per ejection (+Γ, −Γ) and one per dropped vortex,
// in time order.
#include <complex>
#include <memory>
#include <vector>

#include "sim/integrator.h"

namespace ambient::sim {

struct CylinderParams {
  double R = 1;          // radius
  double m = -1;         // body mass; < 0 means neutrally buoyant, π R² (ρ = 1)
  double x = 0, y = 0;   // initial centre, world
  double u = 0, v = 0;   // initial velocity, world
  double theta = 0;      // initial heading, rad
  double spin = 0;       // constant rotation rate θ̇_c, rad/s (no torque: it never changes)
};

struct PointVortex {
  double x = 0, y = 0;   // world position
  double kappa = 0;      // circulation, counter-clockwise > 0
};

enum class EjectionController { None, Fixed, Schedule, Pd, VectorPd };

struct ScheduledEjection {
  double t = 0;       // ejection time
  double gamma = 0;   // strength Γ (< 0 ejects |Γ| at α + π)
  double alpha = 0;   // ejection angle, body frame, rad
};

struct EjectionSpec {
  EjectionController controller = EjectionController::None;
  double interval = 1;          // Δt between ejections
  double first = 1;             // time of the first ejection
  int count = 0;                // number of ejections (Fixed, Pd, VectorPd)
  double delta_alpha = 0.1;     // half-angle δα between the pair, rad
  double d = 0.1;               // stand-off of the new vortices from the surface
  double gamma = 1, alpha = 0;  // Fixed: strength and ejection angle (body frame, rad)
  std::vector<ScheduledEjection> schedule;   // Schedule: explicit (t, Γ, α) list
  double kp = 0.25, kd = 1.15;  // Pd / VectorPd gains
  double target_x = 1, target_y = 1;  // set-point, world
};

// A pair shed by a virtual neighbour body (not simulated) towards the cylinder (§5.2).
struct NeighbourSpec {
  bool enabled = false;
  double x = -5, y = 0;         // virtual neighbour body centre, world
  double impact_angle = 0;      // turns the pair off the line to the cylinder, rad
  double kappa = 1;             // pair strength κ
  double delta_alpha = 0.1, d = 0.1;  // half-angle (rad) and stand-off from the neighbour
  bool start_free_space = true; // L = pair's free-space impulse (default) or body exactly at rest
};

// A point vortex put into the fluid at time t (a timed event of the scene): the body's velocity
// is continuous, so the impulse L jumps by the vortex's share −iΓ(ζ − R²/conj(ζ − z_c)).
struct VortexDrop {
  double t = 0;            // s
  double x = 0, y = 0;     // world position, outside the body at t
  double gamma = 0;        // circulation Γ, counter-clockwise > 0
};

struct VortexSystemSpec {
  CylinderParams body;
  std::vector<PointVortex> vortices;  // initial vortices, world
  EjectionSpec ejection;
  NeighbourSpec neighbour;
  // timed events besides the controller's: vortices put in, and ejections with a given (Γ, α)
  // (the same jump as the controller's, with the ejection's δα and d), any order
  std::vector<VortexDrop> drops;
  std::vector<ScheduledEjection> manual_ejections;
};

struct EjectionRecord {
  double t, gamma, alpha;   // commanded values (alpha body frame, rad; gamma may be < 0)
};

struct VortexDiagnostics {
  double energy = 0;                 // E (invariant between ejections)
  double Lx = 0, Ly = 0;             // linear impulse c U + P_v, recomputed from the state
  double u = 0, v = 0;               // body velocity U, world
  int n_vortices = 0;
  double min_gap = 0;                // min over k of |z_k| − R (inf if there are no vortices)
};

// The model at one instant: body, vortices (contiguous x[], y[], kappa[] arrays), velocities,
// the flow field and diagnostics. Immutable once built; image positions and U are precomputed,
// so every method is const and allocation-free (copies are independent, safe across threads).
class VortexState {
 public:
  VortexState() = default;
  // Body of radius body.R and mass body.m (body.x/y/u/v/theta are ignored), centre and heading
  // (rad), linear impulse L (world) and vortices (world positions). Vortices must lie outside
  // the body (|z_k| > R); check minGap() first when the input is untrusted.
  VortexState(const CylinderParams& body, std::complex<double> centre, double heading,
              std::complex<double> impulse, std::vector<double> x, std::vector<double> y,
              std::vector<double> kappa);
  // The body as given by its initial centre, heading and velocity (L = c U + P_v).
  static VortexState fromParams(const CylinderParams& body, const std::vector<PointVortex>& vortices);

  double radius() const { return R_; }
  double mass() const { return m_; }            // body mass m
  double totalMass() const { return c_; }       // c = m + πR² (body + added mass)
  double spin() const { return spin_; }         // θ̇_c, rad/s
  std::complex<double> centre() const { return zc_; }   // world
  double heading() const { return theta_; }             // rad
  std::complex<double> impulse() const { return L_; }   // L, world
  int size() const { return static_cast<int>(kappa_.size()); }
  const std::vector<double>& x() const { return x_; }        // world
  const std::vector<double>& y() const { return y_; }        // world
  const std::vector<double>& kappa() const { return kappa_; }
  PointVortex vortex(int k) const { return {x_[k], y_[k], kappa_[k]}; }   // 0-based

  // U = ż_c = (L − P_v)/c, world.
  std::complex<double> bodyVelocity() const { return U_; }
  // P_v = −i Σ κ_k (ζ_k − R²/conj(z_k)), the vortices' share of the impulse.
  std::complex<double> vortexImpulse() const { return Pv_; }
  // Inertial velocity of every vortex (the fluid velocity at ζ_k without its own singular
  // term) into vx[0..size()), vy[0..size()). O(N²), no allocation.
  void vortexVelocities(double* vx, double* vy) const;
  // Inertial fluid velocity u + i v at a world point outside the body; inside (|z| < R) the rigid
  // body velocity U + i θ̇_c (z − z_c).
  std::complex<double> fluidVelocity(std::complex<double> z_world) const;
  // ψ = Im(w − conj(U) z): the stream function in the frame translating with the body (Im w
  // alone is not constant on |z| = R; the body's rotation does not move an ideal fluid round a
  // circle). |z| = R is a streamline; contours of ψ are the streamlines. O(N).
  double streamFunction(std::complex<double> z_world) const;
  // min over k of |z_k| − R (inf if there are no vortices), and the 0-based vortex attaining it.
  double minGap(int* which = nullptr) const;
  VortexDiagnostics diagnostics() const;

 private:
  void refresh();

  double R_ = 1, m_ = 3.141592653589793, c_ = 6.283185307179586, spin_ = 0;
  std::complex<double> zc_{}, L_{}, U_{}, Pv_{};
  double theta_ = 0, kappa_sum_ = 0;
  std::vector<double> x_, y_, kappa_;
  std::vector<double> ix_, iy_;   // images R²/conj(z_k), relative to the centre
};

// A run of the model: integrates piecewise between ejections with the Dormand–Prince integrator,
// applies each ejection at its exact time (hard stop, jump, reset) and samples any time by dense
// output without ever stepping the trajectory across an ejection. Movable, not copyable.
class VortexRun {
 public:
  // Builds the initial state (adds the neighbour pair and sets L as NeighbourSpec says). An
  // initial vortex on or inside the body makes status() fail at once (no throw).
  VortexRun(VortexSystemSpec spec, IntegratorOptions options);
  ~VortexRun();
  VortexRun(VortexRun&&) noexcept;
  VortexRun& operator=(VortexRun&&) noexcept;

  // Advances to t (>= time()), applying every ejection with time <= t; state() is then the state
  // at t, after any ejection at exactly t. Returns false on failure: a vortex reaching the body
  // (|z_k| <= R; the message names the vortex, 1-based, and the time) or an integrator failure.
  bool advanceTo(double t);
  double time() const;
  const VortexState& state() const;      // at time()
  const IntegratorStatus& status() const;
  const std::vector<EjectionRecord>& ejections() const;   // applied so far
  long rhsEvaluations() const;
  double lastStepSize() const;           // s, the last accepted step
  const VortexSystemSpec& spec() const;
  // Continues from the state at time() with `spec`'s parameters (a branch): the same vortices,
  // centre, heading and impulse L, the new body mass and spin (so the body's velocity follows
  // from L), the new ejection schedule and gains (ejections due up to time() count as done).
  // The starts in `spec` are ignored. False, and nothing changed, for another body radius.
  bool continueWith(VortexSystemSpec spec);
  // Time of the next jump not yet applied: an ejection or a vortex put in (inf if none).
  double nextEjectionTime() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ambient::sim
