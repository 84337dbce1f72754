// Single physics terms against hand values: kernels, equation of state, artificial stress,
// neighbour grid; and heat conduction in a bar against the erfc solution.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <set>

#include "core/common/error.hpp"
#include "core/sph/artificial_stress.hpp"
#include "core/sph/equation_of_state.hpp"
#include "core/sph/kernel.hpp"
#include "core/sph/neighbour_grid.hpp"
#include "core/sph/solver.hpp"
#include "sph_test_blocks.hpp"

namespace sphcut::sph {
namespace {

// Both kernels integrate to one over the plane and vanish at and beyond 2h; F = W'/r matches a
// finite difference of W.
TEST(Kernel, NormalisedCompactAndConsistentGradient) {
  const double h = 1e-3;
  for (KernelKind kind : {KernelKind::kWendlandC2, KernelKind::kCubicSpline}) {
    double integral = 0;
    const int steps = 20000;
    for (int k = 0; k < steps; ++k) {
      const double r = (k + 0.5) * 2.0 * h / steps;
      integral += kernel_value(kind, h, r) * 2.0 * std::numbers::pi * r * (2.0 * h / steps);
    }
    EXPECT_NEAR(integral, 1.0, 1e-6);
    EXPECT_DOUBLE_EQ(kernel_value(kind, h, 2.0 * h), 0.0);
    EXPECT_DOUBLE_EQ(kernel_value(kind, h, 3.0 * h), 0.0);
    for (double q : {0.3, 0.9, 1.1, 1.7}) {
      double w, f;
      if (kind == KernelKind::kWendlandC2) WendlandC2Kernel(h).eval(q * h, w, f);
      else CubicSplineKernel(h).eval(q * h, w, f);
      const double dr = 1e-9;
      const double dw = (kernel_value(kind, h, q * h + dr) - kernel_value(kind, h, q * h - dr)) / (2 * dr);
      EXPECT_NEAR(f * q * h, dw, 1e-5 * std::abs(dw));
    }
  }
}

TEST(EquationOfState, LinearAndMieGruneisen) {
  Material m = find_material("Al6061-T6");
  EquationOfState lin = EquationOfState::from(m);
  const double k = m.bulk_modulus_pa();
  EXPECT_NEAR(lin.pressure_pa(1.01 * m.density_kg_m3, 293), 0.01 * k, 1e-6 * k);
  EXPECT_NEAR(lin.pressure_pa(0.99 * m.density_kg_m3, 293), -0.01 * k, 1e-6 * k);
  // strain energy of a 1 % compression: K mu^2 / (2 rho0) per kg to second order
  EXPECT_NEAR(lin.volumetric_energy_j_per_kg(1.01 * m.density_kg_m3), k * 1e-4 / (2 * m.density_kg_m3),
              0.02 * k * 1e-4 / (2 * m.density_kg_m3));
  m.eos = EosKind::kMieGruneisen;
  EquationOfState mg = EquationOfState::from(m);
  // small compression at room temperature: the Hugoniot reduces to K mu
  EXPECT_NEAR(mg.pressure_pa(1.001 * m.density_kg_m3, m.jc.tr_k), 0.001 * k, 0.01 * 0.001 * k);
  // stiffer than linear at large compression (s > 1), and heating adds gamma0 rho0 cp dT
  EXPECT_GT(mg.pressure_pa(1.2 * m.density_kg_m3, m.jc.tr_k), lin.pressure_pa(1.2 * m.density_kg_m3, m.jc.tr_k));
  EXPECT_NEAR(mg.pressure_pa(m.density_kg_m3, m.jc.tr_k + 100) , m.mg_gamma0 * m.density_kg_m3 * m.cp_j_per_kg_k * 100,
              1.0);
}

// Spall cutoff: the pressure holds at -p_c below rho_c = rho0 (1 - p_c / K), compression is
// untouched, and the ledger's volumetric energy stays the integral of p / rho^2 across rho_c
// (dE/drho = p / rho^2 on both sides, continuous at rho_c), so the cutoff makes no energy.
TEST(EquationOfState, TensionCutoffHoldsThePressureAndKeepsTheEnergyIntegral) {
  Material m = find_material("AA7075-T6");
  const double k = m.bulk_modulus_pa(), rho0 = m.density_kg_m3, pc = 1.5e9;
  const EquationOfState none = EquationOfState::from(m), cut = EquationOfState::from(m, pc);
  const double rho_c = rho0 * (1 - pc / k);
  for (double r : {1.05, 1.0, 0.999, 0.99}) {  // above rho_c (0.979 rho0): the same bits
    EXPECT_EQ(cut.pressure_pa(r * rho0, 293), none.pressure_pa(r * rho0, 293));
    EXPECT_EQ(cut.volumetric_energy_j_per_kg(r * rho0), none.volumetric_energy_j_per_kg(r * rho0));
  }
  for (double r : {0.97, 0.9, 0.5, 0.4}) {
    EXPECT_DOUBLE_EQ(cut.pressure_pa(r * rho0, 293), -pc);
    EXPECT_LT(none.pressure_pa(r * rho0, 293), -pc);  // the uncut law pulls harder (-0.6 K at 0.4)
  }
  EXPECT_NEAR(cut.volumetric_energy_j_per_kg(rho_c * (1 - 1e-12)), cut.volumetric_energy_j_per_kg(rho_c * (1 + 1e-12)),
              1e-9 * cut.volumetric_energy_j_per_kg(rho_c));
  for (double r : {0.995, 0.98, 0.97, 0.8, 0.45}) {
    const double rho = r * rho0, d = 1e-7 * rho;
    const double de = (cut.volumetric_energy_j_per_kg(rho + d) - cut.volumetric_energy_j_per_kg(rho - d)) / (2 * d);
    const double p = cut.pressure_pa(rho, 293);
    EXPECT_NEAR(de, p / (rho * rho), 1e-5 * std::abs(p) / (rho * rho)) << "rho/rho0 " << r;
  }
  // the void floor, where particles stop dilating (leapfrog_update.hpp), is rho_c; none without a cutoff
  EXPECT_DOUBLE_EQ(cut.void_floor_kg_m3(), rho_c);
  EXPECT_NEAR(cut.pressure_pa(cut.void_floor_kg_m3(), 293), -pc, 1e-9 * pc);
  EXPECT_EQ(none.void_floor_kg_m3(), 0.0);
  m.eos = EosKind::kMieGruneisen;  // the expanded branch is held the same way, compression is not
  const EquationOfState mg = EquationOfState::from(m, pc);
  EXPECT_DOUBLE_EQ(mg.pressure_pa(0.5 * rho0, m.jc.tr_k), -pc);
  EXPECT_EQ(mg.pressure_pa(1.1 * rho0, m.jc.tr_k), EquationOfState::from(m).pressure_pa(1.1 * rho0, m.jc.tr_k));
}

TEST(ArtificialStress, OnlyTensilePrincipalStressesRotatedBack) {
  double rxx, ryy, rxy;
  artificial_stress(100.0, 0.0, 0.0, 2.0, 0.3, rxx, ryy, rxy);  // uniaxial tension along x
  EXPECT_NEAR(rxx, -0.3 * 100.0 / 4.0, 1e-12);
  EXPECT_NEAR(ryy, 0.0, 1e-12);
  EXPECT_NEAR(rxy, 0.0, 1e-12);
  artificial_stress(-100.0, -50.0, 0.0, 1.0, 0.3, rxx, ryy, rxy);  // compression: nothing
  EXPECT_EQ(rxx, 0.0);
  EXPECT_EQ(ryy, 0.0);
  artificial_stress(0.0, 0.0, 80.0, 1.0, 0.3, rxx, ryy, rxy);  // pure shear: tension +80 at 45 deg
  EXPECT_NEAR(rxx, -0.3 * 80.0 / 2.0, 1e-12);
  EXPECT_NEAR(ryy, -0.3 * 80.0 / 2.0, 1e-12);
  EXPECT_NEAR(rxy, -0.3 * 80.0 / 2.0, 1e-12);
}

// Every pair closer than the support appears in a particle's candidate rows.
TEST(NeighbourGrid, CandidatesContainAllNeighbours) {
  ParticleSet p;
  testing::add_block(p, 17, 11, 1.0, 0.0, 0.0, 1.0, ParticleKind::kWorkpiece);
  for (std::size_t i = 0; i < p.size(); ++i) p.x_m[i] += 0.3 * std::sin(3.0 * i);
  NeighbourGrid grid;
  const double support = 2.6;
  grid.build(p.x_m.data(), p.y_m.data(), p.size(), support);
  const auto& order = grid.order();
  std::set<int> seen(order.begin(), order.end());
  ASSERT_EQ(seen.size(), p.size());
  for (std::size_t a = 0; a < p.size(); ++a) {
    IndexRange rows[3];
    grid.rows(a, rows);
    std::set<int> cand;
    for (const auto& r : rows)
      for (int b = r.begin; b < r.end; ++b) cand.insert(order[b]);
    const int ia = order[a];
    for (std::size_t j = 0; j < p.size(); ++j) {
      if (std::hypot(p.x_m[ia] - p.x_m[j], p.y_m[ia] - p.y_m[j]) < support) {
        EXPECT_TRUE(cand.count(static_cast<int>(j))) << ia << " misses " << j;
      }
    }
  }
}

// A blown-up run (NaN position) is a NumericalFailure, not an out-of-range cell index.
TEST(NeighbourGrid, NonFinitePositionIsANumericalFailure) {
  ParticleSet p;
  testing::add_block(p, 5, 5, 1.0, 0.0, 0.0, 1.0, ParticleKind::kWorkpiece);
  for (double bad : {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
    auto x = p.x_m, y = p.y_m;
    x[7] = bad;  // min/max alone would skip a NaN here
    NeighbourGrid grid;
    EXPECT_THROW(grid.build(x.data(), y.data(), p.size(), 2.6), NumericalFailure) << bad;
    y[3] = bad;
    x[7] = 0.5;
    EXPECT_THROW(grid.build(x.data(), y.data(), p.size(), 2.6), NumericalFailure) << bad;
  }
}

// A clamped 60 x 4 bar, hot left half, cold right half: pure conduction, T follows
// T0 + (T1 - T0)/2 erfc(x / (2 sqrt(alpha t))) away from the ends.
TEST(HeatConduction, BarFollowsErfcSolution) {
  const double dx = 0.01, rho = 1.0, cp = 1.0, k = 0.05, t_hot = 400, t_cold = 300;
  const Material mat = testing::conducting_material(rho, cp, k);
  ParticleSet p;
  testing::add_block(p, 60, 4, dx, -30 * dx + 0.5 * dx, 0.0, rho, ParticleKind::kFixed);
  for (double x : p.x_m) p.temperature_k.push_back(x < 0 ? t_hot : t_cold);
  SolverOptions opt;
  opt.heat_conduction = true;
  opt.threads = 1;
  Solver solver(std::move(p), mat, opt, dx);
  while (solver.time_s() < 0.1) solver.step();
  const double alpha = k / (rho * cp), t = solver.time_s();
  const ParticleSet& s = solver.particles();
  double worst = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (std::abs(s.x_m[i]) > 12 * dx) continue;
    const double exact = t_cold + 0.5 * (t_hot - t_cold) * std::erfc(s.x_m[i] / (2.0 * std::sqrt(alpha * t)));
    worst = std::max(worst, std::abs(s.temperature_k[i] - exact));
  }
  std::printf("conduction: sqrt(alpha t) = %.2f dx, worst error %.2f K of %.0f K\n", std::sqrt(alpha * t) / dx, worst,
              t_hot - t_cold);
  EXPECT_LT(worst, 0.03 * (t_hot - t_cold));
}

}  // namespace
}  // namespace sphcut::sph
