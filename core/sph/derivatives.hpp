#pragma once
// The fused neighbour pass: one gather loop over the 3x3 cell candidates of each particle that
// sums, in one go, the momentum (stress + artificial viscosity + artificial stress), the raw
// velocity gradient, the artificial-viscosity heating, the XSPH correction and (optionally)
// heat conduction, and optionally (PassParams::renormalise) the particle's own renormalisation
// matrix B. Each particle writes only its own outputs, so the OpenMP loop is race-free.
#include <cstddef>
#include <cstdint>

#include "core/sph/balanced_blocks.hpp"
#include "core/sph/neighbour_grid.hpp"
#include "core/sph/solver_options.hpp"

namespace sphcut::sph {

/// Per-particle inputs (sorted order), all evaluated at the time of the pass. Real: the pair
/// arithmetic, double or float (SolverOptions::pair_precision; float positions relative to a
/// per-step origin).
template <class Real>
struct PassInputsT {
  const Real *x_m, *y_m, *vx, *vy;        ///< position, velocity
  const Real *mass, *inv_rho, *volume;    ///< mass per width, 1/density, mass/density
  const Real *cxx, *cxy, *cyx, *cyy;      ///< (sigma/rho^2) B: stress term with the particle's own correction
  const Real *rxx, *rxy, *ryy;            ///< artificial stress tensor (already /rho^2)
  const Real *temperature_k;              ///< for conduction
  const double *bxx, *bxy, *byy;          ///< renormalisation matrices (applied per particle, in double);
                                          ///< unused with PassParams::renormalise (B computed in the pass)
  const std::uint8_t* skip = nullptr;     ///< active zone: 1 = held particle, outputs zero, no sum
  const IndexRange* rows = nullptr;       ///< 3 per particle: NeighbourGrid::padded_rows with x_m, 2h and
                                          ///< pair_row_multiple<Real> (from the renormalisation pass), or
                                          ///< null to compute them here
  const std::uint8_t* identity_b = nullptr;  ///< with PassParams::renormalise: 1 = B is the identity
                                             ///< (rigid tool particles); held particles get it too
  const Real* trim_x = nullptr;  ///< x (same origin as x_m) at the last cell sort, which orders the rows
                                 ///< (SolverOptions::neighbour_skin); null: x_m
  const Real* conductivity_ratio = nullptr;  ///< with conduction: each particle's k over the material's,
                                             ///< one of two values (the material's 1 and the tool's;
                                             ///< PassParams::mixed_pair_conductivity); required with it
};
using PassInputs = PassInputsT<double>;
using PassInputsFloat = PassInputsT<float>;

/// Per-particle outputs (sorted order).
struct PassOutputs {
  double *ax, *ay;                   ///< acceleration from internal forces (m/s^2)
  double *lxx, *lxy, *lyx, *lyy;     ///< corrected velocity gradient dv_i/dx_j (1/s)
  double *av_heating;                ///< artificial-viscosity dissipation rate per mass (W/kg)
  double *as_power;                  ///< power of the artificial-stress forces per mass (W/kg), ledger only
  double *xsph_vx, *xsph_vy;         ///< XSPH velocity correction (m/s), already times eps
  double *conduction;                ///< conduction sum (K/m^2); dT/dt = 2k/(rho cp) * this
  double *bxx = nullptr, *bxy = nullptr, *byy = nullptr;  ///< with PassParams::renormalise: this
                                     ///< evaluation's B (renormalisation.hpp), which the velocity gradient uses
};

/// Constants of the pass.
struct PassParams {
  KernelKind kernel = KernelKind::kWendlandC2;
  double h_m = 0, c0_m_per_s = 0;
  double av_alpha = 1, av_beta = 1;
  double inv_w_dx = 0;          ///< 1/W(dx) for the artificial-stress factor
  int artificial_stress_n = 4;
  bool artificial_stress = true;
  bool artificial_stress_closing = false;  ///< ArtificialStressForm::kClosingPairs
  double xsph_eps = 0.5;
  bool conduction = false;
  /// A pair of two different conductivity ratios k_a != k_b (the material's and the tool's)
  /// conducts with their harmonic mean 2 k_a k_b / (k_a + k_b) (Cleary & Monaghan 1999); the pass
  /// takes it from here, a select instead of a division per pair (4 % of a conducting cut's pass).
  double mixed_pair_conductivity = 1;
  bool renormalise = false;     ///< compute B = M^-1 in the pass (out.bxx..): SolverOptions::fused_renormalisation
  double renormalise_min_det = 0.05;  ///< |det M| below this: B = identity (renormalisation.hpp)
  double trim_support_m = 0;    ///< half-width of the row trims: the grid's support (2h + skin); 0: 2h
  int threads = 1;
  BalancedBlocks* balance = nullptr;  ///< thread split kept between calls (balanced_blocks.hpp); null: equal blocks
};

/// Runs the fused pass over n sorted particles. The outputs are double either way; with float
/// inputs the pair terms and per-lane sums are float, the lanes are reduced in double.
void fused_pass(const NeighbourGrid& grid, std::size_t n, const PassInputs& in, const PassOutputs& out,
                const PassParams& params);
void fused_pass(const NeighbourGrid& grid, std::size_t n, const PassInputsFloat& in, const PassOutputs& out,
                const PassParams& params);

}  // namespace sphcut::sph
