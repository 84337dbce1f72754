#pragma once
// Particle data as structure of arrays: one std::vector per field, so each physics term reads
// only the fields it uses and loops vectorise. All SI units. 2D plane strain (x along the cut,
// y up); the out-of-plane stress szz is kept for the J2 return.
#include <cstdint>
#include <vector>

namespace sphcut::sph {

/// What a particle is; decides which update it gets.
enum class ParticleKind : std::uint8_t {
  kWorkpiece = 0,  ///< deformable material, fully integrated
  kFixed = 1,      ///< workpiece particle held in place (clamped base); enters sums, never moves
  kTool = 2,       ///< rigid tool particle (contact model "particles"); moves with the tool velocity
};

/// The particle set. Every field vector has size() entries; index i is the same particle in all.
/// Order is not stable: the neighbour grid re-sorts particles by cell; `id` follows a particle.
struct ParticleSet {
  // geometry and kinematics
  std::vector<double> x_m, y_m;              ///< position
  std::vector<double> vx_m_per_s, vy_m_per_s;  ///< velocity
  // state
  std::vector<double> mass_kg_per_m;         ///< mass per unit width (plane strain)
  std::vector<double> rho_kg_per_m3;         ///< density
  std::vector<double> p_pa;                  ///< pressure (from the EOS)
  std::vector<double> sxx_pa, sxy_pa, syy_pa, szz_pa;  ///< deviatoric stress
  std::vector<double> eps_p;                 ///< equivalent plastic strain
  std::vector<double> eps_p_rate_per_s;      ///< equivalent plastic strain rate (last step)
  std::vector<double> temperature_k;         ///< temperature
  std::vector<std::uint8_t> kind;            ///< ParticleKind
  std::vector<std::int32_t> id;              ///< stable identity across re-sorts

  std::size_t size() const { return x_m.size(); }
};

}  // namespace sphcut::sph
