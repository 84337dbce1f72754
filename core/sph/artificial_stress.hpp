#pragma once
// Gray-Monaghan artificial stress (Gray, Monaghan & Swift 2001) against the tensile instability:
// in principal axes, a tensile stress component sigma' > 0 gets R' = -eps sigma'/rho^2; the pair
// term is f^n (R_a + R_b) with f = W(r)/W(dx) added to the momentum equation.
#include <cmath>

namespace sphcut::sph {

/// Per-particle artificial stress tensor (symmetric 2x2), Pa m^6/kg^2 like sigma/rho^2.
inline void artificial_stress(double sig_xx, double sig_yy, double sig_xy, double rho, double eps, double& rxx,
                              double& ryy, double& rxy) {
  const double mean = 0.5 * (sig_xx + sig_yy);
  const double half_diff = 0.5 * (sig_xx - sig_yy);
  const double radius = std::sqrt(half_diff * half_diff + sig_xy * sig_xy);
  const double s1 = mean + radius, s2 = mean - radius;  // principal stresses
  const double theta = 0.5 * std::atan2(2.0 * sig_xy, sig_xx - sig_yy);  // axis of s1
  const double c = std::cos(theta), s = std::sin(theta);
  const double inv_rho2 = 1.0 / (rho * rho);
  const double r1 = s1 > 0 ? -eps * s1 * inv_rho2 : 0.0;
  const double r2 = s2 > 0 ? -eps * s2 * inv_rho2 : 0.0;
  rxx = r1 * c * c + r2 * s * s;
  ryy = r1 * s * s + r2 * c * c;
  rxy = (r1 - r2) * s * c;
}

/// f^n with f = W/W(dx), n a small positive integer.
inline double artificial_stress_factor(double w_over_wdx, int n) {
  double out = 1.0;
  for (int k = 0; k < n; ++k) out *= w_over_wdx;
  return out;
}

}  // namespace sphcut::sph
