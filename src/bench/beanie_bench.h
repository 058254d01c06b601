#pragma once
// The frequency-sweep benchmark behind `ambient bench sweep`.
#include <vector>

namespace ambient::sim {

struct SweepBenchmark {
  double wall_seconds = 0;      // wall time of the whole sweep, s
  long rhs_evaluations = 0;     // summed over all points
  int points = 0;               // grid points (71)
  int failed = 0;               // points whose run failed (0 expected)
  std::vector<double> omega;    // the grid, rad/s
  std::vector<double> xi_mean;  // ξ̄(T = 400) per point, m/s
};

// Servo drive, unity beanie (m = B = C = a = k = A = 1, M = 1) from rest, ω on
// linspace(0.1, 2.0, 71), ξ̄ over the last 3 periods before T = 400, rtol 1e-10 / atol 1e-12,
// on `jobs` threads (0 = all cores).
SweepBenchmark benchmarkFrequencySweep(int jobs);

}  // namespace ambient::sim
