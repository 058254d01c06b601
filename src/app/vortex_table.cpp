// The vortex run as tables: body and invariants per sample, vortices per sample, ejections.
#include <cmath>
#include <optional>

#include "app/csv_writer.h"
#include "app/errors.h"
#include "app/simulate_tables.h"
#include "sim/vortex_system.h"

namespace ambient::app {

void writeVortexTables(const scene::SceneSpec& spec, double every, const std::string& path,
                       const std::string& vortices_path, const std::string& ejections_path) {
  CsvWriter out(path, {"t", "xc", "yc", "u", "v", "n_vortices", "energy", "Lx", "Ly", "min_gap"});
  std::optional<CsvWriter> vort, ej;
  if (!vortices_path.empty()) vort.emplace(vortices_path, std::vector<std::string>{"t", "k", "x", "y", "kappa"});
  if (!ejections_path.empty()) ej.emplace(ejections_path, std::vector<std::string>{"t", "gamma", "alpha"});

  sim::VortexRun run(spec.vortex, spec.simulate.integrator());
  const long rows = static_cast<long>(std::floor(spec.simulate.t_end / every + 1e-9)) + 1;
  for (long r = 0; r < rows; ++r) {
    const double t = std::min(r * every, spec.simulate.t_end);
    if (!run.advanceTo(t))
      throw SimulationError("simulation of " + spec.path + " failed: " + run.status().message);
    const sim::VortexState& s = run.state();
    const sim::VortexDiagnostics d = s.diagnostics();
    out.row({t, s.centre().real(), s.centre().imag(), d.u, d.v, double(d.n_vortices), d.energy,
             d.Lx, d.Ly, d.min_gap});
    if (vort)
      for (int k = 0; k < s.size(); ++k) vort->row({t, double(k + 1), s.x()[k], s.y()[k], s.kappa()[k]});
  }
  // ejections up to t_end, commanded values
  if (ej) {
    for (const sim::EjectionRecord& e : run.ejections()) ej->row({e.t, e.gamma, e.alpha});
    ej->commit();
  }
  if (vort) vort->commit();
  out.commit();
}

}  // namespace ambient::app
