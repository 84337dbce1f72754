// Heat across the tool surface (SolverOptions::tool_heat_capacity_ratio, tool_conductivity_ratio):
// a hot rigid tool block against a cold workpiece block, both at rest, pure conduction.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/common/error.hpp"
#include "core/sph/solver.hpp"
#include "sph_test_blocks.hpp"

namespace sphcut::sph {
namespace {

constexpr double kDx = 0.01, kRho = 1.0, kCp = 1.0, kK = 0.05, kToolHot = 400, kWorkCold = 300;

// 60 x 4 rows: x < 0 the tool (kTool, at rest), x > 0 the workpiece (kFixed: conducts, never moves).
Solver contact_solver(double k_ratio, double c_ratio) {
  const Material mat = testing::conducting_material(kRho, kCp, kK);
  ParticleSet p;
  testing::add_block(p, 30, 4, kDx, -30 * kDx + 0.5 * kDx, 0.0, kRho, ParticleKind::kTool);
  testing::add_block(p, 30, 4, kDx, 0.5 * kDx, 0.0, kRho, ParticleKind::kFixed);
  for (double x : p.x_m) p.temperature_k.push_back(x < 0 ? kToolHot : kWorkCold);
  SolverOptions opt;
  opt.heat_conduction = true;
  opt.threads = 1;
  opt.tool_conductivity_ratio = k_ratio;
  opt.tool_heat_capacity_ratio = c_ratio;
  return Solver(std::move(p), mat, opt, kDx);
}

// Heat content, relative units: sum of V rho c_p T, the tool's rho c_p being c_ratio times the material's.
double heat(const ParticleSet& p, double c_ratio) {
  double q = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    q += (p.kind[i] == static_cast<std::uint8_t>(ParticleKind::kTool) ? c_ratio : 1.0) * p.temperature_k[i];
  return q;
}

// Two semi-infinite bodies brought into contact: the surface takes T_c = (e1 T1 + e2 T2) / (e1 + e2),
// e = sqrt(k rho c_p) (the effusivity), and each side relaxes to it as erf(|x| / (2 sqrt(alpha t))).
TEST(ToolHeat, AWarmingToolMeetsTheWorkpieceAtTheEffusivityWeightedTemperature) {
  const double k_ratio = 0.65, c_ratio = 1.2;  // about carbide against an aluminium alloy
  Solver solver = contact_solver(k_ratio, c_ratio);
  const double q0 = heat(solver.particles(), c_ratio);
  while (solver.time_s() < 0.1) solver.step();
  const ParticleSet& s = solver.particles();
  const double e_tool = std::sqrt(k_ratio * c_ratio), e_work = 1.0;
  const double t_contact = (e_tool * kToolHot + e_work * kWorkCold) / (e_tool + e_work);
  const double alpha_work = kK / (kRho * kCp), alpha_tool = alpha_work * k_ratio / c_ratio,
               t = solver.time_s();
  double worst = 0, moved = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const double x = s.x_m[i];
    const bool tool = s.kind[i] == static_cast<std::uint8_t>(ParticleKind::kTool);
    EXPECT_EQ(tool, x < 0);
    const double far = tool ? kToolHot : kWorkCold;
    moved = std::max(moved, std::abs(s.temperature_k[i] - far));
    if (std::abs(x) > 12 * kDx) continue;
    const double alpha = tool ? alpha_tool : alpha_work;
    const double exact = t_contact + (far - t_contact) * std::erf(std::abs(x) / (2.0 * std::sqrt(alpha * t)));
    worst = std::max(worst, std::abs(s.temperature_k[i] - exact));
  }
  const double dq = heat(s, c_ratio) - q0;
  std::printf(
      "tool heat: T_c %.1f K, sqrt(alpha t) %.2f / %.2f dx, worst %.2f K, heat change %.3g of %.3g moved\n",
      t_contact, std::sqrt(alpha_tool * t) / kDx, std::sqrt(alpha_work * t) / kDx, worst, dq, moved * 120);
  EXPECT_GT(moved, 0.3 * (kToolHot - t_contact));  // the tool did cool
  EXPECT_LT(worst, 0.03 * (kToolHot - kWorkCold));
  EXPECT_LT(std::abs(dq), 1e-5 * moved * 120);  // what one side loses the other gains
}

// The default tool keeps its temperature, a heat sink: the workpiece relaxes to the tool's temperature
// as from a held surface at the tool's outer row (x = -dx/2), where a sink's temperature is imposed.
TEST(ToolHeat, ASinkToolKeepsItsTemperature) {
  Solver solver = contact_solver(1.0, 0.0);
  while (solver.time_s() < 0.1) solver.step();
  const ParticleSet& s = solver.particles();
  const double alpha = kK / (kRho * kCp), t = solver.time_s();
  double worst = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.kind[i] == static_cast<std::uint8_t>(ParticleKind::kTool)) {
      EXPECT_EQ(s.temperature_k[i], kToolHot);
      continue;
    }
    if (s.x_m[i] > 12 * kDx) continue;
    const double exact =
        kToolHot + (kWorkCold - kToolHot) * std::erf((s.x_m[i] + 0.5 * kDx) / (2.0 * std::sqrt(alpha * t)));
    worst = std::max(worst, std::abs(s.temperature_k[i] - exact));
  }
  std::printf("sink tool: worst %.2f K\n", worst);
  EXPECT_LT(worst, 0.05 * (kToolHot - kWorkCold));
}

// An insulated tool (conductivity ratio 0) passes no heat either way.
TEST(ToolHeat, AnInsulatedToolPassesNoHeat) {
  Solver solver = contact_solver(0.0, 1.0);
  while (solver.time_s() < 0.05) solver.step();
  for (std::size_t i = 0; i < solver.particles().size(); ++i)
    EXPECT_EQ(solver.particles().temperature_k[i], solver.particles().x_m[i] < 0 ? kToolHot : kWorkCold) << i;
}

TEST(ToolHeat, TheRatiosAreValidated) {
  SolverOptions opt;
  opt.tool_heat_capacity_ratio = -1;
  EXPECT_THROW(validate(opt), InvalidArgument);
  opt.tool_heat_capacity_ratio = 1;
  opt.tool_conductivity_ratio = 101;
  EXPECT_THROW(validate(opt), InvalidArgument);
}

}  // namespace
}  // namespace sphcut::sph
