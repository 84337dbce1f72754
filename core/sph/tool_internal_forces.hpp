#pragma once
// The forces the rigid tool's own particles exert on each other. The fused pass sums a tool
// particle's pairs with every neighbour, other tool particles included; those pairs are internal
// to the rigid tool and cancel in its total force, but not in a part of it: where the borrowed
// material stress (tool_boundary.hpp) differs from one face to the next, the faces push on each
// other. In an AA7075 cut at 250 um and 9 particles per feed that moved ~40 N/mm of cutting force
// from the rake face onto the clearance face of the per-face split (core/sph/cutting/README.md,
// session 17). So the split by force group takes these pairs back out.
#include <Eigen/Core>

#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/sph/neighbour_grid.hpp"
#include "core/sph/solver_options.hpp"

namespace sphcut::sph {

/// Arrays in the grid's sorted order, as the fused pass read them: positions, mass, kind, id,
/// the momentum stress terms c = (sigma/rho^2) B and the artificial stress r (null: off).
/// Viscosity is left out: the tool's particles share one velocity, so it is zero between them.
struct ToolPairTerms {
  const double *x_m, *y_m, *mass;
  const std::uint8_t* kind;
  const std::int32_t* id;
  const double *cxx, *cxy, *cyx, *cyy;
  const double *rxx = nullptr, *rxy = nullptr, *ryy = nullptr;
  int artificial_stress_n = 4;
  bool artificial_stress_closing = false;  ///< ArtificialStressForm::kClosingPairs
  double inv_w_dx = 0;                     ///< 1 / W(dx), the artificial stress's reference
};

/// Sets by_group[g] (N/m) to the force that the tool particles of group g (group_of_id by id;
/// ids beyond it are group 0) take from the tool particles of the other groups, in the fused
/// pass's pair form. Pairs within one group cancel in it and are skipped, and so are pairs of two
/// stress-free particles (out of the material's reach). Each cross pair is evaluated once and
/// booked with opposite signs, so the groups' entries sum to zero. With
/// SolverOptions::second_order_gradient the stress terms come from the quadratic pass instead
/// (c is zero here): its tool pairs stay in the groups' forces.
void cross_group_tool_forces(const NeighbourGrid& grid, std::size_t n, const ToolPairTerms& in,
                             const std::vector<std::uint8_t>& group_of_id, KernelKind kernel, double h_m,
                             std::vector<Eigen::Vector2d>& by_group);

}  // namespace sphcut::sph
