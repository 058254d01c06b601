// The vortex system's sweep metric: the cylinder's mean forward speed over the run, so that a
// sweep of its controller's gains (ejection.kp, ejection.kd) measures how far each gets.
#include "sim/vortex_system.h"
#include "study/errors.h"
#include "systems/vortex/vortex_parts.h"

namespace ambient::study {

std::vector<std::string> vortexMetricColumns() { return {"u_mean", "T"}; }

std::vector<double> evaluateVortexMetric(const scene::SceneSpec& spec) {
  // the whole run, by dense output to t_end exactly
  sim::VortexRun run(spec.vortex(), spec.simulate.integrator());
  const double x0 = run.state().centre().real();  // m
  const double T = spec.simulate.t_end;           // s
  if (!run.advanceTo(T)) throw SimulationError(spec.path + ": " + run.status().message);
  return {(run.state().centre().real() - x0) / T, T};
}

}  // namespace ambient::study
