#pragma once
// Derived quantities of beanie runs: mean forward speed under a drive, asymptotic headings.
#include <string>
#include <vector>

#include "sim/beanie_system.h"

namespace ambient::sim {

enum class SpeedFrame { Platform, World };

struct ForwardSpeedResult {
  bool ok = true;
  std::string error;       // why the run failed (integrator message or bad arguments)
  double xi_mean = 0;      // mean forward speed ξ̄, m/s
  double T = 0;            // end of the averaging window, s (ξ̄ grows like T^(1/3) in the band)
  long rhs_evaluations = 0;
};

// Mean forward speed ξ̄ of beanie `beanie` (0-based) over the last `periods` drive periods
// (2π/ω, ω = spec.platform.omega) before T, with ξ = ẋ cos θ + ẏ sin θ relative to the platform
// (SpeedFrame::Platform) or with the world velocity (SpeedFrame::World). The mean is a composite
// Simpson rule over dense-output samples (400 per period). Integration starts at t = 0 from
// BeanieSystem::initialState().
ForwardSpeedResult meanForwardSpeed(const BeanieSystemSpec& spec, const IntegratorOptions& options,
                                    double T, int periods, SpeedFrame frame, int beanie);

// meanForwardSpeed for every ω in `omegas` (the spec's ω replaced), on `jobs` threads
// (0 = all cores); results in the order of `omegas`, independent of `jobs`.
std::vector<ForwardSpeedResult> forwardSpeedSweep(const BeanieSystemSpec& spec,
                                                  const IntegratorOptions& options,
                                                  const std::vector<double>& omegas, double T,
                                                  int periods, SpeedFrame frame, int beanie,
                                                  int jobs);

struct HeadingsResult {
  bool ok = true;
  std::string error;
  std::vector<double> theta_inf;  // headings at the end, rad
  double dtheta = 0;              // θ_N − θ_1, rad
  double t_settle = 0;            // from then on every heading is within tol of theta_inf, s
  bool converged = false;         // false: t_max reached first
  long rhs_evaluations = 0;
};

// Integrates (checking every 0.25 s) until every |θ̇_i|, |φ_i|, |φ̇_i| has stayed below tol for
// the last 20 s and no heading moved by tol or more over those 20 s, or until t_max. Rates are
// relative to the body (the beanies keep translating). t_settle is a multiple of 0.25 s.
HeadingsResult asymptoticHeadings(const BeanieSystemSpec& spec, const IntegratorOptions& options,
                                  double tol, double t_max);

}  // namespace ambient::sim
