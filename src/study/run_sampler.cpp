// What every run sampler shares: columns by name, no tables; the scene's system makes its own.
#include "study/run_sampler.h"

#include <cmath>

#include "study/system.h"
#include "study/errors.h"

namespace ambient::study {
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

std::unique_ptr<RunSampler> makeSampler(const scene::SceneSpec& spec) { return systemOf(spec).sampler(spec); }

std::vector<double> sampleTimes(double t0, double t1, long n) {
  std::vector<double> t;
  for (long k = 0; k <= n; ++k) t.push_back(k == n ? t1 : t0 + (t1 - t0) * double(k) / double(n));
  return t;
}

}  // namespace ambient::study
