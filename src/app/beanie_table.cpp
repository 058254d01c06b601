// The beanie run as a table: positions, headings, momenta and invariants per sample.
#include <cmath>

#include "app/csv_writer.h"
#include "app/errors.h"
#include "app/simulate_tables.h"
#include "sim/beanie_system.h"

namespace ambient::app {

void writeBeanieTable(const scene::SceneSpec& spec, double every, const std::string& path) {
  const int n = static_cast<int>(spec.beanie.beanies.size());
  std::vector<std::string> header = {"t", "xp", "yp"};
  for (int i = 1; i <= n; ++i)
    for (const char* c : {"x", "y", "theta", "phi", "xi", "J_LT", "J_RW"})
      header.push_back(c + std::to_string(i));
  for (const char* c : {"J_X", "J_Y", "energy", "constraint_residual"}) header.push_back(c);

  CsvWriter out(path, header);
  sim::BeanieRun run(spec.beanie, spec.simulate.integrator());
  const long rows = static_cast<long>(std::floor(spec.simulate.t_end / every + 1e-9)) + 1;
  std::vector<double> row;
  for (long k = 0; k < rows; ++k) {
    // exact sample times k·every (dense output), never "the nearest step"
    const double t = std::min(k * every, spec.simulate.t_end);
    if (!run.advanceTo(t))
      throw SimulationError("simulation of " + spec.path + " failed: " + run.status().message);
    const sim::BeanieSystem& sys = run.system();
    const Eigen::VectorXd& y = run.state();
    const sim::BeanieDiagnostics d = sys.diagnostics(t, y);
    const Eigen::Vector2d p = sys.platformPosition(y);
    row = {t, p.x(), p.y()};
    for (int i = 0; i < n; ++i) {
      const sim::BeaniePose b = sys.beanie(y, i);
      const double xi = b.xd * std::cos(b.theta) + b.yd * std::sin(b.theta);
      for (double v : {b.x, b.y, b.theta, b.phi, xi, d.J_LT[i], d.J_RW[i]}) row.push_back(v);
    }
    for (double v : {d.J_X, d.J_Y, d.energy, d.constraint_residual}) row.push_back(v);
    out.row(row);
  }
  out.commit();
}

}  // namespace ambient::app
