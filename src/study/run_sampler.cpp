// Run samplers and runs of the beanie and vortex systems.
#include "study/run_sampler.h"

#include <cmath>

#include "study/builtin_systems.h"
#include "study/builtin_traits.h"
#include "study/errors.h"

namespace ambient::study {
namespace {

class BeanieSampler : public RunSampler {
 public:
  explicit BeanieSampler(const scene::SceneSpec& spec)
      : path_(spec.path), run_(spec.beanie(), spec.simulate.integrator()), n_(int(spec.beanie().beanies.size())),
        columns_(beanieColumns(n_)) {}
  const std::vector<std::string>& columns() const override { return columns_; }
  int agents() const override { return n_; }

  void sample(double t, std::vector<double>& row) override {
    // exact sample times by dense output, never "the nearest step"
    if (!run_.advanceTo(t))
      throw SimulationError("simulation of " + path_ + " failed: " + run_.status().message);
    beanieRow(BeanieSystem::sample(run_), row);
  }

 private:
  std::string path_;
  sim::BeanieRun run_;
  int n_;
  std::vector<std::string> columns_;
};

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

int RunSampler::column(const std::string& name) const {
  const auto& c = columns();
  for (size_t i = 0; i < c.size(); ++i)
    if (c[i] == name) return static_cast<int>(i);
  std::string known;
  for (const auto& k : c) known += " " + k;
  throw UsageError("no column '" + name + "' in this run; columns:" + known);
}

std::vector<std::string> RunSampler::tableColumns(const std::string&) const { return {}; }
void RunSampler::tableRows(const std::string&, std::vector<std::vector<double>>&) const {}

std::unique_ptr<RunSampler> makeBeanieSampler(const scene::SceneSpec& spec) {
  return std::make_unique<BeanieSampler>(spec);
}
std::unique_ptr<RunSampler> makeVortexSampler(const scene::SceneSpec& spec) {
  return std::make_unique<VortexSampler>(spec);
}
std::unique_ptr<RunSampler> makeSampler(const scene::SceneSpec& spec) { return systemOf(spec).sampler(spec); }

// the built-in systems' runs behind the system interface
template <class Run>
class RunOf : public SystemRun {
 public:
  template <class Spec>
  RunOf(const Spec& s, const sim::IntegratorOptions& o) : run_(s, o) {}
  bool advanceTo(double t) override { return run_.advanceTo(t); }
  std::string failure() const override { return run_.status().message; }
  long rhsEvaluations() const override { return run_.rhsEvaluations(); }

 private:
  Run run_;
};

std::unique_ptr<SystemRun> makeBeanieRun(const scene::SceneSpec& spec) {
  return std::make_unique<RunOf<sim::BeanieRun>>(spec.beanie(), spec.simulate.integrator());
}
std::unique_ptr<SystemRun> makeVortexRun(const scene::SceneSpec& spec) {
  return std::make_unique<RunOf<sim::VortexRun>>(spec.vortex(), spec.simulate.integrator());
}

std::vector<double> sampleTimes(double t0, double t1, long n) {
  std::vector<double> t;
  for (long k = 0; k <= n; ++k) t.push_back(k == n ? t1 : t0 + (t1 - t0) * double(k) / double(n));
  return t;
}

}  // namespace ambient::study
