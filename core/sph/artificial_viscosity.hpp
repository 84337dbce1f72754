#pragma once
// Monaghan artificial viscosity: Pi_ab = (-alpha c mu + beta mu^2) / rho_bar for approaching
// pairs, mu = h v_ab.x_ab / (r^2 + 0.01 h^2). Branch-free (min) so it vectorises.
#include <algorithm>

namespace sphcut::sph {

/// Pi_ab (m^5/(kg s^2), like p/rho^2) for v_ab.x_ab = vdotx, inv_r2e = 1/(r^2 + 0.01 h^2) and
/// inv_rho_bar = 1/mean density (the caller shares these reciprocals with other terms).
/// Real: double, or float in the float pair sums (SolverOptions::pair_precision).
template <class Real>
inline Real artificial_viscosity(Real vdotx, Real inv_r2e, Real h, Real c0, Real inv_rho_bar, Real alpha, Real beta) {
  const Real mu = h * std::min(vdotx, Real(0)) * inv_r2e;
  return (-alpha * c0 * mu + beta * mu * mu) * inv_rho_bar;
}

}  // namespace sphcut::sph
