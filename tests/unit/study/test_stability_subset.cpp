// Six short cutting cases at default solver settings (six materials, both contact models, speed
// 0.5-100 m/s, feed 20-300 um, rake -10..20 deg, edge radius 0-50 um) must all finish healthy
// with the energy ledger closed to the 2 %. The 200-case matrix is in
// tests/validation/test_study_stability.cpp.
#include <gtest/gtest.h>

#include "core/study/stability_matrix.hpp"
#include "core/study/stability_run.hpp"

#include <string>
#include <vector>

using namespace sphcut;
using namespace sphcut::study;

TEST(StabilitySubset, NoFailuresAtDefaultSettings) {
  StabilityRunOptions o;
  o.max_steps = 300;
  const auto outcomes = run_stability_matrix(default_settings_cases(6), o);
  for (std::size_t i = 0; i < outcomes.size(); ++i) {
    const auto& c = outcomes[i];
    EXPECT_EQ(c.verdict, Verdict::kFinished)
        << "case " << i << " " << c.spec.material_name << " v=" << c.spec.speed_m_per_s << ": "
        << (c.reasons.empty() ? "" : c.reasons.front());
    EXPECT_GT(c.steps, 0);
    EXPECT_GT(c.travel_dx, 0);
    // Healthy cutting keeps particle speeds near the tool speed and densities near rho0.
    EXPECT_LT(c.max_speed_ratio, 10.0);
    EXPECT_GT(c.min_density_ratio, 0.8);
    EXPECT_LT(c.max_density_ratio, 1.25);
    EXPECT_LE(c.energy_imbalance, 0.02) << "case " << i << " " << c.spec.material_name << " " << c.spec.contact;
  }
  std::printf("%s", stability_summary_text(outcomes).c_str());
}

// The same six cases on the TANH softening law (not in the matrix's reference laws): its
// softening must not make a default-settings cut blow up or leak energy.
TEST(StabilitySubset, NoFailuresAtDefaultSettingsOnTheTanhLaw) {
  StabilityRunOptions o;
  o.max_steps = 300;
  auto cases = default_settings_cases(6);
  for (auto& c : cases) c.material_name = "Ti6Al4V-TANH";
  const auto outcomes = run_stability_matrix(cases, o);
  for (std::size_t i = 0; i < outcomes.size(); ++i) {
    const auto& c = outcomes[i];
    EXPECT_EQ(c.verdict, Verdict::kFinished)
        << "case " << i << " v=" << c.spec.speed_m_per_s << ": " << (c.reasons.empty() ? "" : c.reasons.front());
    EXPECT_GT(c.travel_dx, 0);
    EXPECT_LE(c.energy_imbalance, 0.02) << "case " << i << " " << c.spec.contact;
  }
  std::printf("%s", stability_summary_text(outcomes).c_str());
}

// Three whole default cuts (12 feeds) with the particle contact at 30-60 m/s that fail at the
// defaults: one particle passes half a spacing into the tool, or a torn-off particle thins below
// 0.5 rho0 (core/study/README.md, "Session 13" and "Session 19"). With the spall model (a tension
// cutoff, whose void floor keeps a particle's density at rho_c) and the penetration floor they
// finish, the floor holds, and the ledger, with the voids' opening work and the floor's impacts
// booked, stays closed to 2 %.
TEST(StabilitySubset, LongFastCutsFinishWithTheSpallCutoffAndThePenetrationFloor) {
  StabilityRunOptions o;
  o.travel_feeds = 12;
  o.max_steps = 40000;
  const auto all = default_settings_cases(34);
  std::vector<sph::OrthogonalSpec> cases = {all[11], all[21], all[33]};
  for (auto& c : cases) {
    ASSERT_EQ(c.contact, "particles");
    c.solver.tension_cutoff_pa = 1.5e9;
    c.penetration_stop_dx = 0.25;
  }
  const auto outcomes = run_stability_matrix(cases, o);
  for (std::size_t i = 0; i < outcomes.size(); ++i) {
    const auto& c = outcomes[i];
    const std::string what = c.spec.material_name + " v=" + std::to_string(c.spec.speed_m_per_s);
    EXPECT_EQ(c.verdict, Verdict::kFinished) << what << ": " << (c.reasons.empty() ? "" : c.reasons.front());
    EXPECT_GT(c.travel_dx, 10) << what;
    EXPECT_LE(c.max_penetration_dx, 0.25 + 1e-9) << what;
    EXPECT_GT(c.min_density_ratio, 0.95) << what;  // the void floor: 1 - 1.5 GPa / K >= 0.979 for these laws
    EXPECT_LE(c.energy_imbalance, 0.02) << what;
  }
  std::printf("%s", stability_summary_text(outcomes).c_str());
}

TEST(StabilitySubset, AnUnstableTimeStepIsCaughtAndReported) {
  // CFL 1 without artificial viscosity on a fast cut: the classifier (or the solver) must flag it.
  auto spec = default_settings_cases(1).front();
  spec.speed_m_per_s = 100;
  spec.solver.cfl = 1.0;
  spec.solver.av_alpha = 0, spec.solver.av_beta = 0, spec.solver.xsph_eps = 0;
  spec.solver.artificial_stress_eps = 0;
  StabilityRunOptions o;
  o.max_steps = 1500;
  o.check_every_steps = 10;
  const auto c = run_stability_case(spec, o);
  EXPECT_NE(c.verdict, Verdict::kFinished) << "max speed ratio " << c.max_speed_ratio;
  EXPECT_FALSE(c.reasons.empty());
  EXPECT_NE(failed_cases_json({c}).find("\"verdict\""), std::string::npos);
}

TEST(StabilitySummary, CountsVerdictsAndEngagedImbalance) {
  std::vector<StabilityOutcome> o(4);
  o[0].energy_imbalance = 0.01, o[0].travel_dx = 2;
  o[1].energy_imbalance = 0.03, o[1].travel_dx = 0.1;
  o[2].verdict = Verdict::kBlownUp;
  o[3].verdict = Verdict::kNonFinite;
  const auto s = summarize(o);
  EXPECT_EQ(s.cases, 4);
  EXPECT_EQ(s.finished, 2);
  EXPECT_EQ(s.blown_up, 1);
  EXPECT_EQ(s.non_finite, 1);
  EXPECT_EQ(s.imbalance_over_2pct, 1);
  EXPECT_DOUBLE_EQ(s.max_energy_imbalance, 0.03);
  EXPECT_EQ(s.engaged, 1);
  EXPECT_DOUBLE_EQ(s.max_engaged_imbalance, 0.01);
}
