#pragma once
// A kinematic floor under the particle contact: a workpiece particle deeper than `depth` inside
// the tool surface cannot move further in. Why: with tool particles in the SPH sums the tool
// repels material only through the pressure of a compressed neighbourhood; at 30-100 m/s a lone
// particle can pass the first row of tool particles (0.5 dx under the surface; stability study,
// core/study/README.md "Session 13"). The penalty backstop stops it with a stiff spring, which
// makes energy of its own when a fast particle meets it. This constraint instead puts the
// particle back on the floor and removes its inward velocity relative to the tool, between steps:
// a perfectly inelastic impact on a rigid body, which dissipates exactly m u^2 / 2 and takes the
// tool's work m u (V.n) (u the normal relative speed, V the tool's velocity): the ledger stays closed.
#include <Eigen/Core>

#include <array>
#include <cstddef>

#include "core/sph/cutting/tool_profile.hpp"
#include "core/sph/particles.hpp"
#include "core/sph/solver.hpp"

namespace sphcut::sph {

/// What one application did (per unit width).
struct PenetrationStopStep {
  std::size_t moved = 0;                                ///< particles found deeper than the floor, put back on it
  std::size_t stopped = 0;                              ///< of those, the ones whose inward motion was removed
  Eigen::Vector2d impulse_on_tool_n_s_per_m{0, 0};      ///< the material's impulse on the tool
  std::array<Eigen::Vector2d, kToolFaces> impulse_by_face;  ///< the same, by the face nearest each particle
  double tool_work_j_per_m = 0;                         ///< work the tool did on the material
  double dissipated_j_per_m = 0;                        ///< kinetic energy the impacts took out (>= 0)
};

class PenetrationStop {
 public:
  /// `depth_m` > 0: how deep under the surface the floor lies; `tool_velocity` in the world frame.
  PenetrationStop(ToolProfile tool, double depth_m, Eigen::Vector2d tool_velocity_m_per_s);

  /// Applies the floor to the kWorkpiece particles of `ps`, the tool's origin being at
  /// `tool_origin_m` (positions and velocities as the solver stores them between steps).
  PenetrationStopStep apply(ParticleSet& ps, const Eigen::Vector2d& tool_origin_m) const;
  /// The same on the solver's particles, with the impacts booked in its energy ledger (what a run
  /// does after each step; the impulse on the tool is left to the caller's force series).
  PenetrationStopStep apply(Solver& solver, const Eigen::Vector2d& tool_origin_m) const;

  /// The velocity change of one particle at tool-frame distance query q with world velocity v:
  /// zero unless deeper than the floor and moving inward relative to the tool. For tests.
  Eigen::Vector2d velocity_change(const ToolDistance& q, const Eigen::Vector2d& v_m_per_s) const;

 private:
  ToolProfile tool_;
  double depth_m_;
  Eigen::Vector2d v_tool_;
};

}  // namespace sphcut::sph
