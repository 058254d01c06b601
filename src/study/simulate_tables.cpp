// `ambient simulate --csv`: the sampler's rows every `every` seconds, plus the vortex tables.
#include <cmath>
#include <optional>

#include "study/csv_writer.h"
#include "study/errors.h"
#include "study/run_sampler.h"
#include "study/simulate_tables.h"

namespace ambient::study {

void writeTables(const scene::SceneSpec& spec, double every, const std::string& path,
                 const std::string& vortices_path, const std::string& ejections_path) {
  const auto sampler = makeSampler(spec);
  const sim::VortexRun* vortex = vortexRunOf(*sampler);
  if (!vortex && (!vortices_path.empty() || !ejections_path.empty()))
    throw UsageError("--vortices-csv and --ejections-csv are for vortex scenes");
  CsvWriter out(path, sampler->columns());
  std::optional<CsvWriter> vort, ej;
  if (!vortices_path.empty()) vort.emplace(vortices_path, std::vector<std::string>{"t", "k", "x", "y", "kappa"});
  if (!ejections_path.empty()) ej.emplace(ejections_path, std::vector<std::string>{"t", "gamma", "alpha"});

  // one row per multiple of `every`, t_end included when it is one
  const long rows = static_cast<long>(std::floor(spec.simulate.t_end / every + 1e-9));
  std::vector<double> row;
  for (long r = 0; r <= rows; ++r) {
    const double t = r * every;
    sampler->sample(t, row);
    out.row(row);
    if (vort) {
      const sim::VortexState& s = vortex->state();
      for (int k = 0; k < s.size(); ++k) vort->row({t, double(k + 1), s.x()[k], s.y()[k], s.kappa()[k]});
    }
  }
  // the commanded (t, Γ, α) of every ejection so far
  if (ej) {
    for (const sim::EjectionRecord& e : vortex->ejections()) ej->row({e.t, e.gamma, e.alpha});
    ej->commit();
  }
  if (vort) vort->commit();
  out.commit();
}

}  // namespace ambient::study
