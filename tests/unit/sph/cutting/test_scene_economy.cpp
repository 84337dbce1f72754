// Scene economy options of the orthogonal run: the steady-stop test on synthetic force
// histories with known answers, the Péclet rule of conduction "auto", and spec validation.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "core/common/error.hpp"
#include "core/sph/cutting/orthogonal_spec.hpp"
#include "core/sph/cutting/steady_state.hpp"

using namespace sphcut::sph;

namespace {
// f0 (1 - exp(-i / tau)) plus white noise of sigma, n samples.
std::vector<double> settling(int n, double f0, double tau, double sigma, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0, sigma);
  std::vector<double> f(n);
  for (int i = 0; i < n; ++i) f[i] = f0 * (1 - std::exp(-i / tau)) + noise(rng);
  return f;
}

OrthogonalSpec seed_cut() {
  OrthogonalSpec s;
  s.material_name = "AA7075-T6";
  s.feed_um = 50;
  s.edge_radius_um = 20;
  s.speed_m_per_s = 10;
  return s;
}
}  // namespace

TEST(SteadyStop, StopsOnlyOnceBothForcesHaveSettled) {
  const auto fc = settling(1000, 100, 60, 1.0, 1), ft = settling(1000, 50, 60, 0.5, 2);
  auto head = [](const std::vector<double>& v, std::size_t n) { return std::vector<double>(v.begin(), v.begin() + n); };
  // During the transient (3 time constants) the series still climbs: no stop.
  EXPECT_FALSE(forces_steady(head(fc, 150), head(ft, 150), 0.02, 20));
  // Long after it: both settled to ~1 % noise, the window is long enough.
  EXPECT_TRUE(forces_steady(head(fc, 800), head(ft, 800), 0.02, 50));
  // Too short a window is never accepted, however flat.
  EXPECT_FALSE(forces_steady(head(fc, 800), head(ft, 800), 0.02, 700));
}

TEST(SteadyStop, OneForceStillDriftingOrTooNoisyPreventsTheStop) {
  const auto fc = settling(800, 100, 60, 1.0, 3);
  std::vector<double> ramp(800);
  for (int i = 0; i < 800; ++i) ramp[i] = 20 + 0.05 * i;  // Ft still rising by 40 N/mm over the run
  EXPECT_FALSE(forces_steady(fc, ramp, 0.02, 50));
  // Noise of 50 % of the mean: 2 stderr (~2 N/mm) is twice 2 % of the mean even over the whole tail.
  const auto noisy = settling(800, 50, 60, 25.0, 4);
  EXPECT_FALSE(forces_steady(fc, noisy, 0.02, 50));
  EXPECT_THROW(forces_steady(fc, std::vector<double>(10), 0.02, 50), sphcut::InvalidArgument);
}

TEST(ConductionAuto, ResolvedByTheRealPecletNumber) {
  auto s = seed_cut();
  // AA7075-T6: alpha = 130 / (2810 * 960) = 4.82e-5 m2/s; v h / alpha = 10 * 50e-6 / alpha = 10.4.
  const double pe = 10 * 50e-6 * 2810 * 960 / 130;
  EXPECT_NEAR(simulated_peclet_number(s), pe, 1e-9);
  EXPECT_NEAR(real_peclet_number(s), pe, 1e-9);
  s.velocity_scale = 10;  // the simulated cut is 10x faster; "consistent" scales k by 10 as well
  EXPECT_NEAR(simulated_conductivity_w_per_m_k(s), 1300, 1e-9);
  EXPECT_NEAR(simulated_peclet_number(s), pe, 1e-9);
  s.velocity_scale_thermal = "none";  // the material's own k: 10x the Péclet number
  s.mass_scale = 2;                   // twice as heavy, half the specific heat: alpha is kept
  EXPECT_NEAR(simulated_conductivity_w_per_m_k(s), 130, 1e-9);
  EXPECT_NEAR(simulated_peclet_number(s), 10 * pe, 1e-9);
  const Material sim = simulated_material(s);
  EXPECT_DOUBLE_EQ(sim.density_kg_m3, 2 * 2810);
  EXPECT_DOUBLE_EQ(sim.density_kg_m3 * sim.cp_j_per_kg_k, 2810 * 960.0);
  EXPECT_NEAR(real_peclet_number(s), pe, 1e-9);  // the real cut does not change
  EXPECT_TRUE(conduction_enabled(s));            // decided on the real Pe 10.4, not the simulated 208
  s = seed_cut();
  s.speed_m_per_s = 0.5 * kConductionPecletThreshold / pe * 10;  // Pe = threshold / 2
  EXPECT_TRUE(conduction_enabled(s));
  s.speed_m_per_s *= 4;  // Pe = 2 threshold
  EXPECT_FALSE(conduction_enabled(s));
  s.conduction = "on";
  EXPECT_TRUE(conduction_enabled(s));
  s.conduction = "auto";
  s.solver.heat_conduction = true;  // an explicit solver request wins over "auto"
  EXPECT_TRUE(conduction_enabled(s));
  s.solver.heat_conduction = false;
  s.speed_m_per_s /= 8;
  s.conduction = "off";
  EXPECT_FALSE(conduction_enabled(s));
}

TEST(SceneEconomy, ValidationNamesTheField) {
  auto expect_field = [](OrthogonalSpec s, const char* field) {
    try {
      validate(s);
      FAIL() << field;
    } catch (const sphcut::InvalidArgument& e) {
      EXPECT_EQ(e.field(), field);
    }
  };
  auto s = seed_cut();
  validate(s);
  s.steady_stop_tol = 0.6;
  expect_field(s, "steady_stop_tol");
  s = seed_cut();
  s.active_zone_feeds = -1;
  expect_field(s, "active_zone_feeds");
  s = seed_cut();
  s.conduction = "maybe";
  expect_field(s, "conduction");
  s.conduction = "off";
  s.solver.heat_conduction = true;
  expect_field(s, "conduction");
  s = seed_cut();
  s.velocity_scale_thermal = "adiabatic";
  expect_field(s, "velocity_scale_thermal");
  // every economy option is part of the cache key
  auto a = seed_cut(), b = seed_cut();
  b.active_zone_feeds = 3;
  EXPECT_NE(canonical_json(a), canonical_json(b));
  b = seed_cut();
  b.steady_stop_tol = 0.02;
  EXPECT_NE(canonical_json(a), canonical_json(b));
  b = seed_cut();
  b.conduction = "on";
  EXPECT_NE(canonical_json(a), canonical_json(b));
  b = seed_cut();
  b.velocity_scale_thermal = "none";
  EXPECT_NE(canonical_json(a), canonical_json(b));
}

#include <nlohmann/json.hpp>

#include "core/sph/cutting/orthogonal_run.hpp"

TEST(ActiveZoneRun, HoldsFarMaterialAndKeepsTheForces) {
  // Very coarse continuous cut (h = 200 um, 3 particles per feed, simulated 200 m/s): seconds.
  OrthogonalSpec s;
  s.material_name = "AA7075-T6";
  s.feed_um = 200;
  s.edge_radius_um = 20;
  s.speed_m_per_s = 10;
  s.velocity_scale = 20;
  s.particles_per_feed = 3;
  s.threads = 1;
  s.conduction = "off";  // the mechanics only (the real Pe 41.5 would switch conduction on)
  // The sticking wall, as measured here in sessions 5-9: with the default flank bound (session 23)
  // the zone's mean hc at this 3-per-feed resolution reads 286 against 359 um (-20 %; Fc +7 %,
  // Ft +5 %), outside the 15 % below, so the zone stays off by default (core/study/README.md).
  s.sticking_wall = true;
  // Three seeded realisations each: one pair of runs of this chaotic chip moves by 10-25 % (session
  // 9, seeds 0-5: hc gap -14 to +14 %, Ft gap -24 to +106 %), the means of three far less. Fc is
  // biased: the zone lowers it by 8.5-17 % in every one of those seeds (mean -12 %).
  auto mean_of = [&](double zone_feeds) {
    OrthogonalResult m;
    const int n = 3;
    double fc_var = 0, ft_var = 0;
    std::vector<OrthogonalResult> runs;
    for (int seed = 0; seed < n; ++seed) {
      s.active_zone_feeds = zone_feeds;
      s.realisation_seed = seed;
      runs.push_back(run_orthogonal(s));
      const auto& r = runs.back();
      m.fc_n_per_mm += r.fc_n_per_mm / n, m.ft_n_per_mm += r.ft_n_per_mm / n;
      m.chip_thickness_um += r.chip_thickness_um / n;
    }
    for (const auto& r : runs) {
      fc_var += std::pow(r.fc_n_per_mm - m.fc_n_per_mm, 2) / (n - 1);
      ft_var += std::pow(r.ft_n_per_mm - m.ft_n_per_mm, 2) / (n - 1);
    }
    m.fc_stderr_n_per_mm = std::sqrt(fc_var / n), m.ft_stderr_n_per_mm = std::sqrt(ft_var / n);  // of the mean
    m.settings_json = runs[0].settings_json, m.frozen_fraction = runs[0].frozen_fraction;  // as reported
    m.stopped_early = runs[0].stopped_early, m.cut_length_run_mm = runs[0].cut_length_run_mm;
    return m;
  };
  const auto full = mean_of(0);
  const auto zone = mean_of(5);
  std::printf("full: Fc %.1f +- %.1f Ft %.1f +- %.1f hc %.1f | zone: Fc %.1f +- %.1f Ft %.1f +- %.1f hc %.1f\n",
              full.fc_n_per_mm, full.fc_stderr_n_per_mm, full.ft_n_per_mm, full.ft_stderr_n_per_mm,
              full.chip_thickness_um, zone.fc_n_per_mm, zone.fc_stderr_n_per_mm, zone.ft_n_per_mm,
              zone.ft_stderr_n_per_mm, zone.chip_thickness_um);
  EXPECT_EQ(full.frozen_fraction, 0.0);
  // ~16 feeds of workpiece, 13 of them cut: a zone of +-5 feeds holds roughly a third of it.
  EXPECT_GT(zone.frozen_fraction, 0.2);
  EXPECT_LT(zone.frozen_fraction, 0.5);
  // The held material is far from the cut, so the answer stays close: within 15 % plus three
  // combined standard errors of the three-realisation means.
  // Saving against error at 4 particles per feed: `sphcut study skips` (core/study/README.md).
  EXPECT_NEAR(zone.fc_n_per_mm, full.fc_n_per_mm,
              0.15 * full.fc_n_per_mm + 3 * (full.fc_stderr_n_per_mm + zone.fc_stderr_n_per_mm));
  EXPECT_NEAR(zone.ft_n_per_mm, full.ft_n_per_mm,
              0.15 * full.ft_n_per_mm + 3 * (full.ft_stderr_n_per_mm + zone.ft_stderr_n_per_mm));
  EXPECT_NEAR(zone.chip_thickness_um, full.chip_thickness_um, 0.15 * full.chip_thickness_um);
  const auto economy = nlohmann::json::parse(zone.settings_json).at("economy");
  EXPECT_DOUBLE_EQ(economy.at("frozen_fraction").get<double>(), zone.frozen_fraction);
  EXPECT_FALSE(economy.at("conduction_on").get<bool>());
  // Real Pe = 10 m/s * 200 um / alpha = 41.5; the consistent x20 scaling keeps it (k x 20).
  EXPECT_NEAR(economy.at("real_peclet_number").get<double>(), 10 * 200e-6 * 2810 * 960 / 130, 1e-6);
  EXPECT_NEAR(economy.at("peclet_number").get<double>(), 10 * 200e-6 * 2810 * 960 / 130, 1e-6);
  EXPECT_NEAR(economy.at("conductivity_w_per_m_k").get<double>(), 20 * 130, 1e-9);
  EXPECT_FALSE(zone.stopped_early);
  EXPECT_NEAR(zone.cut_length_run_mm, 40 * 0.2 / 3, 0.01);  // auto length: 40 dx > 10 feeds at ppf 3
}
