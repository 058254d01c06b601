#pragma once
// The Chaplygin sleigh on a plane: a rigid body on a knife edge at P that cannot slide sideways.
// The centre of mass lies a distance b ahead of P along the heading e1 = (cos θ, sin θ). With v
// the speed of P along e1 and ω = θ̇ (Neimark & Fufaev, Dynamics of Nonholonomic Systems):
//   ẋ = v cos θ,  ẏ = v sin θ,  θ̇ = ω,
//   m v̇ = m b ω² + F·e1,   (I + m b²) ω̇ = −m b v ω + b F·e2,
// F a force (N) on the centre of mass, e2 = (−sin θ, cos θ). Unforced, the energy
// E = ½ m v² + ½ (I + m b²) ω² is conserved and the sleigh straightens out: ω → 0,
// v → √(2E/m) (b > 0). Units: kg, m, s, rad.
#include <array>
#include <utility>
#include <string>
#include <vector>

namespace ambient::sleigh {

// [[event]] kind = "force": a constant force on the centre of mass over [t, t + duration)
struct Push {
  double t = 0, duration = 0;  // s
  double fx = 0, fy = 0;       // N, world
};

// [sleigh]
struct SleighSpec {
  double m = 1;        // kg
  double I = 0.1;      // kg m², about the centre of mass
  double b = 0.5;      // m, centre of mass ahead of the knife edge
  double v0 = 0.2;     // m/s, initial speed of the knife edge along the heading
  double omega0 = 2;   // rad/s, initial turning rate
  double theta0 = 0;   // rad, initial heading
  std::vector<Push> pushes;
};

// x, y (m, the knife edge), θ (rad), v (m/s), ω (rad/s)
using SleighState = std::array<double, 5>;

// the sleigh advanced by classical Runge–Kutta steps (≤ 1 ms, split at each push's start and
// end, ending exactly at t)
class SleighRun {
 public:
  explicit SleighRun(SleighSpec spec);
  bool advanceTo(double t);
  double time() const { return t_; }
  const SleighState& state() const { return y_; }
  double energy() const;  // J
  long rhsEvaluations() const { return evaluations_; }
  std::string failure() const { return failure_; }
  const SleighSpec& spec() const { return spec_; }

 private:
  SleighState rate(double t, const SleighState& y);
  SleighSpec spec_;
  SleighState y_;
  double t_ = 0;
  long evaluations_ = 0;
  std::string failure_;
};

}  // namespace ambient::sleigh
