#pragma once
// Pressure from density (and temperature for Mie-Grueneisen), and the matching volumetric
// strain energy for the energy ledger.
#include <algorithm>
#include <cmath>

#include "core/sph/material.hpp"

namespace sphcut::sph {

/// Constants of the EOS, precomputed once from a Material.
struct EquationOfState {
  EosKind kind = EosKind::kLinear;
  double rho0_kg_m3 = 1;   ///< reference density
  double k_pa = 1;         ///< bulk modulus (linear EOS) = rho0 cb^2 (Mie-Grueneisen)
  double s = 0;            ///< Hugoniot slope
  double gamma0 = 0;       ///< Grueneisen coefficient
  double cp_j_per_kg_k = 1;
  double tr_k = 293;
  double tension_cutoff_pa = HUGE_VAL;  ///< p >= -tension_cutoff_pa (SolverOptions::tension_cutoff_pa)

  /// `tension_cutoff_pa` 0 = no limit.
  static EquationOfState from(const Material& m, double tension_cutoff_pa = 0) {
    EquationOfState e;
    e.kind = m.eos;
    e.rho0_kg_m3 = m.density_kg_m3;
    e.k_pa = m.bulk_modulus_pa();
    e.s = m.mg_s;
    e.gamma0 = m.mg_gamma0;
    e.cp_j_per_kg_k = m.cp_j_per_kg_k;
    e.tr_k = m.jc.tr_k;
    if (tension_cutoff_pa > 0) e.tension_cutoff_pa = tension_cutoff_pa;
    return e;
  }

  /// Pressure (Pa, compression positive) at density rho and temperature T.
  /// The per-particle branch (expanded or compressed) is a select, so that the loops calling this
  /// vectorise; the kind is a branch, which the compiler hoists out of a loop (a select on it,
  /// invariant in the loop, is what GCC 12 cannot vectorise).
  inline double pressure_pa(double rho, double t_k) const {
    const double mu = rho / rho0_kg_m3 - 1.0;
    if (kind == EosKind::kLinear) return std::max(k_pa * mu, -tension_cutoff_pa);
    // Mie-Grueneisen with the Hugoniot as reference; thermal part from the heat above Tr.
    const double e_thermal = cp_j_per_kg_k * (t_k - tr_k);
    const double expanded = k_pa * mu + gamma0 * rho0_kg_m3 * e_thermal;
    const double denom = 1.0 - (s - 1.0) * mu;
    const double hugoniot = k_pa * mu * (1.0 + (1.0 - 0.5 * gamma0) * mu) / (denom * denom);
    const double compressed = hugoniot + gamma0 * rho0_kg_m3 * e_thermal;
    return mu <= 0 ? std::max(expanded, -tension_cutoff_pa) : compressed;
  }

  /// The least density a particle keeps under a tension cutoff (0 without one): where the linear
  /// pressure reaches -cutoff. Past the cutoff the material has spalled: further dilation opens
  /// voids between particles rather than thinning a particle, whose continuity density would
  /// otherwise fall without bound (a torn-off particle at 0.04-0.5 rho0 in the long stability
  /// cases, core/study/README.md "Session 19").
  inline double void_floor_kg_m3() const {
    return std::isfinite(tension_cutoff_pa) ? rho0_kg_m3 * std::max(0.0, 1.0 - tension_cutoff_pa / k_pa) : 0.0;
  }

  /// Volumetric strain energy per unit mass (J/kg) of the linear EOS, int p/rho^2 drho from rho0
  /// (used by the ledger for both kinds: exact for linear, second order for Mie-Grueneisen); below
  /// the cutoff density the pressure is constant, so the energy grows by p_c (1/rho - 1/rho_c).
  inline double volumetric_energy_j_per_kg(double rho) const {
    const auto linear = [this](double r) {
      return k_pa * (std::log(r / rho0_kg_m3) / rho0_kg_m3 + 1.0 / r - 1.0 / rho0_kg_m3);
    };
    const double rho_c = rho0_kg_m3 * (1.0 - tension_cutoff_pa / k_pa);  // p(rho_c) = -cutoff
    if (rho < rho_c) return linear(rho_c) + tension_cutoff_pa * (1.0 / rho - 1.0 / rho_c);
    return linear(rho);
  }
};

}  // namespace sphcut::sph
