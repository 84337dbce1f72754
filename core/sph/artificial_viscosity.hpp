#pragma once
// Monaghan artificial viscosity: Pi_ab = (-alpha c mu + beta mu^2) / rho_bar for approaching
// pairs, mu = h v_ab.x_ab / (r^2 + 0.01 h^2). Branch-free (min) so it vectorises.
#include <algorithm>

namespace sphcut::sph {

/// Pi_ab (m^5/(kg s^2), like p/rho^2) for v_ab.x_ab = vdotx, r^2 = r2, mean density rho_bar.
inline double artificial_viscosity(double vdotx, double r2, double h, double eta2, double c0, double rho_bar,
                                   double alpha, double beta) {
  const double mu = h * std::min(vdotx, 0.0) / (r2 + eta2);
  return (-alpha * c0 * mu + beta * mu * mu) / rho_bar;
}

}  // namespace sphcut::sph
