#pragma once
// A run sampled at increasing times into named columns: the rows of `ambient simulate --csv`,
// also what figure panels plot. One implementation per system (system.h).
#include <memory>
#include <string>
#include <vector>

#include "scene/scene_spec.h"

namespace ambient::study {

class RunSampler {
 public:
  virtual ~RunSampler() = default;
  virtual const std::vector<std::string>& columns() const = 0;
  // Advances to t (non-decreasing) and writes one value per column. Throws SimulationError.
  virtual void sample(double t, std::vector<double>& row) = 0;
  // index of a column; throws UsageError naming the known columns
  int column(const std::string& name) const;
  // how many numbered agents the columns describe ("x1", "x2", ...); 0 = none
  virtual int agents() const { return 0; }

  // Tables besides the rows, by name (kVortices, kEjections): their columns (empty: this system
  // has no such table), and their rows at the last sampled time. None by default.
  virtual std::vector<std::string> tableColumns(const std::string& table) const;
  virtual void tableRows(const std::string& table, std::vector<std::vector<double>>& rows) const;
};

// tables of vortex scenes: every vortex at each sample; every ejection so far
inline const std::string kVortices = "vortices";
inline const std::string kEjections = "ejections";

// beanie: t, xp, yp, per beanie x{i}, y{i}, theta{i}, phi{i}, xi{i}, J_LT{i}, J_RW{i}, then
//         J_X, J_Y, energy, constraint_residual
// vortex: t, xc, yc, u, v, n_vortices, energy, Lx, Ly, min_gap
// (the scene's system's sampler, system.h)
std::unique_ptr<RunSampler> makeSampler(const scene::SceneSpec& spec);

// n + 1 evenly spaced times from t0 to t1 (t1 exact)
std::vector<double> sampleTimes(double t0, double t1, long n);

}  // namespace ambient::study
