#pragma once
// The 2D plane-strain updated-Lagrangian SPH solver (DESIGN.md §4): continuity, momentum in the
// (sigma_i/rho_i^2 + sigma_j/rho_j^2) form, Jaumann hypoelasticity, EOS, J2 radial return with
// Johnson-Cook, heating and optional conduction, renormalised gradient, artificial viscosity
// and stress, XSPH; leapfrog predictor-corrector with one fused derivative pass per step.
#include <Eigen/Core>

#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "core/sph/material.hpp"
#include "core/sph/particles.hpp"
#include "core/sph/solver_options.hpp"

namespace sphcut::sph {

class SolverState;  // internal arrays (grid, derivatives, scratch)

/// Owns a particle set and advances it in time.
class Solver {
 public:
  /// Takes the particles (positions, velocities, mass, density, kind, id must be set; stress,
  /// strain, temperature may be zero; temperature 0 means "room temperature jc.tr_k").
  /// dx_m is the initial particle spacing, > 0. Throws InvalidArgument on bad input.
  Solver(ParticleSet particles, Material material, SolverOptions options, double dx_m);
  ~Solver();
  Solver(Solver&&) noexcept;
  Solver& operator=(Solver&&) noexcept;

  /// One predictor-corrector step; returns the dt (s) used. Throws NumericalFailure on blow-up.
  double step();
  double time_s() const;   ///< simulated time
  long steps() const;      ///< steps taken
  long cell_sorts() const;  ///< cell sorts done (every step unless SolverOptions::neighbour_skin)
  double dx_m() const;     ///< initial particle spacing
  double h_m() const;      ///< smoothing length
  double last_dt_s() const;  ///< dt of the last step (0 before the first)
  const Material& material() const;
  const SolverOptions& options() const;

  /// Current state. Order may change at every step (cell re-sort): follow particles by `id`.
  /// Velocities of the arrays are the mid-step (leapfrog) values. Callers may edit fields
  /// between steps (e.g. initial velocities) but not add or remove particles. A call marks the
  /// solver's list of tool particles for a rebuild at the next step; a reference kept across steps
  /// must not turn particles into tool particles or back.
  ParticleSet& particles();
  const ParticleSet& particles() const;

  /// All kTool particles move rigidly with this velocity (m/s) from the next step on.
  void set_tool_velocity(double vx_m_per_s, double vy_m_per_s);
  Eigen::Vector2d tool_velocity_m_per_s() const;

  /// Force (N per m of width) exerted BY the material ON the tool during the last step: the SPH
  /// forces on the kTool particles plus what the external-force hook returned.
  Eigen::Vector2d tool_force_n_per_m() const;

  /// Tool-force groups (a split of the tool force by where on the tool it acts): group_of_id[id]
  /// in [0, groups) names the group of the kTool particle with that id; ids the vector does not
  /// reach fall in group 0. From the next step on, tool_force_by_group_n_per_m()[g] is the SPH
  /// force the material exerts on group g's particles during the last step (the pushes of the
  /// other groups' tool particles taken out: tool_internal_forces.hpp); the groups sum to
  /// tool_force_n_per_m() less the hook's force. Throws InvalidArgument ("tool_force_groups") for groups outside
  /// [1, 16] or a label >= groups.
  void set_tool_force_groups(std::vector<std::uint8_t> group_of_id, int groups);
  const std::vector<Eigen::Vector2d>& tool_force_by_group_n_per_m() const;

  /// Coulomb bound on the tool particles' wall (tool_wall_friction.hpp): normal_of_id[id] is the
  /// outward unit normal of the kTool particle with that id, zero (or an id the vector does not
  /// reach) for a particle left sticking; friction_coefficient >= 0. From the next step on.
  /// Throws InvalidArgument ("wall_friction") for a negative or non-finite coefficient, a normal
  /// that is neither zero nor unit, or options without tool stress from the material (no
  /// borrowed stress to bound) or with the second-order gradient (its forces are not pair terms).
  /// mu_of_id (WallFriction::mu_of_id): per-particle coefficients, each >= 0 or +infinity (no
  /// Coulomb limit: the particle only lets go where it would pull).
  void set_tool_wall_friction(std::vector<Eigen::Vector2d> normal_of_id, double friction_coefficient,
                              std::vector<double> mu_of_id = {});
  /// Tool particles whose traction the bound scaled (slipped or let go), summed over the steps
  /// so far, and of those the ones that let go (the wall would have pulled).
  long wall_slip_particle_steps() const;
  long wall_release_particle_steps() const;

  /// External-force hook (penalty contact): adds accelerations (m/s^2) to ax, ay (sized like the
  /// particle set, current order) and returns the force ON the tool (N/m). Called once per
  /// derivative evaluation after the internal forces, with the time of the evaluation.
  using ExternalForce = std::function<Eigen::Vector2d(const ParticleSet&, std::vector<double>& ax,
                                                      std::vector<double>& ay, double t_s)>;
  void set_external_force(ExternalForce f);

  /// Active-zone hook (scene economy): called at the start of every step, after the cell re-sort,
  /// with `frozen` sized like the particle set (current order) and all zero; setting frozen[i] = 1
  /// holds particle i this step: no derivative pass, no update (x, v, rho, stress, T stay as they
  /// are) while it still acts as a neighbour (with the uncorrected gradient). kTool particles are
  /// never held. Unset (the default): every particle is updated.
  using FreezeRule = std::function<void(const ParticleSet&, double t_s, std::vector<std::uint8_t>& frozen)>;
  void set_freeze_rule(FreezeRule f);

  /// Particle-steps skipped by the freeze rule since construction (the active zone's saving).
  double frozen_particle_steps() const;

  /// Books in the ledger an impulse applied to the particles between steps by a contact
  /// constraint (penetration_stop.hpp): the tool's work on the material and the kinetic energy
  /// the impulse took out, both J per metre of width (the velocities were changed by the caller).
  void book_contact_impulse(double tool_work_j_per_m, double dissipated_j_per_m);

  /// Energy ledger since construction (or restore_time).
  EnergyLedger energy() const;

  /// Sets the clock (restart from a snapshot) and restarts the energy ledger there.
  void restore_time(double time_s, long steps);

 private:
  std::unique_ptr<SolverState> state_;
};

/// A gradient of the field `f` (one value per particle) at every particle, by the solver's kernel:
/// renormalised (exact for linear fields, free surface included) or plain SPH. For patch tests.
/// Returns (df/dx, df/dy) per particle, in the particle order given.
std::vector<Eigen::Vector2d> sph_gradient(const ParticleSet& particles, const std::vector<double>& f,
                                          double h_m, KernelKind kernel, bool renormalise);

}  // namespace sphcut::sph
