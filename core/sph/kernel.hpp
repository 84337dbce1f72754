#pragma once
// Smoothing kernels in 2D, compact support radius 2h. Each returns W and F = (dW/dr)/r, so
// the kernel gradient is F * (x_a - x_b) with no division by r (self pairs give zero).
// Branch-free on purpose: the fused pass evaluates them on all cell candidates under `omp simd`,
// and pairs beyond the support come out exactly zero.
#include <algorithm>
#include <numbers>

#include "core/sph/solver_options.hpp"

namespace sphcut::sph {

/// Wendland C2: W = 7/(4 pi h^2) (1 - q/2)^4 (2q + 1), q = r/h in [0, 2]. Real: the type of the
/// pair arithmetic (double, or float for SolverOptions::pair_precision = kFloat); the constants
/// are formed in double and rounded once.
template <class Real>
struct WendlandC2KernelT {
  Real w_norm;  ///< 7/(4 pi h^2)
  Real f_norm;  ///< -35/(4 pi h^4): F = f_norm (1 - q/2)^3
  Real inv_h;
  explicit WendlandC2KernelT(double h_m)
      : w_norm(Real(7.0 / (4.0 * std::numbers::pi * h_m * h_m))),
        f_norm(Real(-35.0 / (4.0 * std::numbers::pi * h_m * h_m * h_m * h_m))),
        inv_h(Real(1.0 / h_m)) {}
  /// W(r) and F(r) = W'(r)/r for the distance r (m).
  inline void eval(Real r, Real& w, Real& f) const {
    const Real q = r * inv_h;
    const Real t = std::max(Real(0), Real(1) - Real(0.5) * q);
    const Real t3 = t * t * t;
    w = w_norm * t3 * t * (Real(2) * q + Real(1));
    f = f_norm * t3;
  }
};

/// Cubic B-spline (M4): sigma = 10/(7 pi h^2); 1 - 1.5q^2 + 0.75q^3 (q<1), 0.25 (2-q)^3 (1<=q<2).
template <class Real>
struct CubicSplineKernelT {
  Real w_norm;  ///< 10/(7 pi h^2)
  Real f_norm;  ///< 10/(7 pi h^4)
  Real inv_h;
  explicit CubicSplineKernelT(double h_m)
      : w_norm(Real(10.0 / (7.0 * std::numbers::pi * h_m * h_m))),
        f_norm(Real(10.0 / (7.0 * std::numbers::pi * h_m * h_m * h_m * h_m))),
        inv_h(Real(1.0 / h_m)) {}
  inline void eval(Real r, Real& w, Real& f) const {
    const Real q = r * inv_h;
    const Real t = std::max(Real(0), Real(2) - q);  // outer piece, zero beyond the support
    const Real inner = q < Real(1) ? Real(1) : Real(0);
    const Real w_in = Real(1) - Real(1.5) * q * q + Real(0.75) * q * q * q;
    const Real w_out = Real(0.25) * t * t * t;
    w = w_norm * (inner * w_in + (Real(1) - inner) * w_out);
    // F = f'(q) / (h^4 q): inner -3 + 2.25 q; outer -0.75 (2-q)^2 / q (q >= 1 there, no 1/0)
    const Real f_in = Real(-3) + Real(2.25) * q;
    const Real f_out = Real(-0.75) * t * t / std::max(q, Real(1));
    f = f_norm * (inner * f_in + (Real(1) - inner) * f_out);
  }
};

using WendlandC2Kernel = WendlandC2KernelT<double>;
using CubicSplineKernel = CubicSplineKernelT<double>;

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
