// The tool's thermal boundary (OrthogonalSpec::tool_thermal): its validation, the carbide's
// ratios and layers by hand, and a coarse cut in which the carbide tool warms and the others do not.
#include <gtest/gtest.h>

#include <cmath>

#include "core/common/error.hpp"
#include "core/sph/cutting/orthogonal_run.hpp"
#include "tests/unit/sph/cutting/seed_cut_spec.hpp"

namespace sphcut::sph {
namespace {

TEST(ToolThermal, BadModesAndThePenaltyContactAreRefusedNamingTheField) {
  OrthogonalSpec s = test::seed_cut_spec(50, 4);
  s.tool_thermal = "copper";
  try {
    validate(s);
    FAIL() << "accepted";
  } catch (const InvalidArgument& e) {
    EXPECT_EQ(e.field(), "tool_thermal");
    EXPECT_NE(std::string(e.what()).find("'sink', 'carbide', 'insulated' or 'custom'"), std::string::npos)
        << e.what();
  }
  s.tool_thermal = "carbide";
  s.contact = "penalty";
  EXPECT_THROW(validate(s), InvalidArgument);
  s.contact = "particles";
  EXPECT_NO_THROW(validate(s));
  s.conduction = "off";  // a boundary for heat that is not conducted: a contradiction, not a no-op
  EXPECT_THROW(validate(s), InvalidArgument);
  s.conduction = "auto";
  s.tool_density_kg_m3 = 8000;  // a custom tool's property under another mode is not ignored
  try {
    validate(s);
    FAIL() << "accepted";
  } catch (const InvalidArgument& e) {
    EXPECT_EQ(e.field(), "tool_density_kg_m3");
  }
  s.tool_thermal = "custom";  // ... and "custom" needs all three
  try {
    validate(s);
    FAIL() << "accepted";
  } catch (const InvalidArgument& e) {
    EXPECT_EQ(e.field(), "tool_conductivity_w_per_m_k");
  }
  s.tool_conductivity_w_per_m_k = 25;
  s.tool_cp_j_per_kg_k = 420;
  EXPECT_NO_THROW(validate(s));
  s.tool_cp_j_per_kg_k = 2e5;
  EXPECT_THROW(validate(s), InvalidArgument);
}

// AA7075-T6 (k 130 W/m K, rho 2810, c_p 960) against WC-Co (85, 14900, 220), 250 um at 9 per feed.
TEST(ToolThermal, CarbideTakesItsRatiosAndTheLayersItsHeatReaches) {
  OrthogonalSpec s = test::seed_cut_spec(250, 9);
  EXPECT_EQ(tool_thermal_layers(s), 3);  // the sink: the kernel's reach
  EXPECT_EQ(simulated_solver_options(s).tool_heat_capacity_ratio, 0.0);
  s.tool_thermal = "carbide";
  const SolverOptions o = simulated_solver_options(s);
  EXPECT_NEAR(o.tool_conductivity_ratio, 85.0 / 130.0, 1e-12);
  EXPECT_NEAR(o.tool_heat_capacity_ratio, 14900.0 * 220.0 / (2810.0 * 960.0), 1e-12);
  // 2 sqrt(alpha t): alpha 2.59e-5 m2/s over 2.514 mm / 10 m/s = 251.4 us is 161.5 um, 5.8 spacings of 27.8
  // um
  EXPECT_EQ(tool_thermal_layers(s), 6);
  s.velocity_scale = 10;  // consistent scaling: 10x the conductivity for a tenth of the time, the same reach
  EXPECT_EQ(tool_thermal_layers(s), 6);
  // A custom tool with carbide's properties is the carbide tool; a high-speed steel one (k 25,
  // rho 8100, c_p 420: alpha 7.3e-6 m2/s) reaches 86 um, 3.1 spacings: 4 layers.
  OrthogonalSpec custom = s;
  custom.tool_thermal = "custom";
  custom.tool_conductivity_w_per_m_k = kCarbideConductivityWPerMK;
  custom.tool_density_kg_m3 = kCarbideDensityKgM3;
  custom.tool_cp_j_per_kg_k = kCarbideCpJPerKgK;
  EXPECT_EQ(simulated_solver_options(custom).tool_heat_capacity_ratio, o.tool_heat_capacity_ratio);
  EXPECT_EQ(tool_thermal_layers(custom), 6);
  custom.velocity_scale = 1;
  custom.tool_conductivity_w_per_m_k = 25, custom.tool_density_kg_m3 = 8100, custom.tool_cp_j_per_kg_k = 420;
  EXPECT_NEAR(simulated_solver_options(custom).tool_conductivity_ratio, 25.0 / 130.0, 1e-12);
  EXPECT_EQ(tool_thermal_layers(custom), 4);
  custom.tool_conductivity_w_per_m_k = 1e4;  // the reach (2.4 mm) beyond the bound: at most 40 layers
  EXPECT_EQ(tool_thermal_layers(custom), kMaxToolThermalLayers);
  custom.tool_conductivity_w_per_m_k = custom.tool_density_kg_m3 = custom.tool_cp_j_per_kg_k = 0;
  EXPECT_EQ(tool_thermal_layers(custom), 3);  // not yet validated (0 / 0): the kernel's, not undefined
  s.speed_m_per_s = 1000;  // "auto" resolves to no conduction at Pe 5200: the kernel's layers
  EXPECT_EQ(tool_thermal_layers(s), 3);
  s.speed_m_per_s = 10;
  s.tool_thermal = "insulated";
  EXPECT_EQ(simulated_solver_options(s).tool_conductivity_ratio, 0.0);
  EXPECT_EQ(tool_thermal_layers(s), 3);
}

// A coarse cut (100 um at 3 per feed, 0.3 mm): the carbide tool warms, but stays cooler than the
// hottest chip, and holds a share of the tool's work; the sink and the insulated tool keep the
// reference temperature.
TEST(ToolThermal, OnlyTheCarbideToolWarmsInACut) {
  OrthogonalSpec s = test::seed_cut_spec(100, 3);
  s.cut_length_mm = 0.3;
  s.threads = 1;
  double tool_max[3], work_max[3], heat_fraction[3];
  const char* modes[3] = {"sink", "insulated", "carbide"};
  for (int m = 0; m < 3; ++m) {
    s.tool_thermal = modes[m];
    const OrthogonalResult r = run_orthogonal(s);
    tool_max[m] = r.tool_max_temperature_k;
    work_max[m] = r.max_temperature_k;
    heat_fraction[m] = r.tool_heat_fraction;
    EXPECT_TRUE(r.conduction_on) << modes[m];
    std::printf("%-9s tool max %.1f K (%.1f %% of the work), workpiece max %.1f K, Fc %.1f N/mm\n", modes[m],
                tool_max[m], 100 * heat_fraction[m], work_max[m], r.fc_n_per_mm);
  }
  EXPECT_EQ(tool_max[0], 293.0);
  EXPECT_EQ(tool_max[1], 293.0);
  EXPECT_GT(tool_max[2], 350.0);
  EXPECT_LT(tool_max[2], work_max[2]);
  EXPECT_EQ(heat_fraction[0], 0.0);
  EXPECT_EQ(heat_fraction[1], 0.0);
  EXPECT_GT(heat_fraction[2], 0.005);  // the tool takes a share of the cut's heat, not more than the cut made
  EXPECT_LT(heat_fraction[2], 0.5);
}

}  // namespace
}  // namespace sphcut::sph
