// The sleigh's sampler (the rows of `ambient simulate` and figure time series) and its metric.
#include <cmath>

#include "study/errors.h"
#include "systems/sleigh/sleigh_parts.h"

namespace ambient::sleigh {
namespace {

class SleighSampler : public study::RunSampler {
 public:
  explicit SleighSampler(const scene::SceneSpec& spec) : path_(spec.path), run_(spec.modelAs<SleighSpec>()) {}
  const std::vector<std::string>& columns() const override { return columns_; }
  void sample(double t, std::vector<double>& row) override {
    if (!run_.advanceTo(t)) throw study::SimulationError("simulation of " + path_ + " failed: " + run_.failure());
    const SleighState& y = run_.state();
    row = {t, y[0], y[1], y[2], y[3], y[4], run_.energy()};
  }

 private:
  std::string path_;
  SleighRun run_;
  std::vector<std::string> columns_ = {"t", "x", "y", "theta", "v", "omega", "energy"};
};

}  // namespace

std::unique_ptr<study::RunSampler> makeSleighSampler(const scene::SceneSpec& spec) {
  return std::make_unique<SleighSampler>(spec);
}

std::vector<double> sleighMeanForwardSpeed(const scene::SceneSpec& spec) {
  // the trapezoid mean of v on 1 ms steps (the integrator's own)
  SleighRun run(spec.modelAs<SleighSpec>());
  const double T = spec.simulate.t_end;  // s
  const long n = static_cast<long>(std::ceil(T / 1e-3));
  double sum = 0, last = run.state()[3];
  for (long k = 1; k <= n; ++k) {
    const double t = k == n ? T : T * double(k) / double(n);
    const double dt = t - run.time();
    if (!run.advanceTo(t)) throw study::SimulationError(spec.path + ": " + run.failure());
    sum += 0.5 * (last + run.state()[3]) * dt;
    last = run.state()[3];
  }
  return {sum / T, T};
}

}  // namespace ambient::sleigh
