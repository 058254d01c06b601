// Vortex benchmarks: the O(N²) velocity kernel and the thesis' PD run.
#include "bench/vortex_bench.h"

#include <chrono>
#include <cmath>
#include <numbers>
#include <vector>

#include "sim/vortex_system.h"

namespace ambient::sim {
namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

}  // namespace

VortexBenchResult benchmarkVortexVelocity(int n, int repeats) {
  // vortices of alternating sign on a spiral outside the body, which moves
  std::vector<PointVortex> vs(n);
  for (int k = 0; k < n; ++k) {
    const double r = 1.2 + 3.0 * k / std::max(n, 1), a = 2.399963 * k;
    vs[k] = {r * std::cos(a), r * std::sin(a), (k % 2 ? -1.0 : 1.0) * (0.5 + 0.001 * k)};
  }
  CylinderParams body;
  body.u = 0.3;
  body.v = -0.1;
  const VortexState s = VortexState::fromParams(body, vs);
  std::vector<double> vx(n), vy(n);
  // one warm-up, then the timed loop; the checksum keeps the work observable
  s.vortexVelocities(vx.data(), vy.data());
  double sink = 0;
  const Clock::time_point t0 = Clock::now();
  for (int r = 0; r < repeats; ++r) {
    s.vortexVelocities(vx.data(), vy.data());
    sink += vx[r % n];
  }
  VortexBenchResult res;
  res.n = n;
  res.repeats = repeats;
  res.seconds = secondsSince(t0);
  res.ns_per_pair = 1e9 * res.seconds / (static_cast<double>(repeats) * n * n);
  if (!std::isfinite(sink)) res.ns_per_pair = -1;
  return res;
}

double benchmarkPdRun() {
  VortexSystemSpec spec;
  spec.body.m = std::numbers::pi;
  spec.ejection.controller = EjectionController::Pd;
  spec.ejection.count = 50;
  IntegratorOptions opt;
  opt.rtol = 1e-8;
  opt.atol = 1e-10;
  const Clock::time_point t0 = Clock::now();
  VortexRun run(spec, opt);
  const bool ok = run.advanceTo(51.0);
  const double s = secondsSince(t0);
  return ok ? s : -s;
}

}  // namespace ambient::sim
