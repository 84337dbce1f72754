#pragma once
// Stress of the rigid tool particles in the SPH sums. A rigid body has no volumetric strain, so
// tool particles get no density of their own to integrate (from the continuity sum it drifted
// without bound: -38..+97 GPa of EOS pressure in an AA7075 cut). Left at zero stress they would
// carry only half the contact pressure: a uniformly compressed block next to the tool would be
// pulled into it. So each tool particle takes the kernel-weighted (Shepard) mean normal stress of
// its material neighbours as an isotropic pressure: the wall pressure of Adami, Hu & Adams (2012)
// for a wall at constant velocity. Shear is left to the material's own stress, as before:
// extrapolating it too (measured) makes the rigid wall do work the ledger cannot see (sheared-layer
// test: energy imbalance 8.4 % against 3.4 % with the pressure only).
#include <cstddef>
#include <cstdint>

#include "core/sph/neighbour_grid.hpp"
#include "core/sph/solver_options.hpp"

namespace sphcut::sph {

/// Arrays in the grid's sorted order; kind[] holds ParticleKind values; t_* = sigma / rho^2 (the
/// momentum-equation stress terms, sigma = s - p I). For each kTool particle a, sets
/// t_xx[a] = t_yy[a] = -p_bar / rho_a^2 and t_xy[a] = 0, p_bar = -sum_b W_ab (sxx_b + syy_b) / 2 /
/// sum_b W_ab over the non-tool b within the support (zero when it has none). Non-tool entries
/// are only read.
void tool_boundary_stress(const NeighbourGrid& grid, std::size_t n, const double* x_m, const double* y_m,
                          const std::uint8_t* kind, const double* rho_kg_per_m3, KernelKind kernel, double h_m,
                          int threads, double* t_xx, double* t_yy, double* t_xy);

}  // namespace sphcut::sph
