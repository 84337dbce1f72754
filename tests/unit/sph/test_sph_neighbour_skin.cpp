// SolverOptions::neighbour_skin: cells one support + skin tall, sorted again only once a particle has
// moved half the skin since the last sort. What it must keep: every pair closer than 2h in the
// sums (so the physics is that of the sort-every-step solver, up to the order of the sums), a
// re-sort as soon as any particle has moved half the skin, and the same bits on 1 and 2 threads
// (test_sph_threads.cpp).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <cstdio>

#include "core/common/error.hpp"
#include "core/sph/solver.hpp"
#include "sph_test_blocks.hpp"
#include "tests/bench/cutting_bench_scene.hpp"

namespace sphcut::sph {
namespace {

// An elastic block flying at 300 m/s with random velocities on top: in 3000 steps it crosses ~25 cells,
// so the stale cells between sorts are exercised many times. A pair dropped from the sums would move
// the state by O(1) of its change; the skin solver must track the every-step solver to round-off.
TEST(NeighbourSkin, FlyingBlockMatchesTheSolverThatSortsEveryStep) {
  for (const PairPrecision precision : {PairPrecision::kDouble, PairPrecision::kFloat}) {
    const double dx = 1e-5, rho0 = 2700;
    const Material mat = testing::elastic_material(70e9, 0.33, rho0);
    ParticleSet p;
    testing::add_block(p, 20, 12, dx, 0.0, 0.0, rho0, ParticleKind::kWorkpiece);
    testing::set_random_velocities(p, 5, 20.0, 300.0, -150.0);
    SolverOptions every;
    every.threads = 1;
    every.pair_precision = precision;
    every.neighbour_skin = 0;
    SolverOptions skin = every;
    skin.neighbour_skin = 0.1;
    Solver a(p, mat, every, dx), b(p, mat, skin, dx);
    double travel = 0;
    for (int k = 0; k < 3000; ++k) {
      travel += 300.0 * a.step();
      b.step();
    }
    // same particles in possibly different sorted places: compare by id
    const ParticleSet &pa = a.particles(), &pb = b.particles();
    std::vector<std::size_t> place(pb.size());
    for (std::size_t i = 0; i < pb.size(); ++i) place[std::size_t(pb.id[i])] = i;
    double dpos = 0, dstress = 0, stress = 0;
    for (std::size_t i = 0; i < pa.size(); ++i) {
      const std::size_t j = place[std::size_t(pa.id[i])];
      dpos = std::max(dpos, std::hypot(pa.x_m[i] - pb.x_m[j], pa.y_m[i] - pb.y_m[j]));
      dstress = std::max(dstress, std::abs(pa.sxy_pa[i] - pb.sxy_pa[j]));
      stress = std::max(stress, std::abs(pa.sxy_pa[i]));
    }
    std::printf("%s: travel %.1f dx, %ld of %ld steps sorted, max position difference %.1e dx, "
                "max shear stress difference %.1e of %.2e Pa\n",
                precision == PairPrecision::kFloat ? "float" : "double", travel / dx, b.cell_sorts(), b.steps(),
                dpos / dx, dstress, stress);
    ASSERT_GT(travel, 10 * 2.6 * dx) << "the block crossed many cells";
    EXPECT_LT(b.cell_sorts(), b.steps() / 3) << "the skin saves sorts";
    EXPECT_GT(b.cell_sorts(), 10) << "and sorts again as the block moves";
    EXPECT_EQ(a.cell_sorts(), a.steps());
    EXPECT_GT(stress, 1e6) << "stresses built up (the pair terms were exercised)";
    // float: positions relative to the centre of the last sort's grid, a different origin from the
    // every-step solver's, so the two float runs round differently (measured 1.8e-4 of the stress)
    const double tol = precision == PairPrecision::kFloat ? 1e-3 : 1e-8;
    EXPECT_LT(dpos, tol * dx);
    EXPECT_LT(dstress, tol * stress);
  }
}

// The sort is redone exactly when some particle has moved half the skin (skin 0.1 of 2h here).
TEST(NeighbourSkin, SortsAgainOnceAParticleHasMovedHalfTheSkin) {
  const double dx = 1e-5, rho0 = 2700;
  const Material mat = testing::elastic_material(70e9, 0.33, rho0);
  ParticleSet p;
  testing::add_block(p, 10, 8, dx, 0.0, 0.0, rho0, ParticleKind::kWorkpiece);
  SolverOptions opt;
  opt.threads = 1;
  opt.neighbour_skin = 0.1;
  Solver s(std::move(p), mat, opt, dx);
  const double half_skin = 0.5 * 0.1 * 2.0 * opt.h_over_dx * dx;
  for (int k = 0; k < 5; ++k) s.step();
  EXPECT_EQ(s.cell_sorts(), 1) << "a block at rest is sorted once";
  s.particles().x_m[17] += 0.9 * half_skin;
  s.step();
  EXPECT_EQ(s.cell_sorts(), 1) << "0.9 of half the skin: the cells still hold every pair";
  s.particles().y_m[42] -= 1.1 * half_skin;
  s.step();
  EXPECT_EQ(s.cell_sorts(), 2) << "1.1 of half the skin: sorted again";
  s.step();
  EXPECT_EQ(s.cell_sorts(), 2) << "measured from the new sort";
}

// The cutting benchmark scene (tool particles in contact): the tool force and the energy ledger of
// 300 steps (SKIN_STEPS overrides) agree with the every-step sort to round-off, with ~30x fewer sorts.
TEST(NeighbourSkin, CuttingSceneToolForceMatchesTheEveryStepSort) {
  const int kSteps = std::getenv("SKIN_STEPS") ? std::atoi(std::getenv("SKIN_STEPS")) : 300;
  for (const PairPrecision precision : {PairPrecision::kDouble, PairPrecision::kFloat}) {
    SolverOptions every, skin;
    every.neighbour_skin = 0;
    skin.neighbour_skin = 0.02;
    Solver a = sphcut::bench::make_cutting_bench_solver(1, false, precision, every);
    Solver b = sphcut::bench::make_cutting_bench_solver(1, false, precision, skin);
    const long sorts0 = b.cell_sorts();
    Eigen::Vector2d fa(0, 0), fb(0, 0);
    for (int k = 0; k < kSteps; ++k) {
      a.step();
      b.step();
      fa += a.tool_force_n_per_m();
      fb += b.tool_force_n_per_m();
    }
    const double rel = (fa - fb).norm() / fa.norm();
    const EnergyLedger ea = a.energy(), eb = b.energy();
    std::printf("%s: tool force of %d steps, skin 0.02 vs every-step sort: %.1e relative, %ld sorts; "
                "ledger: work %.6e / %.6e, contact %.6e / %.6e, imbalance %.3e / %.3e\n",
                precision == PairPrecision::kFloat ? "float" : "double", kSteps, rel, b.cell_sorts() - sorts0,
                ea.external_work_j_per_m, eb.external_work_j_per_m, ea.contact_j_per_m, eb.contact_j_per_m,
                ea.imbalance, eb.imbalance);
    EXPECT_NEAR(eb.imbalance, ea.imbalance, 1e-6) << "the ledger closes as well";
    EXPECT_GT(std::abs(fa.x()), 1e3 * 300) << "the tool is cutting";
    EXPECT_LT(rel, precision == PairPrecision::kFloat ? 1e-5 : 1e-9);
    EXPECT_LT(b.cell_sorts() - sorts0, kSteps / 5);
  }
}

TEST(NeighbourSkin, OutOfRangeSkinIsRefusedByName) {
  SolverOptions o;
  o.neighbour_skin = 0.6;
  try {
    validate(o);
    FAIL() << "skin 0.6 accepted";
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("solver.neighbour_skin"), std::string::npos) << e.what();
  }
  o.neighbour_skin = -0.1;
  EXPECT_THROW(validate(o), InvalidArgument);
}

}  // namespace
}  // namespace sphcut::sph
