#pragma once
// The oscillating cantilever plate of Gray, Monaghan & Swift (2001), shared/reference §4, as a
// reusable case: the unit test runs it coarse, the validation test runs it fine.
//
// Reference values. Thin plate (Euler-Bernoulli, plane strain E' = E/(1 - nu^2), free length
// L = 0.2 m, k L = 1.875): T = 0.2541 s. Timoshenko (shear, kappa = 5/6, and rotary inertia)
// for H/L = 0.1 puts the first mode 0.95 % longer (shooting solution of the two Timoshenko
// equations, clamped/free); the tests compare against the thin-plate value as the issue asks.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <vector>

#include "core/sph/quadratic_gradient.hpp"
#include "core/sph/solver.hpp"
#include "tests/unit/sph/sph_test_blocks.hpp"

namespace sphcut::sph::testing {

constexpr double kLength = 0.2, kHeight = 0.02, kClamp = 0.06, kRho = 1000, kE = 2.0e6, kNu = 0.3975;
constexpr double kTimoshenkoOverThin = 1.0095;  ///< Timoshenko / thin-plate period for H/L = 0.1

inline double thin_plate_period_s() {
  const double k = 1.875 / kLength;
  const double omega2 = kE * kHeight * kHeight * std::pow(k, 4) / (12.0 * kRho * (1.0 - kNu * kNu));
  return 2.0 * std::numbers::pi / std::sqrt(omega2);
}

/// First-mode shape of the clamped-free beam (unnormalised) and its x-derivatives (order 0, 1,
/// 2), x from the clamp; 0 inside it.
inline double mode_shape(double x, int order = 0) {
  if (x <= 0) return 0.0;
  const double kl = 1.875, k = kl / kLength, kx = k * x;
  const double m = std::sin(kl) + std::sinh(kl), n = std::cos(kl) + std::cosh(kl);
  if (order == 1) return k * (-m * (std::sin(kx) + std::sinh(kx)) - n * (std::cos(kx) - std::cosh(kx)));
  if (order == 2) return k * k * (-m * (std::cos(kx) + std::cosh(kx)) + n * (std::sin(kx) + std::sinh(kx)));
  return m * (std::cos(kx) - std::cosh(kx)) - n * (std::sin(kx) - std::sinh(kx));
}

// Initial transverse velocity of the first mode (reference §4), x measured from the clamp.
inline double mode_velocity(double x, double vf, double c0) {
  const double kl = 1.875;
  const double q = 2.0 * (std::cos(kl) * std::sinh(kl) - std::sin(kl) * std::cosh(kl));
  return vf * c0 * mode_shape(x) / q;
}

/// What to run: resolution, amplitude, clamp and solver options.
struct PlateSetup {
  int particles_across = 8;
  double vf = 0.01;          ///< reference §4 amplitude factor (0.001-0.05)
  double clamp_m = kClamp;   ///< clamped length; beyond the kernel support (2h) it does not matter
  double max_periods = 1.4;  ///< stop after this many thin-plate periods if no full period was seen
  SolverOptions options = default_options();

  static SolverOptions default_options() {
    SolverOptions opt;
    opt.av_beta = 0.0;  // alpha = 1 (default) damps the particle-scale modes at this resolution
    opt.threads = 1;
    return opt;
  }
};

struct PlateRun {
  double half_period_s = 0;  ///< 2 x the first downward zero crossing of the tip displacement
  double period_s = 0;       ///< the next upward zero crossing: one full measured period (0 if not reached)
  EnergyLedger energy;       ///< at half period
  double nn_min_over_dx = 0, nn_max_over_dx = 0;  ///< nearest-neighbour distance extremes of the free
                                                  ///< plate at the end: clumping (tensile instability)
  long steps = 0;
  double wall_s = 0;
};

/// Runs the plate until the tip (mean of the last particle column) has crossed its rest height
/// downwards (half a period) and upwards again (a full period).
inline PlateRun run_plate(const PlateSetup& setup) {
  const int across = setup.particles_across;
  const double dx = kHeight / across;
  const int nx_free = static_cast<int>(std::lround(kLength / dx));
  const int nx_clamp = static_cast<int>(std::lround(setup.clamp_m / dx));
  ParticleSet p;
  add_block(p, nx_clamp, across, dx, -nx_clamp * dx + 0.5 * dx, 0.5 * dx, kRho, ParticleKind::kFixed);
  const int first_free = static_cast<int>(p.size());
  add_block(p, nx_free, across, dx, 0.5 * dx, 0.5 * dx, kRho, ParticleKind::kWorkpiece);
  const double c0 = std::sqrt(kE / (3.0 * (1.0 - 2.0 * kNu)) / kRho);
  for (std::size_t i = first_free; i < p.size(); ++i) p.vy_m_per_s[i] = mode_velocity(p.x_m[i], setup.vf, c0);
  Solver solver(std::move(p), elastic_material(kE, kNu, kRho), setup.options, dx);
  auto tip_displacement = [&] {
    const ParticleSet& s = solver.particles();
    double sum = 0;
    int count = 0;
    for (std::size_t i = 0; i < s.size(); ++i) {
      const int k = s.id[i] - first_free;  // row-major in the free block
      if (k >= 0 && k % nx_free == nx_free - 1) {
        sum += s.y_m[i] - (0.5 + k / nx_free) * dx;
        ++count;
      }
    }
    return sum / count;
  };
  PlateRun out;
  const auto t0 = std::chrono::steady_clock::now();
  double prev = 0, prev_t = 0;
  int crossings = 0;
  const double armed_at = 1e-3 * setup.vf * c0 * kLength;  // ignore noise about zero at the start
  bool armed = false;
  while (solver.time_s() < setup.max_periods * thin_plate_period_s()) {
    solver.step();
    const double d = tip_displacement();
    if (std::abs(d) > armed_at) armed = true;
    if (armed && (prev > 0) != (d > 0)) {
      const double t_cross = prev_t + (solver.time_s() - prev_t) * prev / (prev - d);
      armed = false;
      if (++crossings == 1) {
        out.half_period_s = 2.0 * t_cross;
        out.energy = solver.energy();
      } else {
        out.period_s = t_cross;
        break;
      }
    }
    prev = d;
    prev_t = solver.time_s();
  }
  out.steps = solver.steps();
  out.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const ParticleSet& s = solver.particles();
  out.nn_min_over_dx = INFINITY;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.id[i] < first_free) continue;
    double best = INFINITY;
    for (std::size_t j = 0; j < s.size(); ++j)
      if (j != i) best = std::min(best, std::hypot(s.x_m[i] - s.x_m[j], s.y_m[i] - s.y_m[j]));
    out.nn_min_over_dx = std::min(out.nn_min_over_dx, best / dx);
    out.nn_max_over_dx = std::max(out.nn_max_over_dx, best / dx);
  }
  return out;
}

/// Rayleigh quotient of the discrete strain energy for the exact first bending mode (with the
/// Poisson contraction that keeps sigma_yy = 0), as a period ratio T_R / T_thin: what the SPH
/// strain operator alone does to the period, without time stepping. Strain from the renormalised
/// (linear-exact) gradient or the quadratic-exact one.
inline double rayleigh_period_ratio(int across, double h_over_dx, KernelKind kernel, bool quadratic) {
  const double dx = kHeight / across, h = h_over_dx * dx;
  const int nx_free = static_cast<int>(std::lround(kLength / dx));
  const int nx_clamp = static_cast<int>(std::lround(2.0 * h / dx)) + 2;  // rigid beyond the support
  ParticleSet p;
  add_block(p, nx_clamp, across, dx, -nx_clamp * dx + 0.5 * dx, 0.5 * dx, kRho, ParticleKind::kFixed);
  add_block(p, nx_free, across, dx, 0.5 * dx, 0.5 * dx, kRho, ParticleKind::kWorkpiece);
  const auto w1 = [](double x) { return mode_shape(x, 1); };
  const auto w2 = [](double x) { return mode_shape(x, 2); };
  const double poisson_ratio = kNu / (1.0 - kNu);  // plane strain: eps_yy = -nu/(1-nu) eps_xx
  std::vector<double> ux(p.size()), uy(p.size());
  double kinetic = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double x = p.x_m[i], y = p.y_m[i] - 0.5 * kHeight;
    ux[i] = x > 0 ? -y * w1(x) : 0.0;
    uy[i] = x > 0 ? mode_shape(x) + 0.5 * poisson_ratio * w2(x) * y * y : 0.0;
    kinetic += 0.5 * p.mass_kg_per_m[i] * (ux[i] * ux[i] + uy[i] * uy[i]);
  }
  const auto gx = quadratic ? quadratic_gradient(p, ux, h, kernel) : sph_gradient(p, ux, h, kernel, true);
  const auto gy = quadratic ? quadratic_gradient(p, uy, h, kernel) : sph_gradient(p, uy, h, kernel, true);
  const double lambda = kE * kNu / ((1 + kNu) * (1 - 2 * kNu)), mu = kE / (2 * (1 + kNu));
  double strain_energy = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double exx = gx[i].x(), eyy = gy[i].y(), exy = 0.5 * (gx[i].y() + gy[i].x());
    strain_energy += 0.5 * dx * dx *
                     (lambda * (exx + eyy) * (exx + eyy) + 2 * mu * (exx * exx + eyy * eyy + 2 * exy * exy));
  }
  // T_R = 2 pi sqrt(KE_amp / E_strain) for displacement amplitude u; the same ratio for the thin plate.
  const double t_r = 2.0 * std::numbers::pi * std::sqrt(kinetic / strain_energy);
  return t_r / thin_plate_period_s();
}

}  // namespace sphcut::sph::testing
