#pragma once
// J2 (von Mises) radial return with Johnson-Cook flow stress, in double precision: the trial
// deviatoric stress is scaled back to the yield surface, the plastic strain increment solved
// by a safeguarded Newton iteration including hardening, rate and thermal softening.
#include "core/sph/material.hpp"

namespace sphcut::sph {

/// Deviatoric plane-strain stress (Pa); szz is kept because plane strain has szz != 0.
struct Deviatoric {
  double sxx, syy, szz, sxy;
};

/// von Mises equivalent stress of a deviatoric state: sqrt(3 J2).
double von_mises_pa(const Deviatoric& s);

/// Result of one return.
struct ReturnResult {
  double d_eps_p = 0;          ///< plastic strain increment (>= 0)
  double flow_stress_pa = 0;   ///< yield stress at the end of the increment
};

/// Returns `s` (trial, in place) to the JC yield surface for a time increment dt_s (> 0).
/// `use_rate` / `use_thermal` switch the JC rate and temperature terms. No change if elastic.
ReturnResult radial_return(Deviatoric& s, const JohnsonCook& jc, double shear_modulus_pa, double eps_p,
                           double temperature_k, double dt_s, bool use_rate, bool use_thermal);

}  // namespace sphcut::sph
