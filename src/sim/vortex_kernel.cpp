// Vortex velocities with images: GCC/Clang vector extensions (4 doubles), so -O2 emits packed
// SIMD without -ffast-math (the reduction order is ours, fixed and deterministic).
#include "sim/vortex_kernel.h"

#include <cstring>
#include <numbers>

namespace ambient::sim {
namespace {

using V4 = double __attribute__((vector_size(32)));
constexpr int kW = 4;
// a self pair (j = k) has dx = dy = 0: flooring r² keeps 0·(1/r²) finite, so it adds exactly 0
constexpr double kTiny = 1e-150;
constexpr double kInv2Pi = 0.5 / std::numbers::pi;

}  // namespace

int vortexImages(int n, const double* x, const double* y, const double* kappa, double cx,
                 double cy, double R, double* ix, double* iy, std::complex<double>* pv) {
  // images R² z/|z|² and the impulse sum; a vortex on or inside the wall is reported, not fixed
  const double r2 = R * R;
  double px = 0, py = 0;
  int bad = -1;
  for (int k = 0; k < n; ++k) {
    const double rx = x[k] - cx, ry = y[k] - cy;
    const double q = rx * rx + ry * ry;
    if (!(q > r2) && bad < 0) bad = k;
    const double s = r2 / q;
    ix[k] = s * rx;
    iy[k] = s * ry;
    // −i κ (a + i b) = κ (b − i a), with a + i b = ζ_k − R²/conj(z_k) (inertial ζ_k, image
    // relative to the centre: docs/model/vortex.md's form, right also when Σκ ≠ 0)
    px += kappa[k] * (y[k] - iy[k]);
    py -= kappa[k] * (x[k] - ix[k]);
  }
  *pv = {px, py};
  return bad;
}

// an AVX2 + FMA clone picked at load time where the CPU has it (~7x faster than the SSE2
// baseline the default -march allows); same arithmetic, FMA only changes the last bits
#if defined(__x86_64__) && defined(__GNUC__)
__attribute__((target_clones("arch=x86-64-v3", "default")))
#endif
void vortexVelocityKernel(int n, const double* x, const double* y, const double* kappa,
                          double kappa_sum, double cx, double cy, double R,
                          std::complex<double> U, const double* ix, const double* iy, double* vx,
                          double* vy) {
  const int nv = n - n % kW;
  const V4 tiny = {kTiny, kTiny, kTiny, kTiny};
  const std::complex<double> UR2 = U * (R * R);
  for (int k = 0; k < n; ++k) {
    const double xk = x[k], yk = y[k], rxk = xk - cx, ryk = yk - cy;
    // sources in blocks of four: a vortex (dx, dy) and its image (ex, ey) with −κ_j; one
    // division per pair, 1/(rd·ri) shared between the two
    V4 su = {0, 0, 0, 0}, sv = {0, 0, 0, 0};
    for (int j = 0; j < nv; j += kW) {
      V4 xj, yj, kj, ixj, iyj;
      std::memcpy(&xj, x + j, sizeof xj);
      std::memcpy(&yj, y + j, sizeof yj);
      std::memcpy(&kj, kappa + j, sizeof kj);
      std::memcpy(&ixj, ix + j, sizeof ixj);
      std::memcpy(&iyj, iy + j, sizeof iyj);
      const V4 dx = xk - xj, dy = yk - yj;
      V4 rd = dx * dx + dy * dy;
      rd = rd > tiny ? rd : tiny;
      const V4 ex = rxk - ixj, ey = ryk - iyj;
      const V4 ri = ex * ex + ey * ey;
      const V4 q = kj / (rd * ri);
      const V4 ad = q * ri, ai = q * rd;
      su += ey * ai - dy * ad;
      sv += dx * ad - ex * ai;
    }
    double u = (su[0] + su[1]) + (su[2] + su[3]);
    double v = (sv[0] + sv[1]) + (sv[2] + sv[3]);
    // the remaining sources one by one, same arithmetic
    for (int j = nv; j < n; ++j) {
      const double dx = xk - x[j], dy = yk - y[j];
      double rd = dx * dx + dy * dy;
      rd = rd > kTiny ? rd : kTiny;
      const double ex = rxk - ix[j], ey = ryk - iy[j];
      const double ri = ex * ex + ey * ey;
      const double q = kappa[j] / (rd * ri);
      u += ey * (q * rd) - dy * (q * ri);
      v += dx * (q * ri) - ex * (q * rd);
    }
    // the centre vortex Σκ and the moving body's dipole conj(U R²/z_k²)
    const double r2 = rxk * rxk + ryk * ryk;
    const double c = kappa_sum / r2;
    const std::complex<double> zk{rxk, ryk};
    const std::complex<double> dip = UR2 / (zk * zk);
    vx[k] = kInv2Pi * (u - c * ryk) + dip.real();
    vy[k] = kInv2Pi * (v + c * rxk) - dip.imag();
  }
}

}  // namespace ambient::sim
