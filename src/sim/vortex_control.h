#pragma once
// The vehicle's control: when to eject a vortex pair, how strong, which way (vortex.md,
// "Impulsive ejection"; thesis §5.3), and the ejection jump itself.
#include <vector>

#include "sim/vortex_system.h"

namespace ambient::sim {

struct EjectionCommand {
  double gamma = 0;   // commanded strength Γ (< 0 ejects |Γ| at α + π)
  double alpha = 0;   // ejection angle, body frame, rad
};

// Times of every ejection the spec asks for, ascending (Fixed/Pd/VectorPd: first + i·interval
// for i < count; Schedule: the schedule's times, which the caller must have sorted).
std::vector<double> ejectionTimes(const EjectionSpec& spec);

// The command of ejection `index` (0-based, in time order) given the state just before it.
//   Fixed:    (gamma, alpha).
//   Schedule: schedule[index].
//   Pd:       e = |z_d − z_c|, ė = −Re(conj(z_d − z_c) U)/e, Γ = K_p e + K_d ė, and α so that the
//             recoil points at the set-point: α = arg(z_c − z_d) − θ_c.
//   VectorPd: J = K_p (z_d − z_c) − K_d U, Γ = |J|, recoil along J: α = arg(−J) − θ_c.
EjectionCommand ejectionCommand(const EjectionSpec& spec, int index, const VortexState& before);

// The ejection jump: +|Γ| at z_c + r e^{i(θ_c+α'+δα)} and −|Γ| at z_c + r e^{i(θ_c+α'−δα)},
// r = R + d, α' = α (Γ ≥ 0) or α + π (Γ < 0); L unchanged, so U jumps by −P_pair/c with
// P_pair = 2|Γ| (r − R²/r) sin δα e^{i(θ_c+α')} (thesis eq. 5.27 has the image sign wrong).
VortexState ejectPair(const VortexState& before, double gamma, double alpha, double delta_alpha,
                      double d);

// A vortex Γ put in at world point z = x + i y: U is kept, so L gains the vortex's impulse
// −iΓ(z − R²/conj(z − z_c)) (the Kelvin impulse of a vortex and its image).
VortexState dropVortex(const VortexState& before, double x, double y, double gamma);

}  // namespace ambient::sim
