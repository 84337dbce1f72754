#pragma once
// Internal state of the Solver (not a public header): particles, rates of the last pass for the
// leapfrog estimates, per-step scratch arrays in sorted order, and the energy ledger sums.
#include <Eigen/Core>

#include <cstdint>
#include <vector>

#include "core/sph/balanced_blocks.hpp"
#include "core/sph/equation_of_state.hpp"
#include "core/sph/leapfrog_estimates.hpp"
#include "core/sph/neighbour_grid.hpp"
#include "core/sph/quadratic_gradient.hpp"
#include "core/sph/tool_boundary.hpp"
#include "core/sph/tool_wall_friction.hpp"
#include "core/sph/solver.hpp"

namespace sphcut::sph {

namespace detail {
inline constexpr std::uint8_t kWork = static_cast<std::uint8_t>(ParticleKind::kWorkpiece);
inline constexpr std::uint8_t kFix = static_cast<std::uint8_t>(ParticleKind::kFixed);
inline constexpr std::uint8_t kRigid = static_cast<std::uint8_t>(ParticleKind::kTool);
}  // namespace detail

/// Internal state: the particles (half-step v, rho, s, T; integer-step x), the rates of the last
/// pass (for the leapfrog estimates), and per-step scratch arrays in sorted order.
class SolverState {
 public:
  ParticleSet p;
  Material mat;
  SolverOptions opt;
  EquationOfState eos;
  double dx = 0, h = 0, c0 = 0, g_pa = 0;
  int max_threads = 1;  // from the options
  int threads = 1;      // used this step: fewer for small sets, where fork/join costs more than it saves
  double time = 0, dt_prev = 0, last_dt = 0;
  long steps = 0;
  Eigen::Vector2d v_tool{0, 0}, f_tool{0, 0};
  std::vector<std::uint8_t> tool_group_of_id;  // Solver::set_tool_force_groups (empty: no split)
  std::vector<Eigen::Vector2d> f_tool_groups;
  std::vector<Eigen::Vector2d> f_tool_internal;  // scratch: the groups' pushes on each other (tool_internal_forces.hpp)
  WallFriction wall_friction;  // Solver::set_tool_wall_friction (no normals: no bound)
  long wall_slip_particle_steps = 0, wall_release_particle_steps = 0;
  Solver::ExternalForce external;
  // active zone: held particles of this step (empty = none) and the running count of held ones
  Solver::FreezeRule freeze;
  std::vector<std::uint8_t> frozen, renorm_skip;
  double frozen_particle_steps = 0;
  // rates of the last pass, permuted with the particles
  std::vector<double> ax_p, ay_p, drho_p, dsxx_p, dsyy_p, dsxy_p, dszz_p, dt_p;
  // scratch, recomputed every step
  std::vector<double> vx_e, vy_e, rho_e, sxx_e, syy_e, sxy_e, szz_e, t_e, vol, inv_rho, txx, txy, tyy, cxx, cxy, cyx, cyy, rxx, rxy, ryy, bxx,
      bxy, byy, ax, ay, lxx, lxy, lyx, lyy, qav, qas, xsx, xsy, cond;
  std::vector<std::uint8_t> rigid_mask;
  // with conduction: each particle's k over the material's (the pair pass's conductivity_ratio;
  // the tool's may differ), double and float, rebuilt from the kinds each step
  std::vector<double> k_ratio;
  std::vector<float> k_ratio_f;
  // SolverOptions::fused_renormalisation: bxx.. hold the last evaluation's B (permuted with the
  // particles while lagged_b), the pass writes this evaluation's into bxx_new..
  std::vector<double> bxx_new, bxy_new, byy_new;
  bool lagged_b = false;
  // float copies of the pair-pass inputs (PairPrecision::kFloat only), written by the loops that
  // produce the double values; positions relative to the grid centre
  std::vector<float> x_f, y_f, vx_f, vy_f, mass_f, inv_rho_f, vol_f, t_f, cxx_f, cxy_f, cyx_f, cyy_f, rxx_f, rxy_f,
      ryy_f;
  std::vector<IndexRange> rows_f;  // padded candidate rows of the float passes (3 per particle)
  NeighbourGrid grid;
  // SolverOptions::neighbour_skin: positions at the last cell sort (sorted order; float ones relative
  // to the grid centre for the float passes), which the row trims use, and the sort's support
  std::vector<double> x_built, y_built;
  std::vector<float> xf_built;
  double grid_support_m = 0;
  long grid_builds = 0;
  // With a skin the force pass's padded rows (3 per particle) depend only on the last sort:
  // computed once per cell sort (pass_rows_build = grid_builds then) instead of every step.
  std::vector<IndexRange> pass_rows;
  long pass_rows_build = -1;
  // The tool particles' indices in sorted order, for the per-step loops over the tool only (its
  // pressure, stress terms, force and contact power had each scanned every particle, serially).
  // Rebuilt after a cell sort (a changed count sorts too) or a caller's access to the particles.
  std::vector<std::uint32_t> tool_index;
  long tool_index_build = -1;
  bool tool_index_stale = true;
  BalancedBlocks renorm_split, fused_split, update_split;  // per-loop thread splits, balanced by time
  QuadraticScratch quadratic;  // weights of the opt-in second-order gradient
  std::vector<double> scratch_d;
  std::vector<double> update_void_work;  // and the work of opening voids under a tension cutoff
  std::vector<double> update_lag;  // the update's per-particle ledger terms (leapfrog_update.hpp)
  std::vector<std::int64_t> update_needs_return, update_held_wide;
  std::vector<std::int64_t> kind_wide;  // kind in the doubles' lane width (estimates, then update)
  // per tool particle: sum_b m_b (v_a - v_b) (x) grad W_ab, for the ledger's contact power
  std::vector<double> tool_gxx, tool_gxy, tool_gyx, tool_gyy;
  std::vector<double> chunk_sums;  // per-chunk partial sums (chunked_sums.hpp)
  std::vector<std::vector<double>> scratch_fields;  // one per re-sorted double field
  std::vector<std::uint8_t> scratch_u8;
  std::vector<std::int32_t> scratch_i32;
  // ledger (EnergyLedger): energies of the stored state, work summed step by step
  bool ledger_started = false;
  double ke0 = 0, eel0 = 0, w_ext = 0, w_p = 0, w_return = 0, w_estimate = 0, w_void = 0, w_art = 0,
         w_contact = 0;

  void sort_by_cell();
  const std::vector<std::uint32_t>& tool_particles();  // tool_index, rebuilt when stale
  const IndexRange* cached_pass_rows(bool f32);  // the rows above, rebuilt after a sort
  // estimates at the evaluation time; early_terms: also the momentum stress terms (stress_terms)
  // of every particle whose stress is final there (all but a tool taking the material's)
  void estimates_and_stress_terms(double& vmax, bool early_terms, bool correct_momentum);
  StressTermArrays stress_term_arrays(bool f32);  // where write_stress_terms reads and writes (float copies if f32)
  StressTermForm stress_term_form(bool correct_momentum) const;
  ToolMotionSums tool_motion_sums();  // the contact-power sums' inputs and outputs (tool_boundary.hpp)
  double step();
  void stored_energies(double& kinetic, double& elastic) const;  // of the stored (half-step) state
};

}  // namespace sphcut::sph
