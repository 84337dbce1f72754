// The full stress matrix of issue 5: 200 short cutting cases (Latin hypercube over speed, rake,
// feed, edge radius, CFL; balanced over resolution, material, contact, correction). Label
// validation: ~5 min on 2 shared cores. It asserts the rule the matrix established: every case
// at CFL <= 0.3 (the default) finishes. Measured (seed 1): speed blow-ups only at CFL >= 0.48
// with the renormalised gradient; energy growth (imbalance > 100 %) from CFL 0.33 up, also
// with the correction on. And the default-settings cases (both contacts) have no failure and
// an energy imbalance <= 2 %.
#include <gtest/gtest.h>

#include "core/study/stability_matrix.hpp"
#include "core/study/stability_run.hpp"

using namespace sphcut;
using namespace sphcut::study;

TEST(StudyStability, TwoHundredCasesNoFailureAtOrBelowTheDefaultCfl) {
  const auto outcomes = run_stability_matrix(stability_matrix(200, 1));
  std::printf("%s", stability_summary_text(outcomes).c_str());
  for (std::size_t i = 0; i < outcomes.size(); ++i) {
    const auto& c = outcomes[i];
    if (c.spec.solver.cfl > 0.3) continue;
    EXPECT_EQ(c.verdict, Verdict::kFinished) << "case " << i << " cfl " << c.spec.solver.cfl << ": "
                                             << (c.reasons.empty() ? "" : c.reasons.front());
  }
}

TEST(StudyStability, DefaultSettingsCasesAllFinish) {
  const auto outcomes = run_stability_matrix(default_settings_cases(12));
  std::printf("%s", stability_summary_text(outcomes).c_str());
  for (const auto& c : outcomes) {
    EXPECT_EQ(c.verdict, Verdict::kFinished) << c.spec.material_name << " " << c.spec.contact;
    EXPECT_LE(c.energy_imbalance, 0.02) << c.spec.material_name << " " << c.spec.contact;  // issue 5 target
  }
}
