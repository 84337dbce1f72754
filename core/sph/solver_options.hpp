#pragma once
// Numerical options of the SPH solver, all with defaults that suit metal cutting, plus the
// energy ledger it reports.
#include <limits>

namespace sphcut::sph {

/// Smoothing kernel; both have compact support of radius 2h.
enum class KernelKind {
  kCubicSpline,  ///< Monaghan's M4 B-spline
  kWendlandC2,   ///< Wendland C2: no pairing instability at large neighbour counts
};

/// Pair form of the Gray-Monaghan artificial stress (artificial_stress.hpp); f = W(r)/W(dx).
enum class ArtificialStressForm {
  kGrayMonaghan,  ///< pair factor f^n: also acts on every smooth tension, as a stress ~eps softer at
                  ///< the nearest neighbours (f = 1): plate period +3.5 % at eps 0.3
  kClosingPairs,  ///< pair factor max(0, f^n - 1): only pairs closer than dx (clumping) are pushed
                  ///< apart, with the same slope; no force on a lattice strained smoothly at or
                  ///< beyond dx. Needs a larger eps (plate, quadratic gradient: unstable at 0.3,
                  ///< marginal at 0.6, stable at 1)
};

/// Arithmetic of the neighbour-pair sums (renormalisation matrices and the fused force pass).
enum class PairPrecision {
  kDouble,  ///< double everywhere
  kFloat,   ///< pair terms and per-particle sums in float (16 AVX-512 lanes instead of 8), from
            ///< float copies of the pass inputs, positions relative to the grid centre (~1e-7 of the
            ///< domain size, ~1e-5 dx); the per-particle results and everything else (integration,
            ///< EOS, radial return, ledger, tool contact) stay double
};

/// Options of one solver; each field says why it exists.
struct SolverOptions {
  KernelKind kernel = KernelKind::kWendlandC2;  ///< smoothing kernel
  double h_over_dx = 1.3;              ///< smoothing length / particle spacing, in [1.0, 2.0]
  bool renormalise = true;             ///< Randles-Libersky corrected gradient in the velocity gradient
  bool renormalise_momentum = true;    ///< also in the stress term of the momentum equation (keeps
                                       ///< bending stiffness at free surfaces); needs renormalise
  double renormalise_min_det = 0.05;   ///< below this |det M| the correction falls back to identity.
                                       ///< 0.6 leaves the outermost surface layer uncorrected: needed
                                       ///< for colliding free surfaces (rubber rings gain energy at
                                       ///< 0.05 and 0.3), but the plate then runs 13 % longer at N=6
  bool fused_renormalisation = true;   ///< B computed inside the force pass instead of a pass of its
                                       ///< own (one neighbour pass fewer): the velocity gradient uses
                                       ///< this evaluation's B (exact for linear fields), the momentum
                                       ///< stress terms (renormalise_momentum) the previous evaluation's
                                       ///< (particles move ~1e-3 dx per step; the pair term stays
                                       ///< antisymmetric). The first step computes B first. +1.5-4.7 %
                                       ///< particle-steps/s; the default since session 9, with float pairs
                                       ///< (10-realisation cut ensembles: forces within their SE, README)
  double neighbour_skin = 0.02;        ///< cells and row trims widened by this fraction of the support 2h,
                                       ///< and the cell sort redone only once a particle has moved half the
                                       ///< widening (a Verlet skin); 0 = sorted every step. Every pair closer
                                       ///< than 2h stays in the sums, so only their order changes; 0.02 saves
                                       ///< the sort and grid build of ~29 in 30 steps, for (1 + skin)^2 more
                                       ///< pair candidates: +5-8 % on 1 thread, +8-12 % on 2. Long cuts close
                                       ///< their energy ledger as well with it as without (22 realisations
                                       ///< each, Ti6Al4V and Al6061, README). In [0, 0.5]
  bool second_order_gradient = false;  ///< quadratic-exact gradient in the stress and velocity-gradient
                                       ///< terms (quadratic_gradient.hpp): bending at coarse resolution
                                       ///< (plate at 8 across: period 1.12 -> 1.075 T_thin); two extra
                                       ///< neighbour passes and half the time step (its one-sided
                                       ///< surface weights are stiffer); replaces renormalise*
  double av_alpha = 1.0;               ///< Monaghan artificial viscosity, linear term, >= 0
  double av_beta = 1.0;                ///< Monaghan artificial viscosity, quadratic term, >= 0
  bool av_heating = true;              ///< artificial-viscosity dissipation heats the particles
  double av_heating_fraction = 1.0;    ///< with av_heating: the share of that dissipation that heats,
                                       ///< [0, 1]. Not a user option: an orthogonal run with thermally
                                       ///< consistent velocity scaling K sets 1/K (orthogonal_spec.hpp)
  double artificial_stress_eps = 0.3;  ///< Gray-Monaghan artificial stress factor, >= 0 (0 = off)
  int artificial_stress_n = 4;         ///< exponent of (W/W(dx)) in the artificial stress, in [1, 8]
  ArtificialStressForm artificial_stress_form = ArtificialStressForm::kGrayMonaghan;  ///< see the enum
  double tension_cutoff_pa = 0;        ///< spall: the EOS pressure is held at >= -this (hydrostatic tension
                                       ///< a metal cannot carry; LS-DYNA's pressure cutoff), >= 0; 0 = no
                                       ///< limit. Torn-off particles of a continuity density otherwise pull at
                                       ///< K (rho/rho0 - 1), tens of GPa, and oscillate at km/s (the energy
                                       ///< made in fine x10 cuts, core/sph/cutting/README.md "Session 14").
                                       ///< Past it a particle's density stays at the void floor rho0 (1 - this/K)
                                       ///< and the rest of its dilation opens voids (EnergyLedger::void_opening)
  double xsph_eps = 0.5;               ///< XSPH velocity smoothing of the position update, in [0, 1]
  double cfl = 0.3;                    ///< dt = cfl h / (c0 + |v|max), in (0, 1]
  double max_dt_s = std::numeric_limits<double>::infinity();  ///< optional upper bound on dt
  int threads = 0;                     ///< OpenMP threads; 0 = the OpenMP default (at most one per
                                       ///< 2048 particles are used)
  bool heat_conduction = false;        ///< SPH Laplacian conduction (Brookshaw/Cleary form)
  /// With conduction: rho c_p of the kTool particles over the material's. > 0: their temperature
  /// follows the heat conducted into them (a tool that warms); 0: they keep their temperature, a
  /// heat sink at the reference. [0, 100]
  double tool_heat_capacity_ratio = 0;
  /// With conduction: the kTool particles' conductivity over the material's. A pair conducts with
  /// the harmonic mean 2 k_a k_b / (k_a + k_b) (Cleary & Monaghan 1999), so 0 insulates the tool.
  /// [0, 100]
  double tool_conductivity_ratio = 1;
  bool thermal_softening = true;       ///< temperature enters the JC law
  bool rate_hardening = true;          ///< plastic strain rate enters the JC law
  bool stress_estimate_from_actual_rate = false;  ///< the force pass's stress/temperature estimate
                                       ///< extrapolates the last step's actual rate (radial return and
                                       ///< plastic heat included) instead of the elastic trial rate,
                                       ///< which overshoots the yield surface by O(dt): removes a
                                       ///< first-order dt bias of the forces (fast AA7075 cut: Fc 296-311
                                       ///< -> 289.6 N/mm at any CFL 0.075-0.3). Off by default: on the
                                       ///< coarse 10 m/s cut (10 seeds) Ft is not converged in dt with either
                                       ///< estimate, and CFL 0.3 -> 0.075 moves them in opposite directions
                                       ///< (core/study/README.md, session 9)
  PairPrecision pair_precision = PairPrecision::kFloat;  ///< see the enum: float 1.29x faster than double
                                       ///< (bench_cutting_profile); the default since session 9 (README:
                                       ///< linear gradients exact to 5e-7, cut ensembles unchanged)
  bool tool_stress_from_material = true;  ///< kTool particles keep their density and carry the mean
                                       ///< pressure of the material next to them (tool_boundary.hpp);
                                       ///< false: EOS pressure of a density integrated by continuity,
                                       ///< which drifts to tens of GPa in a cut
  bool tool_shear_from_material = true;  ///< with tool_stress_from_material: the tool particles also
                                       ///< carry the material's mean shear stress (a sticking wall: a
                                       ///< dragged plastic layer 0.90 k instead of 0.55 k). The default
                                       ///< since session 12: part of the slipping wall's drag is
                                       ///< artificial viscosity, so its feed force falls with resolution (AA7075
                                       ///< 50 um x10: Ft 112 / 74 / 77 / 66 N/mm at ppf 4 / 6 / 9 /
                                       ///< 13.5), the sticking wall's does not (89.1 / 89.3 / 88.3 at
                                       ///< ppf 6 / 9 / 13.5), and the characterisation's realisation
                                       ///< spread shrinks (tau_s 13.8 -> 4.2 %, beta_a 23.5 -> 0.3 %
                                       ///< standard error at N = 3); it thickens the chip (AA7075 shear
                                       ///< angle 27.8 instead of 33.9 deg) and weakens the Ti6Al4V wear
                                       ///< effect (core/sph/cutting/README.md). Off: the wall slips at ~k/2
};

/// Throws InvalidArgument naming the bad field ("solver.cfl", ...) and its allowed range.
void validate(const SolverOptions& options);

/// Energy per unit width (J/m) since the solver started (or was restored), booked on the
/// integrator's own time levels: the energies of the stored (half-step) state, and the work of
/// each step's forces over the interval that step's kick covers (dt_avg), so the terms close to
/// the integrator's own error.
struct EnergyLedger {
  double kinetic_j_per_m = 0;             ///< current kinetic energy of workpiece particles
  double elastic_j_per_m = 0;             ///< current elastic strain energy (deviatoric + volumetric)
  double plastic_j_per_m = 0;             ///< accumulated plastic dissipation, sum of V sigma_y d_eps_p
  double return_mapping_j_per_m = 0;      ///< accumulated elastic energy the radial return removes beyond
                                          ///< the plastic work (3 G d_eps_p^2 / 2 per volume per step, so first
                                          ///< order in dt): the trial stress's overshoot of the yield surface
  double estimate_j_per_m = 0;            ///< accumulated elastic energy the elastic trial stores beyond the
                                          ///< force pass's deviatoric stress power: V (s_mid - s_e):ds dt / 2G,
                                          ///< s_mid the trial midpoint, s_e the force pass's estimate (from the
                                          ///< actual rates). In plastic zones the tool never pays for the trial's
                                          ///< overshoot, so this matches return_mapping_j_per_m to first order
  double void_opening_j_per_m = 0;        ///< accumulated work of the tension cutoff's traction on the voids
                                          ///< that particles past the void floor open (a fracture dissipation;
                                          ///< zero without a cutoff; leapfrog_update.hpp)
  double artificial_j_per_m = 0;          ///< accumulated artificial-viscosity dissipation plus work
                                          ///< absorbed by the artificial stress
  double contact_j_per_m = 0;             ///< accumulated work absorbed at the tool contact: the tool
                                          ///< particles' stress terms (friction and normal work of a tool that
                                          ///< stores no energy), or the external-force hook (penalty springs,
                                          ///< dampers, friction)
  double external_work_j_per_m = 0;       ///< accumulated work done on the material by tool and boundaries
  double initial_kinetic_j_per_m = 0;     ///< kinetic energy at the start
  double initial_elastic_j_per_m = 0;     ///< elastic energy at the start
  /// |W_ext - (dKE + dEel + Wp + Wreturn - Westimate + Wvoid + Wart + Wcontact)| / max(|W_ext|, KE0 + Eel0, tiny): relative
  /// imbalance, what the time integration and the SPH sums create or lose.
  double imbalance = 0;
};

}  // namespace sphcut::sph
