// The reference frequency sweep (thesis Figs 3.5/3.6), timed.
#include "bench/beanie_bench.h"

#include <chrono>

#include "sim/beanie_metrics.h"

namespace ambient::sim {

SweepBenchmark benchmarkFrequencySweep(int jobs) {
  // the unity servo system and the ω grid
  BeanieSystemSpec spec;
  spec.platform.drive = PlatformDrive::Servo;
  spec.beanies.resize(1);
  spec.starts.resize(1);
  SweepBenchmark b;
  b.points = 71;
  for (int i = 0; i < b.points; ++i) b.omega.push_back(0.1 + 1.9 * i / (b.points - 1));

  // the timed sweep
  const auto start = std::chrono::steady_clock::now();
  const std::vector<ForwardSpeedResult> r = forwardSpeedSweep(
      spec, IntegratorOptions{1e-10, 1e-12}, b.omega, 400.0, 3, SpeedFrame::Platform, 0, jobs);
  b.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  for (const ForwardSpeedResult& p : r) {
    b.rhs_evaluations += p.rhs_evaluations;
    b.failed += p.ok ? 0 : 1;
    b.xi_mean.push_back(p.xi_mean);
  }
  return b;
}

}  // namespace ambient::sim
