#pragma once
// A run sampled at increasing times into named columns: the rows of `ambient simulate --csv`,
// also what figure panels plot. One implementation per system.
#include <memory>
#include <string>
#include <vector>

#include "scene/scene_spec.h"
#include "sim/vortex_system.h"

namespace ambient::study {

class RunSampler {
 public:
  virtual ~RunSampler() = default;
  virtual const std::vector<std::string>& columns() const = 0;
  // Advances to t (non-decreasing) and writes one value per column. Throws SimulationError.
  virtual void sample(double t, std::vector<double>& row) = 0;
  // index of a column; throws UsageError naming the known columns
  int column(const std::string& name) const;
};

// beanie: t, xp, yp, per beanie x{i}, y{i}, theta{i}, phi{i}, xi{i}, J_LT{i}, J_RW{i}, then
//         J_X, J_Y, energy, constraint_residual
// vortex: t, xc, yc, u, v, n_vortices, energy, Lx, Ly, min_gap
std::unique_ptr<RunSampler> makeSampler(const scene::SceneSpec& spec);

// the vortex sampler's run, for per-vortex tables and paths (nullptr for other systems)
const sim::VortexRun* vortexRunOf(const RunSampler& sampler);

// n + 1 evenly spaced times from t0 to t1 (t1 exact)
std::vector<double> sampleTimes(double t0, double t1, long n);

}  // namespace ambient::study
