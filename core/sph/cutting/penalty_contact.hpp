#pragma once
// Contact model "penalty": the tool is the analytic profile (no particles, no neighbour search).
// A workpiece particle closer to the tool surface than `standoff` (half a particle spacing, the
// particle's own half-width) is pushed out along the surface normal with a force proportional
// to the penetration, damped, with optional regularised Coulomb friction on the tangential
// relative velocity v_t = v - (v.n) n (a projection, not a component-wise product).
#include <Eigen/Core>

#include <array>
#include <vector>

#include "core/sph/cutting/tool_profile.hpp"
#include "core/sph/cutting/workpiece_scene.hpp"
#include "core/sph/particles.hpp"

namespace sphcut::sph {

struct PenaltyOptions {
  double stiffness_factor = 1.0;   ///< penalty stiffness per unit width = factor * E (Pa); (0, 100]
  double damping_ratio = 0.2;      ///< fraction of critical damping of the contact spring, [0, 1]
  double friction = 0.0;           ///< Coulomb coefficient mu, [0, 2]
  double standoff_fraction = 0.5;  ///< contact distance as a fraction of dx, [-1, 2]; negative: the
                                   ///< spring acts only that deep inside the surface (a backstop)
  double stick_fraction = 0.01;    ///< friction regularisation speed as a fraction of the tool speed
};

class PenaltyContact {
 public:
  PenaltyContact(ToolProfile tool, SceneLayout layout, double tool_speed_m_per_s, double youngs_pa,
                 PenaltyOptions options);

  /// Adds contact accelerations of kWorkpiece particles to ax, ay at time t; returns the force
  /// exerted ON the tool by the material (N per metre of width).
  Eigen::Vector2d operator()(const ParticleSet& ps, std::vector<double>& ax, std::vector<double>& ay,
                             double t_s) const;

  /// The last call's force on the tool split by the face (ToolFace) nearest each contact.
  const std::array<Eigen::Vector2d, kToolFaces>& face_forces_n_per_m() const { return face_force_; }

  /// Force on one particle (N/m) given its tool-frame position and velocity relative to the
  /// tool; zero when not in contact. Exposed for tests.
  Eigen::Vector2d particle_force(const Eigen::Vector2d& p_tool_m, const Eigen::Vector2d& v_rel_m_per_s,
                                 double mass_kg_per_m) const;

 private:
  // The force for a particle at query result q (shared by particle_force and the contact loop,
  // which also needs q's face).
  Eigen::Vector2d contact_force(const ToolDistance& q, const Eigen::Vector2d& v_rel, double mass) const;

  ToolProfile tool_;
  SceneLayout layout_;
  double speed_, stiffness_, standoff_m_;
  PenaltyOptions options_;
  mutable std::array<Eigen::Vector2d, kToolFaces> face_force_;  // of the last call (zero before it)
};

}  // namespace sphcut::sph
