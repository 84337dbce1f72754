#pragma once
// Helpers for the SPH verification tests: rectangular particle blocks and simple materials.
#include <cmath>
#include <cstdint>
#include <random>

#include "core/sph/material.hpp"
#include "core/sph/particles.hpp"

namespace sphcut::sph::testing {

/// Appends an nx x ny lattice with spacing dx_m, lower-left particle at (x0, y0).
inline void add_block(ParticleSet& p, int nx, int ny, double dx_m, double x0, double y0, double rho,
                      ParticleKind kind) {
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      p.x_m.push_back(x0 + i * dx_m);
      p.y_m.push_back(y0 + j * dx_m);
      p.vx_m_per_s.push_back(0);
      p.vy_m_per_s.push_back(0);
      p.mass_kg_per_m.push_back(rho * dx_m * dx_m);
      p.rho_kg_per_m3.push_back(rho);
      p.kind.push_back(static_cast<std::uint8_t>(kind));
      p.id.push_back(static_cast<std::int32_t>(p.id.size()));
    }
}

/// Sets every particle's velocity to (vx0, vy0) plus a uniform random part in [-spread, spread]
/// per component (mt19937 with `seed`, drawn vx then vy particle by particle).
inline void set_random_velocities(ParticleSet& p, unsigned seed, double spread_m_per_s, double vx0_m_per_s = 0,
                                  double vy0_m_per_s = 0) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> vel(-spread_m_per_s, spread_m_per_s);
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.vx_m_per_s[i] = vx0_m_per_s + vel(rng);
    p.vy_m_per_s[i] = vy0_m_per_s + vel(rng);
  }
}

/// Linear-elastic material (no yield) with the given constants.
inline Material elastic_material(double youngs_pa, double poisson, double rho) {
  Material m;
  m.name = "elastic";
  m.jc = JohnsonCook{1e30, 0, 1, 0, 1, 2000, 293, 1, {}};
  m.youngs_pa = youngs_pa;
  m.poisson = poisson;
  m.density_kg_m3 = rho;
  m.cp_j_per_kg_k = 1000;
  m.conductivity_w_per_m_k = 0;
  m.plastic = false;
  return m;
}

/// The conduction tests' body: a soft elastic solid (E 1 kPa) with the given rho, c_p and k.
inline Material conducting_material(double rho, double cp, double k) {
  Material m = elastic_material(1e3, 0.3, rho);
  m.cp_j_per_kg_k = cp;
  m.conductivity_w_per_m_k = k;
  return m;
}

}  // namespace sphcut::sph::testing
