// The beanie sampler: its columns and rows (one definition, used by `ambient simulate`, the
// figures' time series and the viewer's diagnostics alike).
#include <cmath>
#include <memory>

#include "study/errors.h"
#include "study/run_sampler.h"
#include "systems/beanie/beanie_parts.h"
#include "systems/beanie/beanie_traits.h"

namespace ambient::study {

std::vector<std::string> beanieColumns(int n) {
  std::vector<std::string> c = {"t", "xp", "yp"};
  for (int i = 1; i <= n; ++i)
    for (const char* name : {"x", "y", "theta", "phi", "xi", "J_LT", "J_RW"}) c.push_back(name + std::to_string(i));
  for (const char* name : {"J_X", "J_Y", "energy", "constraint_residual"}) c.push_back(name);
  // world positions last, so that the platform-frame columns keep their places
  for (int i = 1; i <= n; ++i)
    for (const char* name : {"xw", "yw"}) c.push_back(name + std::to_string(i));
  return c;
}

void beanieRow(const viz::BeanieSample& s, std::vector<double>& row) {
  const Eigen::Vector2d& p = s.platform;
  row = {s.t, p.x(), p.y()};
  for (size_t i = 0; i < s.beanies.size(); ++i) {
    const sim::BeaniePose& b = s.beanies[i];
    const double xi = b.xd * std::cos(b.theta) + b.yd * std::sin(b.theta);  // forward speed, m/s
    for (double v : {b.x, b.y, b.theta, b.phi, xi, s.diag.J_LT[i], s.diag.J_RW[i]}) row.push_back(v);
  }
  for (double v : {s.diag.J_X, s.diag.J_Y, s.diag.energy, s.diag.constraint_residual}) row.push_back(v);
  // world frame: the platform translates without turning, so world = platform + relative
  for (const sim::BeaniePose& b : s.beanies) {
    row.push_back(p.x() + b.x);
    row.push_back(p.y() + b.y);
  }
}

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
    beanieRow(BeanieTraits::sample(run_), row);
  }

 private:
  std::string path_;
  sim::BeanieRun run_;
  int n_;
  std::vector<std::string> columns_;
};

}  // namespace

std::unique_ptr<RunSampler> makeBeanieSampler(const scene::SceneSpec& spec) {
  return std::make_unique<BeanieSampler>(spec);
}

}  // namespace ambient::study
