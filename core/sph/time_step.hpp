#pragma once
// The explicit time step's limits that do not depend on the accelerations: one formula for the
// integrator (each step) and for a run's step estimate before it starts (OrthogonalSpec
// minimum_steps), so the two cannot drift apart.
#include <algorithm>

#include "core/sph/material.hpp"
#include "core/sph/solver_options.hpp"

namespace sphcut::sph {

/// Whether the solver conducts heat: asked for, and a material that conducts.
inline bool conduction_on(const SolverOptions& opt, const Material& mat) {
  return opt.heat_conduction && mat.conductivity_w_per_m_k > 0;
}

/// How much faster than the material a warming tool's particles can diffuse heat (>= 1): the
/// larger of their own conductivity and that of a pair with the material, over their heat capacity,
/// both relative to the material's.
inline double tool_diffusivity_factor(const SolverOptions& opt) {
  const double kr = opt.tool_conductivity_ratio, cr = opt.tool_heat_capacity_ratio;
  if (!(cr > 0)) return 1.0;
  return std::max({1.0, kr / cr, 2.0 * kr / (1.0 + kr) / cr});
}

/// CFL on the wave speed plus the fastest particle, halved with the second-order gradient (its
/// stiffer one-sided surface weights: the plate is stable at cfl 0.15, not 0.2); the explicit
/// diffusion limit when conduction is on (binding only for very fine or very conductive cases);
/// max_dt. The integrator also bounds dt by its acceleration limit.
inline double time_step_limit_s(const SolverOptions& opt, const Material& mat, double h_m, double c0_m_per_s,
                                double vmax_m_per_s) {
  double dt = opt.cfl * h_m / (c0_m_per_s + vmax_m_per_s);
  if (opt.second_order_gradient) dt *= 0.5;
  if (conduction_on(opt, mat))
    dt = std::min(dt, 0.1 * mat.density_kg_m3 * mat.cp_j_per_kg_k * h_m * h_m /
                          (mat.conductivity_w_per_m_k * tool_diffusivity_factor(opt)));
  return std::min(dt, opt.max_dt_s);
}

}  // namespace sphcut::sph
