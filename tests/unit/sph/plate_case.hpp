#pragma once
// The oscillating cantilever plate of Gray, Monaghan & Swift (2001), shared/reference §4, as a
// reusable case: the unit test runs it coarse, the validation test runs it fine.
#include <cmath>
#include <numbers>

#include "core/sph/solver.hpp"
#include "tests/unit/sph/sph_test_blocks.hpp"

namespace sphcut::sph::testing {

constexpr double kLength = 0.2, kHeight = 0.02, kClamp = 0.06, kRho = 1000, kE = 2.0e6, kNu = 0.3975;

inline double thin_plate_period_s() {
  const double k = 1.875 / kLength;
  const double omega2 = kE * kHeight * kHeight * std::pow(k, 4) / (12.0 * kRho * (1.0 - kNu * kNu));
  return 2.0 * std::numbers::pi / std::sqrt(omega2);
}

// Initial transverse velocity of the first mode (reference §4), x measured from the clamp.
inline double mode_velocity(double x, double vf, double c0) {
  const double kl = 1.875, k = kl / kLength;
  const double m = std::sin(kl) + std::sinh(kl), n = std::cos(kl) + std::cosh(kl);
  const double q = 2.0 * (std::cos(kl) * std::sinh(kl) - std::sin(kl) * std::cosh(kl));
  return vf * c0 * (m * (std::cos(k * x) - std::cosh(k * x)) - n * (std::sin(k * x) - std::sinh(k * x))) / q;
}

struct PlateRun {
  double period_s = 0;
  EnergyLedger energy;
};

// Runs until the tip displacement crosses zero downwards (half a period).
inline PlateRun run_plate(int particles_across, double vf, int threads) {
  const double dx = kHeight / particles_across;
  const int nx_free = static_cast<int>(std::lround(kLength / dx));
  const int nx_clamp = static_cast<int>(std::lround(kClamp / dx));
  ParticleSet p;
  add_block(p, nx_clamp, particles_across, dx, -kClamp + 0.5 * dx, 0.5 * dx, kRho, ParticleKind::kFixed);
  add_block(p, nx_free, particles_across, dx, 0.5 * dx, 0.5 * dx, kRho, ParticleKind::kWorkpiece);
  const double c0 = std::sqrt(kE / (3.0 * (1.0 - 2.0 * kNu)) / kRho);
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.kind[i] == static_cast<std::uint8_t>(ParticleKind::kWorkpiece))
      p.vy_m_per_s[i] = mode_velocity(p.x_m[i], vf, c0);
  SolverOptions opt;
  opt.av_beta = 0.0;  // default alpha = 1: the corrected momentum form needs that much damping of
                      // particle-scale modes at this coarse resolution (0.1 lets them grow)
  opt.threads = threads;
  Solver solver(std::move(p), elastic_material(kE, kNu, kRho), opt, dx);
  auto tip_displacement = [&] {
    const ParticleSet& s = solver.particles();
    double sum = 0;
    int count = 0;
    for (std::size_t i = 0; i < s.size(); ++i)
      if (s.id[i] >= nx_clamp * particles_across && (s.id[i] - nx_clamp * particles_across) % nx_free >= nx_free - 1) {
        sum += s.y_m[i] - (0.5 + (s.id[i] - nx_clamp * particles_across) / nx_free) * dx;
        ++count;
      }
    return sum / count;
  };
  PlateRun out;
  double prev = 0, prev_t = 0;
  bool went_up = false;
  const double t_end = 1.0 * thin_plate_period_s();
  while (solver.time_s() < t_end) {
    solver.step();
    const double d = tip_displacement();
    if (d > 1e-3 * vf * c0 * kLength) went_up = true;
    if (went_up && prev > 0 && d <= 0) {
      const double t_cross = prev_t + (solver.time_s() - prev_t) * prev / (prev - d);
      out.period_s = 2.0 * t_cross;
      break;
    }
    prev = d;
    prev_t = solver.time_s();
  }
  out.energy = solver.energy();
  return out;
}

}  // namespace sphcut::sph::testing
