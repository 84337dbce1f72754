// The tool force split by group (Solver::set_tool_force_groups, the per-face split of a cut) is
// what the material exerts on each group. The fused pass also sums the tool particles' pairs with
// each other; those cancel in the rigid tool's total but push one group against the next wherever
// the borrowed material stress differs between them (tool_internal_forces.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <tuple>
#include <vector>

#include "core/sph/solver.hpp"
#include "sph_test_blocks.hpp"

namespace sphcut::sph {
namespace {

struct SplitForces {
  Eigen::Vector2d total, near, far;  // N/m: the whole tool, its rows within the kernel's reach, the rest
};

// An elastic block, compressed or stretched 1 % (uniform pressure or tension, which brings in the
// artificial stress), resting on a flat tool plate 8 rows thick
// that overhangs it by 5 spacings each side. With h = 1.3 dx the kernel reaches 2.6 dx: only the
// plate's top two rows have material neighbours (and a borrowed pressure). Group 0: the top three
// rows; group 1: the five below, which no material particle reaches.
SplitForces loaded_plate_split(PairPrecision precision, double volumetric_strain) {
  const Material mat = testing::elastic_material(70e9, 0.33, 2700);
  const double dx = 1e-5, rho = mat.density_kg_m3;
  ParticleSet p;
  testing::add_block(p, 20, 10, dx, 0.0, 0.0, rho * (1 - volumetric_strain), ParticleKind::kWorkpiece);
  const std::size_t n_block = p.size();
  testing::add_block(p, 30, 8, dx, -5 * dx, -8 * dx, rho, ParticleKind::kTool);
  for (std::size_t i = 0; i < n_block; ++i) p.mass_kg_per_m[i] = rho * dx * dx;  // denser (or lighter), same mass
  std::vector<std::uint8_t> group(p.size(), 0);
  for (std::size_t i = n_block; i < p.size(); ++i) group[std::size_t(p.id[i])] = p.y_m[i] < -3.5 * dx ? 1 : 0;
  SolverOptions opt;
  opt.threads = 1;
  opt.pair_precision = precision;
  Solver s(std::move(p), mat, opt, dx);
  s.set_tool_force_groups(group, 2);
  s.step();
  return {s.tool_force_n_per_m(), s.tool_force_by_group_n_per_m()[0], s.tool_force_by_group_n_per_m()[1]};
}

class ToolForceGroups : public ::testing::TestWithParam<std::tuple<PairPrecision, double>> {};

TEST_P(ToolForceGroups, RowsTheMaterialDoesNotReachCarryNoForce) {
  const auto [precision, strain] = GetParam();
  const SplitForces f = loaded_plate_split(precision, strain);
  std::printf("total (%.4g, %.4g), near rows (%.4g, %.4g), far rows (%.4g, %.4g) N/m\n", f.total.x(), f.total.y(),
              f.near.x(), f.near.y(), f.far.x(), f.far.y());
  // the block pushes the plate down (compressed) or pulls it up: about p x the contact length
  // (0.7 GPa x 0.2 mm)
  ASSERT_GT(std::abs(f.total.y()), 1e5);
  ASSERT_EQ(f.total.y() < 0, strain < 0);
  // the groups partition the tool force
  EXPECT_NEAR((f.near + f.far - f.total).norm(), 0.0, 1e-9 * f.total.norm());
  // and the rows out of the material's reach take none of it. Before the tool's own pairs were
  // taken out the near rows' borrowed stress pushed them with 3.9 % of the load (5234 of 135523
  // N/m compressed). Float sums: to 1e-5.
  const double tol = precision == PairPrecision::kFloat ? 1e-5 : 1e-10;
  EXPECT_LT(f.far.norm(), tol * f.total.norm());
  EXPECT_NEAR((f.near - f.total).norm(), 0.0, tol * f.total.norm());
}

INSTANTIATE_TEST_SUITE_P(PrecisionAndStrain, ToolForceGroups,
                         ::testing::Combine(::testing::Values(PairPrecision::kDouble, PairPrecision::kFloat),
                                            ::testing::Values(-0.01, 0.01)));

}  // namespace
}  // namespace sphcut::sph
