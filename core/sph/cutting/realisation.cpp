#include "core/sph/cutting/realisation.hpp"

#include "core/common/error.hpp"

namespace sphcut::sph {
namespace {
// SplitMix64 (Steele, Lea, Flood 2014): a portable hash, unlike std:: distributions, whose
// output is implementation-defined.
std::uint64_t splitmix64(std::uint64_t z) {
  z += 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

// Uniform in [-1, 1] from the top 53 bits.
double unit_symmetric(std::uint64_t bits) { return double(bits >> 11) * 0x1.0p-52 - 1.0; }
}  // namespace

void jitter_initial_lattice(ParticleSet& ps, int seed, double dx_m) {
  if (seed < 0 || seed > kMaxRealisationSeed)
    throw InvalidArgument("realisation_seed", "must be in [0, " + std::to_string(kMaxRealisationSeed) + "]");
  if (seed == 0) return;
  const double a = kRealisationJitterDx * dx_m;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (ps.kind[i] != static_cast<std::uint8_t>(ParticleKind::kWorkpiece)) continue;
    const std::uint64_t h = splitmix64((std::uint64_t(seed) << 32) ^ std::uint64_t(std::uint32_t(ps.id[i])));
    ps.x_m[i] += a * unit_symmetric(splitmix64(h));
    ps.y_m[i] += a * unit_symmetric(splitmix64(h ^ 0x5851f42d4c957f2dULL));
  }
}

void require_ensemble_seeds(const char* seed_field, int first_seed, int realisations) {
  if (std::int64_t(first_seed) + realisations - 1 > std::int64_t(kMaxRealisationSeed))
    throw InvalidArgument(seed_field, "plus realisations - 1 must not exceed " + std::to_string(kMaxRealisationSeed));
}

}  // namespace sphcut::sph
