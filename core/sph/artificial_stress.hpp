#pragma once
// Gray-Monaghan artificial stress (Gray, Monaghan & Swift 2001) against the tensile instability:
// in principal axes, a tensile stress component sigma' > 0 gets R' = -eps sigma'/rho^2; the pair
// term is f^n (R_a + R_b) with f = W(r)/W(dx) added to the momentum equation.
#include <algorithm>
#include <cmath>

namespace sphcut::sph {

/// Per-particle artificial stress tensor (symmetric 2x2), Pa m^6/kg^2 like sigma/rho^2.
inline void artificial_stress(double sig_xx, double sig_yy, double sig_xy, double rho, double eps, double& rxx,
                              double& ryy, double& rxy) {
  const double mean = 0.5 * (sig_xx + sig_yy);
  const double half_diff = 0.5 * (sig_xx - sig_yy);
  const double radius = std::sqrt(half_diff * half_diff + sig_xy * sig_xy);
  const double s1 = mean + radius, s2 = mean - radius;  // principal stresses
  // axis of s1 at angle theta: cos 2theta = half_diff / radius, sin 2theta = sig_xy / radius (no trig)
  const double cos2 = radius > 0 ? half_diff / radius : 1.0;
  const double sin2 = radius > 0 ? sig_xy / radius : 0.0;
  const double cc = 0.5 * (1.0 + cos2), ss = 0.5 * (1.0 - cos2), sc = 0.5 * sin2;
  const double inv_rho2 = 1.0 / (rho * rho);
  const double r1 = s1 > 0 ? -eps * s1 * inv_rho2 : 0.0;
  const double r2 = s2 > 0 ? -eps * s2 * inv_rho2 : 0.0;
  rxx = r1 * cc + r2 * ss;
  ryy = r1 * ss + r2 * cc;
  rxy = (r1 - r2) * sc;
}

/// f^n with f = W/W(dx), n in [1, 15]: by squaring, with selects and no loop, so that the pair
/// pass still vectorises when n is only known at run time.
/// Real: double, or float in the float pair sums.
template <class Real>
inline Real artificial_stress_factor(Real w_over_wdx, int n) {
  const Real f = w_over_wdx, f2 = f * f, f4 = f2 * f2, one = 1;
  return (n & 1 ? f : one) * (n & 2 ? f2 : one) * (n & 4 ? f4 : one) * (n & 8 ? f4 * f4 : one);
}

/// ArtificialStressForm::kClosingPairs: f^n less its value at the initial spacing, for pairs closer
/// than it only. Gone is the smooth part of f^n (R_a + R_b), which on any tension acts like a stress
/// ~eps softer at the nearest neighbours; kept is the push-apart slope n f'(dx) of a closing pair.
template <class Real>
inline Real artificial_stress_closing_factor(Real w_over_wdx, int n) {
  return std::max(Real(0), artificial_stress_factor(w_over_wdx, n) - Real(1));
}

}  // namespace sphcut::sph
