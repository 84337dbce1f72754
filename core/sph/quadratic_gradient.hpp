#pragma once
// Quadratic-exact (second-order consistent) corrected gradient for the stress and velocity-
// gradient terms, opt-in through SolverOptions::second_order_gradient.
//
// Why: the Randles-Libersky gradient is exact for linear fields only. At a free surface the
// neighbourhood is one-sided, and for the bilinear part of a bending displacement (u_x ~ x y)
// it returns the strain at the neighbourhood's centroid, inside the body: at 6 particles across
// a plate the surface-row bending strain comes out 11 % low and the strain energy of the exact
// first bending mode 16 % low, so the plate oscillates slowly. A weighted least-squares fit with
// the basis (X, Y, X^2/2, XY, Y^2/2) per particle is exact for quadratic fields everywhere.
//
// The gradient weights are ghat_a(b) = G_a q(x_b - x_a) (-F_ab), G_a (2x5) the first two rows
// of the inverse moment matrix. The momentum equation is the variational partner of that
// strain operator (so energy and linear momentum are conserved):
//   dv_a/dt = (1/rho_a) [ sigma_a sum_b V_b ghat_a(b) - sum_b V_b sigma_b ghat_b(a) ].
// Particles whose 5x5 moment matrix is ill-conditioned (corners, thin filaments) fall back to
// the Randles-Libersky weights, and to plain SPH where that one is singular too.
#include <Eigen/Core>

#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/sph/neighbour_grid.hpp"
#include "core/sph/particles.hpp"
#include "core/sph/solver_options.hpp"

namespace sphcut::sph {

/// Per-particle scratch of the quadratic pass (sorted order), kept between steps to avoid reallocation.
struct QuadraticScratch {
  std::vector<double> g;   ///< G_a, 10 per particle (row x then row y, 5 each), 1/m
  std::vector<double> sg;  ///< sigma_a G_a, 10 per particle, Pa/m
};

/// Inputs of the quadratic pass (sorted order, at the evaluation time).
struct QuadraticInputs {
  const double *x_m, *y_m, *vx, *vy;  ///< position, velocity
  const double *volume, *rho;         ///< mass/density, density
  const double *txx, *txy, *tyy;      ///< total stress / rho^2 (as the integrator keeps it)
  const std::uint8_t* skip;           ///< non-zero: rigid particle, plain SPH weights (may be null)
};

/// Adds the stress acceleration (m/s^2) to ax, ay and overwrites the velocity gradient
/// l_ij = dv_i/dx_j (1/s) with the quadratic-exact one, for n sorted particles. Particles with
/// |det M| < min_det in the linear fallback get plain SPH. Returns how many particles fell
/// back from the quadratic weights.
std::size_t quadratic_stress_pass(const NeighbourGrid& grid, std::size_t n, KernelKind kernel, double h_m,
                                  double min_det, const QuadraticInputs& in, double* ax, double* ay, double* lxx,
                                  double* lxy, double* lyx, double* lyy, QuadraticScratch& scratch, int threads);

/// The quadratic-exact gradient of the field f (one value per particle) at every particle, in
/// the particle order given, with the same weights and fallbacks as the solver. For patch tests
/// and diagnostics (not for hot loops). fallbacks (may be null) gets the number of particles
/// that used the linear (Randles-Libersky) weights.
std::vector<Eigen::Vector2d> quadratic_gradient(const ParticleSet& particles, const std::vector<double>& f,
                                                double h_m, KernelKind kernel, std::size_t* fallbacks = nullptr);

}  // namespace sphcut::sph
