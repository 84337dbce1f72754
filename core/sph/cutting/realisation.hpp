#pragma once
// Ensemble realisations of one cutting run. The SPH chip is chaotic: a 3 % change of the time step
// moves one run's thrust force by 11-24 %, so one run is one sample of a distribution. A
// realisation seed moves every workpiece particle of the initial lattice by a tiny seeded amount
// (far below anything the physics or the discretisation resolves); the chaos grows it to the full
// run-to-run spread, and N seeds give N independent samples of the same discretised problem.
#include <cstdint>

#include "core/sph/particles.hpp"

namespace sphcut::sph {

/// Largest displacement of one coordinate, in units of the particle spacing dx.
inline constexpr double kRealisationJitterDx = 1e-6;

/// Largest allowed seed (the API field is a signed 32-bit integer).
inline constexpr int kMaxRealisationSeed = 2147483647;

/// Moves each kWorkpiece particle of `ps` by (u, v) kRealisationJitterDx dx_m, u and v uniform in
/// [-1, 1] from a hash of (seed, particle id): the same seed gives the same lattice on any machine
/// and thread count. Seed 0 is the unperturbed run and leaves `ps` untouched (bit for bit).
void jitter_initial_lattice(ParticleSet& ps, int seed, double dx_m);

/// An ensemble of `realisations` runs takes seeds first_seed .. first_seed + realisations - 1:
/// InvalidArgument `seed_field` when the last one passes kMaxRealisationSeed.
void require_ensemble_seeds(const char* seed_field, int first_seed, int realisations);

}  // namespace sphcut::sph
