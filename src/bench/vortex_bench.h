#pragma once
// Benchmarks of the cylinder + vortices model (wall-clock; printed by `ambient bench`).
namespace ambient::sim {

struct VortexBenchResult {
  int n = 0;                  // vortices
  int repeats = 0;            // velocity evaluations timed
  double ns_per_pair = 0;     // wall ns per evaluation / N² (target ≤ 2)
  double seconds = 0;         // total wall time of the timed evaluations
};

// Times `repeats` evaluations of the N-vortex velocity field (with images, moving body) on a
// deterministic ring of vortices around the cylinder. One thread.
VortexBenchResult benchmarkVortexVelocity(int n, int repeats);

// Wall seconds of the 50-ejection PD run of thesis §5.3 (K_p = 0.25, K_d = 1.15, Δt = 1, set-point
// (1, 1), from rest at the origin, m = π) to t = 51 at rtol 1e-8 (target < 1 s). Returns a
// negative value if the run fails.
double benchmarkPdRun();

}  // namespace ambient::sim
