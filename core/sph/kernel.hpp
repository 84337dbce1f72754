#pragma once
// Smoothing kernels in 2D, compact support radius 2h. Each returns W and F = (dW/dr)/r, so
// the kernel gradient is F * (x_a - x_b) with no division by r (self pairs give zero).
// Branch-free on purpose: the fused pass evaluates them on all cell candidates under `omp simd`,
// and pairs beyond the support come out exactly zero.
#include <algorithm>
#include <numbers>

#include "core/sph/solver_options.hpp"

namespace sphcut::sph {

/// Wendland C2: W = 7/(4 pi h^2) (1 - q/2)^4 (2q + 1), q = r/h in [0, 2].
struct WendlandC2Kernel {
  double w_norm;  ///< 7/(4 pi h^2)
  double f_norm;  ///< -35/(4 pi h^4): F = f_norm (1 - q/2)^3
  double inv_h;
  explicit WendlandC2Kernel(double h_m)
      : w_norm(7.0 / (4.0 * std::numbers::pi * h_m * h_m)),
        f_norm(-35.0 / (4.0 * std::numbers::pi * h_m * h_m * h_m * h_m)),
        inv_h(1.0 / h_m) {}
  /// W(r) and F(r) = W'(r)/r for the distance r (m).
  inline void eval(double r, double& w, double& f) const {
    const double q = r * inv_h;
    const double t = std::max(0.0, 1.0 - 0.5 * q);
    const double t3 = t * t * t;
    w = w_norm * t3 * t * (2.0 * q + 1.0);
    f = f_norm * t3;
  }
};

/// Cubic B-spline (M4): sigma = 10/(7 pi h^2); 1 - 1.5q^2 + 0.75q^3 (q<1), 0.25 (2-q)^3 (1<=q<2).
struct CubicSplineKernel {
  double w_norm;  ///< 10/(7 pi h^2)
  double f_norm;  ///< 10/(7 pi h^4)
  double inv_h;
  explicit CubicSplineKernel(double h_m)
      : w_norm(10.0 / (7.0 * std::numbers::pi * h_m * h_m)),
        f_norm(10.0 / (7.0 * std::numbers::pi * h_m * h_m * h_m * h_m)),
        inv_h(1.0 / h_m) {}
  inline void eval(double r, double& w, double& f) const {
    const double q = r * inv_h;
    const double t = std::max(0.0, 2.0 - q);  // outer piece, zero beyond the support
    const double inner = q < 1.0 ? 1.0 : 0.0;
    const double w_in = 1.0 - 1.5 * q * q + 0.75 * q * q * q;
    const double w_out = 0.25 * t * t * t;
    w = w_norm * (inner * w_in + (1.0 - inner) * w_out);
    // F = f'(q) / (h^4 q): inner -3 + 2.25 q; outer -0.75 (2-q)^2 / q (q >= 1 there, no 1/0)
    const double f_in = -3.0 + 2.25 * q;
    const double f_out = -0.75 * t * t / std::max(q, 1.0);
    f = f_norm * (inner * f_in + (1.0 - inner) * f_out);
  }
};

/// Kernel value W(r) for a kind (not for hot loops).
inline double kernel_value(KernelKind kind, double h_m, double r_m) {
  double w = 0, f = 0;
  if (kind == KernelKind::kWendlandC2)
    WendlandC2Kernel(h_m).eval(r_m, w, f);
  else
    CubicSplineKernel(h_m).eval(r_m, w, f);
  return w;
}

}  // namespace sphcut::sph
