#pragma once
// The leapfrog estimates at the evaluation time (v, rho, s, T of the stored half step plus half a
// step of the last rates), and what the pair pass reads from them: EOS pressure, sigma/rho^2,
// volume, 1/rho, the artificial stress, and (where the B they take is already known) the momentum
// stress terms sigma B / rho^2, with their float copies for the float pair sums.
// One loop over the particles, compiled per instruction set like the pair passes (simd_level.hpp)
// but without FMA contraction, so every path gives the bits of the scalar one: it is elementwise
// arithmetic, and the only reduction is a maximum.
#include <cstddef>
#include <cstdint>

#include "core/sph/equation_of_state.hpp"

namespace sphcut::sph {

/// Where the momentum stress terms of one particle come from, and where they go.
struct StressTermArrays {
  const double *txx, *txy, *tyy;  ///< sigma / rho^2
  const double *bxx, *bxy, *byy;  ///< renormalisation matrix B taken by the terms
  const double *rxx, *rxy, *ryy;  ///< artificial stress (only copied to float)
  double *cxx, *cxy, *cyx, *cyy;
  float *cxx_f, *cxy_f, *cyx_f, *cyy_f, *rxx_f, *rxy_f, *ryy_f;  ///< null unless float pair sums
};

/// How the terms are formed: zero (the second-order gradient takes the stress itself), sigma B /
/// rho^2 (renormalised momentum) or sigma / rho^2.
enum class StressTermForm : std::uint8_t { kZero, kCorrected, kPlain };

/// The terms c = (xx, xy, yx, yy) of one particle from its sigma / rho^2 and B.
[[gnu::always_inline]] inline void stress_terms_of(double txx, double txy, double tyy, double bxx, double bxy,
                                                   double byy, StressTermForm form, double c[4]) {
  c[0] = c[1] = c[2] = c[3] = 0.0;
  if (form == StressTermForm::kCorrected) {
    c[0] = txx * bxx + txy * bxy;
    c[1] = txx * bxy + txy * byy;
    c[2] = txy * bxx + tyy * bxy;
    c[3] = txy * bxy + tyy * byy;
  } else if (form == StressTermForm::kPlain) {
    c[0] = txx;
    c[1] = c[2] = txy;
    c[3] = tyy;
  }
}

[[gnu::always_inline]] inline void write_stress_terms(std::size_t a, const StressTermArrays& s, StressTermForm form) {
  double c[4];
  const bool b = form == StressTermForm::kCorrected;  // B is only read (and only sized) then
  stress_terms_of(s.txx[a], s.txy[a], s.tyy[a], b ? s.bxx[a] : 1.0, b ? s.bxy[a] : 0.0, b ? s.byy[a] : 1.0, form,
                  c);
  s.cxx[a] = c[0];
  s.cxy[a] = c[1];
  s.cyx[a] = c[2];
  s.cyy[a] = c[3];
  if (s.cxx_f) {
    s.cxx_f[a] = float(s.cxx[a]);
    s.cxy_f[a] = float(s.cxy[a]);
    s.cyx_f[a] = float(s.cyx[a]);
    s.cyy_f[a] = float(s.cyy[a]);
    s.rxx_f[a] = float(s.rxx[a]);
    s.rxy_f[a] = float(s.rxy[a]);
    s.ryy_f[a] = float(s.ryy[a]);
  }
}

/// The stored state and the last rates (sorted order).
struct EstimateInputs {
  const std::uint8_t* kind;
  const double *x, *y, *mass, *rho, *temperature, *vx, *vy, *sxx, *syy, *sxy, *szz;
  const double *drho, *dtemp, *ax, *ay, *dsxx, *dsyy, *dsxy, *dszz;
};

/// The estimates and the pair-pass inputs made from them. The float copies (x_f.. t_f, and those
/// of `terms`) are written only when x_f is not null.
struct EstimateOutputs {
  std::uint8_t* rigid;
  std::int64_t* kind_wide;  ///< scratch: kind[] in the doubles' lane width (see leapfrog_estimates.cpp)
  double *rho, *temperature, *vx, *vy, *sxx, *syy, *sxy, *szz;
  double *txx, *txy, *tyy, *rxx, *ryy, *rxy, *volume, *inv_rho;
  float *x_f, *y_f, *vx_f, *vy_f, *mass_f, *inv_rho_f, *volume_f, *t_f;
  StressTermArrays terms;
};

struct EstimateParams {
  double half_dt_s = 0;                ///< half the last step: the estimates' lead on the stored state
  double tool_vx = 0, tool_vy = 0;     ///< the rigid tool's velocity
  double artificial_stress_eps = 0;    ///< 0: no artificial stress
  double x0 = 0, y0 = 0;               ///< origin of the float positions (the grid centre)
  EquationOfState eos;
  bool stress_terms = false;           ///< also write the momentum stress terms of every particle
  StressTermForm form = StressTermForm::kPlain;
  int threads = 1;
};

/// Fills `out` for particles [0, n); returns the largest squared estimated speed, at least the
/// tool's (a NaN speed may be missed: the caller checks the accelerations for NaN too).
/// Tool particles get zero deviatoric stress; with p.stress_terms, theirs are written like every
/// other particle's (a caller whose tool takes the material's stress writes them again later).
double leapfrog_estimates(std::size_t n, const EstimateInputs& in, const EstimateOutputs& out,
                          const EstimateParams& p);

}  // namespace sphcut::sph
