#pragma once
// Particle state <-> result-file snapshot fields: what a snapshot stores (for ParaView and for
// restart) and how a restart rebuilds the particle set from it.
#include <string>
#include <utility>
#include <vector>

#include "core/io/result_file.hpp"
#include "core/sph/particles.hpp"

namespace sphcut::sph {

/// Von Mises equivalent stress (Pa) of a plane-strain deviatoric state (sxx, syy, szz, sxy).
double von_mises_pa(double sxx, double syy, double szz, double sxy);

/// Named per-particle fields for a snapshot: vx, vy, sxx, syy, szz, sxy (deviatoric, Pa), p (Pa),
/// von_mises (Pa), eps_p, eps_p_rate, T (K), rho, mass, kind, id. Positions go separately.
std::vector<std::pair<std::string, std::vector<double>>> snapshot_fields(const ParticleSet& ps);

/// Rebuilds a particle set from a snapshot written with snapshot_fields(); throws
/// InvalidArgument("restart") when a field is missing or has the wrong length.
ParticleSet particles_from_snapshot(const io::Snapshot& snapshot);

}  // namespace sphcut::sph
