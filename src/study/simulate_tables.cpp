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
  const std::vector<std::string> vortex_cols = sampler->tableColumns(kVortices);
  const std::vector<std::string> ejection_cols = sampler->tableColumns(kEjections);
  if ((vortex_cols.empty() && !vortices_path.empty()) || (ejection_cols.empty() && !ejections_path.empty()))
    throw UsageError("--vortices-csv and --ejections-csv are for vortex scenes");
  CsvWriter out(path, sampler->columns());
  std::optional<CsvWriter> vort, ej;
  if (!vortices_path.empty()) vort.emplace(vortices_path, vortex_cols);
  if (!ejections_path.empty()) ej.emplace(ejections_path, ejection_cols);
  std::vector<std::vector<double>> table_rows;

  // one row per multiple of `every`, t_end included when it is one
  const long rows = static_cast<long>(std::floor(spec.simulate.t_end / every + 1e-9));
  std::vector<double> row;
  for (long r = 0; r <= rows; ++r) {
    const double t = r * every;
    sampler->sample(t, row);
    out.row(row);
    if (vort) {
      sampler->tableRows(kVortices, table_rows);
      for (const auto& v : table_rows) vort->row(v);
    }
  }
  // the commanded (t, Γ, α) of every ejection so far
  if (ej) {
    sampler->tableRows(kEjections, table_rows);
    for (const auto& e : table_rows) ej->row(e);
    ej->commit();
  }
  if (vort) vort->commit();
  out.commit();
}

}  // namespace ambient::study
