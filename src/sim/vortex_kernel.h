#pragma once
// The O(N²) hot loop of the cylinder + point vortex model, on plain SoA arrays so the run's
// right-hand side can call it on the integrator's state vector without copying.
#include <complex>

namespace ambient::sim {

// Image positions R²/conj(z_k) relative to the centre (ix, iy), and
// P_v = −i Σ κ_k (ζ_k − R²/conj(z_k)) with the inertial ζ_k. O(N). Returns the 0-based index of
// the first vortex with |z_k| <= R (not a finite flow), or −1.
int vortexImages(int n, const double* x, const double* y, const double* kappa, double cx,
                 double cy, double R, double* ix, double* iy, std::complex<double>* pv);

// Inertial velocity of every vortex (vortex.md, "Vortex velocity"):
//   conj(ζ̇_k) = U R²/z_k² − Σ_{j≠k} iκ_j/(2π(z_k − z_j)) + Σ_j iκ_j/(2π(z_k − R²/conj(z_j)))
//               − (i/2π)(Σ_j κ_j)/z_k
// x, y world positions; (cx, cy) the body centre; ix, iy from vortexImages; kappa_sum = Σ κ_j.
// Writes vx[0..n), vy[0..n). No allocation; the pair loop is explicitly vectorised.
void vortexVelocityKernel(int n, const double* x, const double* y, const double* kappa,
                          double kappa_sum, double cx, double cy, double R,
                          std::complex<double> U, const double* ix, const double* iy, double* vx,
                          double* vy);

}  // namespace ambient::sim
