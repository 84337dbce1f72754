#pragma once
// Randles-Libersky gradient correction: B_a = M_a^-1 with M_a = sum_b V_b (x_b - x_a) (x) grad_a W_ab,
// so that sum_b V_b (f_b - f_a) B_a grad_a W_ab is exact for linear f, free surface included.
// M is symmetric for radial kernels, so B is stored as (xx, xy, yy). Near-singular M (isolated
// particles, thin filaments) falls back to the identity: plain SPH there.
#include <cstddef>
#include <cstdint>

#include "core/sph/neighbour_grid.hpp"
#include "core/sph/balanced_blocks.hpp"
#include "core/sph/solver_options.hpp"

namespace sphcut::sph {

/// Computes B for the n sorted particles. skip_mask (may be null): particles with a non-zero
/// entry get the identity (rigid tool particles). |det M| < min_det also gives the identity.
/// Returns how many particles fell back to the identity for a near-singular M. balance (may be
/// null): the thread split, kept between calls (balanced_blocks.hpp); null: equal blocks.
std::size_t renormalisation_matrices(const NeighbourGrid& grid, const double* x_m, const double* y_m,
                                     const double* volume_m2, std::size_t n, KernelKind kernel, double h_m,
                                     double min_det, const std::uint8_t* skip_mask, double* bxx, double* bxy,
                                     double* byy, int threads, BalancedBlocks* balance = nullptr);

/// The same from float positions (relative to a per-step origin) and volumes: float pair terms
/// and lane sums (SolverOptions::pair_precision = kFloat); det M and B in double. rows (may be
/// null; else 3 n entries): the padded, x-trimmed candidate rows of every particle (skipped ones
/// included), the fused pass's own, handed on (PassInputsT::rows) so that it need not redo them.
/// trim_x, trim_support_m (SolverOptions::neighbour_skin): the positions that ordered the rows and
/// the trims' half-width; null / 0: x_m and 2h.
std::size_t renormalisation_matrices(const NeighbourGrid& grid, const float* x_m, const float* y_m,
                                     const float* volume_m2, std::size_t n, KernelKind kernel, double h_m,
                                     double min_det, const std::uint8_t* skip_mask, double* bxx, double* bxy,
                                     double* byy, int threads, IndexRange* rows = nullptr,
                                     BalancedBlocks* balance = nullptr, const float* trim_x = nullptr,
                                     double trim_support_m = 0);

}  // namespace sphcut::sph
