// The vortex sampler: its columns and rows, and its tables (every vortex at each sample,
// every ejection so far).
#include <cmath>
#include <memory>

#include "study/errors.h"
#include "study/run_sampler.h"
#include "systems/vortex/vortex_parts.h"
#include "systems/vortex/vortex_traits.h"

namespace ambient::study {

std::vector<std::string> vortexColumns() {
  return {"t", "xc", "yc", "u", "v", "n_vortices", "energy", "Lx", "Ly", "min_gap"};
}

void vortexRow(double t, const sim::VortexState& s, std::vector<double>& row) {
  const sim::VortexDiagnostics d = s.diagnostics();
  const auto c = s.centre();
  row = {t, c.real(), c.imag(), d.u, d.v, double(d.n_vortices), d.energy, d.Lx, d.Ly, d.min_gap};
}

namespace {

class VortexSampler : public RunSampler {
 public:
  explicit VortexSampler(const scene::SceneSpec& spec)
      : path_(spec.path), run_(spec.vortex(), spec.simulate.integrator()) {}
  const std::vector<std::string>& columns() const override { return columns_; }

  void sample(double t, std::vector<double>& row) override {
    if (!run_.advanceTo(t))
      throw SimulationError("simulation of " + path_ + " failed: " + run_.status().message);
    vortexRow(run_.time(), run_.state(), row);
  }
  // "vortices": t, k, x, y, kappa of every vortex now; "ejections": t, gamma, alpha of each so far
  std::vector<std::string> tableColumns(const std::string& table) const override {
    if (table == kVortices) return {"t", "k", "x", "y", "kappa"};
    if (table == kEjections) return {"t", "gamma", "alpha"};
    return {};
  }
  void tableRows(const std::string& table, std::vector<std::vector<double>>& rows) const override {
    rows.clear();
    if (table == kVortices) {
      const sim::VortexState& s = run_.state();
      for (int k = 0; k < s.size(); ++k) rows.push_back({run_.time(), double(k + 1), s.x()[k], s.y()[k], s.kappa()[k]});
    } else if (table == kEjections) {
      for (const sim::EjectionRecord& e : run_.ejections()) rows.push_back({e.t, e.gamma, e.alpha});
    }
  }

 private:
  std::string path_;
  sim::VortexRun run_;
  std::vector<std::string> columns_ = vortexColumns();
};

}  // namespace

std::unique_ptr<RunSampler> makeVortexSampler(const scene::SceneSpec& spec) {
  return std::make_unique<VortexSampler>(spec);
}

}  // namespace ambient::study
