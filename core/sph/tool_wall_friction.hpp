#pragma once
// A Coulomb bound on the traction of the tool particles' wall (SolverOptions::tool_stress_from_
// material). The sticking wall carries whatever shear the material next to it has, pressed or
// not: a layer of workpiece particles rides on the clearance face and drags the tool with a
// force that falls with the particle spacing (31-32 % of Fc at 6 particles per feed, AA7075;
// core/sph/cutting/README.md, sessions 14-17).
//
// Per tool particle a with outward face normal n: the stress part of its pair forces on its
// material neighbours b, F = sum_b m_a m_b (C_a + C_b) grad_b W_ba, splits into N = F.n and
// T = F - N n. Where |T| > mu N every pair's tangential part is scaled by lambda = mu N / |T|
// (the particle slips); where N < 0 (the wall would pull) the pairs' normal parts go too (it lets
// go). The same factors scale the same parts of the pairs' relative velocity in b's velocity
// gradient and in the tool's contact-power sums, so that the pair's stress power and b's stress
// power stay equal (b's own stress) and the ledger books what the tool's borrowed stress takes
// as contact dissipation. Bounding the force alone makes energy (51-93 % imbalance in session
// 15's throw-away try). The artificial viscosity and artificial stress are left as they are:
// scaling them too let wall particles chatter (4-12 % imbalance in this session's tries).
#include <Eigen/Core>

#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/sph/neighbour_grid.hpp"
#include "core/sph/solver_options.hpp"

namespace sphcut::sph {

/// Arrays in the grid's sorted order, after the fused pass. Read: positions, evaluation-time
/// velocities, mass, volume m/rho, kind, id, the momentum stress terms c = (sigma/rho^2) B
/// (tool particles: the material's borrowed stress), and the B the velocity gradient used.
struct WallFrictionInputs {
  const double *x_m, *y_m, *vx, *vy, *mass, *volume;
  const std::uint8_t* kind;
  const std::int32_t* id;
  const double *cxx, *cxy, *cyx, *cyy;
  const double *bxx, *bxy, *byy;
};

/// What the bound corrects in place: accelerations and corrected velocity gradients (all
/// particles), and the tool particles' contact-power sums (tool_boundary.hpp, ToolMotionSums).
struct WallFrictionOutputs {
  double *ax, *ay, *lxx, *lxy, *lyx, *lyy;
  double *g_xx, *g_xy, *g_yx, *g_yy;
};

/// The wall's friction: the outward unit normal of each tool particle by id (zero: no bound on
/// that particle, a face left sticking) and the Coulomb coefficient mu >= 0 (0: frictionless);
/// mu_of_id, where it reaches an id, gives that particle its own coefficient, and +infinity
/// there means no Coulomb limit: the particle sticks where pressed and only lets go where it
/// would pull (no adhesion).
struct WallFriction {
  std::vector<Eigen::Vector2d> normal_of_id;
  double mu = 0;
  std::vector<double> mu_of_id;
};

/// What one evaluation's bound did.
struct WallFrictionStats {
  long slipping_particles = 0;  ///< tool particles whose traction was scaled (slip or let go)
  long released_particles = 0;  ///< of those, the ones that let go (N < 0)
};

/// Applies the bound to the tool particles that have a normal. Serial: only the wall's particles
/// and their neighbours are visited, and a material particle is written from several tool
/// particles.
WallFrictionStats bound_tool_wall_traction(const NeighbourGrid& grid, std::size_t n, const WallFrictionInputs& in,
                                           const WallFrictionOutputs& out, const WallFriction& wall, KernelKind kernel,
                                           double h_m);

}  // namespace sphcut::sph
