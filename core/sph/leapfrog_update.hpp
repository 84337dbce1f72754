#pragma once
// The leapfrog update of the step: v, rho, s, T to the next half step and x to the next whole
// step, from the rates of the pair pass (Jaumann rate of s, continuity, heat), with the J2 radial
// return where a trial stress may be plastic.
// Two loops per chunk of particles: the first, elementwise, compiled per instruction set like the
// estimates (no FMA contraction, so every path gives the bits of the scalar one), does all but
// the return and marks the particles that need one (those the elastic screen does not clear); the
// second, scalar, returns those in order and adds the ledger's sums in particle order.
// Under a tension cutoff a particle's density stops at the EOS's void floor: what the cutoff's
// tension does on the dilation past it is booked as the work of opening voids (a fracture
// dissipation), the volumetric energy the particle would have stored beyond the floor.
#include <cstddef>
#include <cstdint>

#include "core/sph/equation_of_state.hpp"
#include "core/sph/material.hpp"
#include "core/sph/plasticity.hpp"

namespace sphcut::sph {

/// The stored particle state, updated in place (sorted order).
struct UpdateState {
  const std::int64_t* kind;  ///< ParticleKind values widened to the doubles' lanes (the estimates' kind_wide)
  const std::uint8_t* held;  ///< active zone: particles kept as they are (null: none)
  const double* mass;
  double *x, *y, *vx, *vy, *rho, *pressure, *sxx, *syy, *sxy, *szz, *eps_p, *eps_p_rate, *temperature;
};

/// The rates this update writes for the next estimates (the last rates, SolverState::ax_p ..).
struct UpdateRates {
  double *drho, *ax, *ay, *dsxx, *dsyy, *dsxy, *dszz, *dtemp;
};

/// What the update reads of this evaluation: the estimates and the pair pass's sums.
struct UpdateInputs {
  const double *rho, *sxx, *syy, *sxy, *szz, *volume;                           ///< estimates
  const double *ax, *ay, *lxx, *lxy, *lyx, *lyy, *av_heating, *conduction, *xsph_vx, *xsph_vy;  ///< pass
};

struct UpdateParams {
  double dt_s = 0;      ///< this step: x moves by it
  double dt_avg_s = 0;  ///< the kick of v, rho, s, T (mean of the last and this step)
  double tool_vx = 0, tool_vy = 0;
  double shear_modulus_pa = 0;
  double cp_j_per_kg_k = 1;
  double conduction_factor = 0;  ///< 2 k / cp, times the pass's conduction sum over rho
  double tool_heat_capacity_ratio = 0;  ///< SolverOptions::tool_heat_capacity_ratio when conduction is on:
                                        ///< > 0, the tool particles warm by the heat conducted into them
  bool plastic = true;
  bool av_heating = true;
  double av_heating_fraction = 1.0;  ///< SolverOptions::av_heating_fraction
  bool tool_fixed_density = true;  ///< tool particles keep their density (tool_stress_from_material)
  bool actual_rate_estimate = false;  ///< SolverOptions::stress_estimate_from_actual_rate
  bool rate_hardening = true, thermal_softening = true;
  double taylor_quinney = 0.9;
  JohnsonCook jc;
  EquationOfState eos;
};

/// Scratch of the update, one entry per particle (sized by the caller).
struct UpdateScratch {
  double* estimate_lag;        ///< the ledger's estimate-lag term of each particle
  double* void_work;           ///< work of the spall cutoff's tension on voids the particle opened (J/m)
  std::int64_t* needs_return;  ///< trial stress not cleared by the elastic screen
  std::int64_t* held_wide;     ///< held[] widened to the doubles' lanes (written only with an active zone)
};

/// The update of particles [a0, a1): sums[0] += plastic work, sums[1] += the return's own
/// dissipation, sums[2] += the estimate lag, sums[3] += the work of opening voids (J/m, energy
/// ledger), each in particle order.
class LeapfrogUpdate {
 public:
  explicit LeapfrogUpdate(const UpdateParams& p);
  void operator()(std::size_t a0, std::size_t a1, const UpdateState& s, const UpdateRates& r, const UpdateInputs& in,
                  const UpdateScratch& scratch, double* sums) const;

 private:
  using ElementwiseFn = void (*)(std::size_t, std::size_t, const UpdateState&, const UpdateRates&,
                                 const UpdateInputs&, const UpdateScratch&, const UpdateParams&,
                                 const ElasticScreen&);
  UpdateParams prm_;
  ElasticScreen screen_;
  ElementwiseFn elementwise_[2];  // for this instruction set and AV-heating option; [1]: with held particles
};

}  // namespace sphcut::sph
