#pragma once
// Stress of the rigid tool particles in the SPH sums. A rigid body has no volumetric strain, so
// tool particles get no density of their own to integrate (from the continuity sum it drifted
// without bound: -38..+97 GPa of EOS pressure in an AA7075 cut). Left at zero stress they would
// carry only half the contact pressure: a uniformly compressed block next to the tool would be
// pulled into it. So each tool particle takes the kernel-weighted (Shepard) mean normal stress of
// its material neighbours as an isotropic pressure: the wall pressure of Adami, Hu & Adams (2012)
// for a wall at constant velocity. Shear: with the tool's shear at zero (with_shear false) the wall
// transmits ~0.55 of the shear flow stress of a layer it drags (it slips; tests/unit/sph/cutting/
// test_tool_wall_shear.cpp), which caps the rake-face friction of the chip near k/2; with_shear
// (SolverOptions::tool_shear_from_material) the tool particles carry the Shepard mean shear stress
// too: a sticking wall (traction 0.90-0.92 k). Neither reproduces the seed's AA7075 triple
// (core/sph/cutting/README.md), so the choice is an option; the sticking wall is the default since
// session 12 (the slipping wall's friction falls with resolution).
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/sph/neighbour_grid.hpp"
#include "core/sph/solver_options.hpp"

namespace sphcut::sph {

/// Velocities and masses for the contact-power sums of tool_boundary_stress, and where they go:
/// g_ij[a] = sum_b m_b (v_a - v_b)_i (grad_a W_ab)_j over the non-tool b of each kTool particle a.
struct ToolMotionSums {
  const double *vx, *vy, *mass;
  double *g_xx, *g_xy, *g_yx, *g_yy;
};

/// Arrays in the grid's sorted order; kind[] holds ParticleKind values; t_* = sigma / rho^2 (the
/// momentum-equation stress terms, sigma = s - p I). For each kTool particle a, sets
/// t_xx[a] = t_yy[a] = -p_bar / rho_a^2 and t_xy[a] = s_bar / rho_a^2 (0 without with_shear),
/// p_bar = -sum_b W_ab (sxx_b + syy_b) / 2 / sum_b W_ab and s_bar = sum_b W_ab sxy_b / sum_b W_ab
/// over the non-tool b within the support (zero when it has none). Non-tool entries are only read.
/// motion (may be null): also the sums tool_contact_power takes, in the same neighbour loop.
/// tools: the kTool particles' indices, ascending (the loops run over them only).
void tool_boundary_stress(const NeighbourGrid& grid, const std::vector<std::uint32_t>& tools,
                          const double* x_m, const double* y_m, const std::uint8_t* kind,
                          const double* rho_kg_per_m3, KernelKind kernel, double h_m, int threads,
                          bool with_shear, double* t_xx, double* t_yy, double* t_xy,
                          const ToolMotionSums* motion = nullptr);

/// Power (W/m) the tool particles' stress terms take out of the material beyond the tool's own
/// work: sum over kTool a and non-tool b of m_a m_b (v_a - v_b) . (C_a grad_a W_ab), C = the
/// corrected stress term of the momentum equation, as sum_a m_a C_a : G_a with the sums G of
/// tool_boundary_stress (one neighbour loop for both). With tool stress from the material the tool
/// stores no energy of its own, so this is the energy the contact dissipates (rake-face friction
/// and the wall's normal work); the ledger books it as contact dissipation (negated).
/// n: all particles; tools: the kTool ones, ascending. Summed by the chunks of chunked_sums.hpp, so
/// the bits are those of a loop over every particle.
double tool_contact_power(std::size_t n, const std::vector<std::uint32_t>& tools, const double* mass,
                          const double* c_xx, const double* c_xy, const double* c_yx, const double* c_yy,
                          const ToolMotionSums& sums);

}  // namespace sphcut::sph
