// Validation (label: validation): AA7075-T6, seed Table 3 (feeds 50, 200, 250 um, rake 0, edge
// radius 20 um, 10 m/s) at the real cutting speed and the characterisation's default resolution
// (study::kCharacterisationParticlesPerFeed, 9 since session 23; SPHCUT_VALIDATION_VELOCITY_SCALE /
// _PPF override), with heat conduction (real Péclet number 10-52 < 100) and the default tool wall
// (a Coulomb bound mu 0.5 on the flank since session 23). Then the coefficient fit (seed eq. 5-8)
// to phi_c, tau_s, beta_a, compared with seed Table 5 (33.7 deg, 375 MPa, 38.7 deg) within 10 %.
// Kte, Kre are reported (seed: 15 and 29 N/mm). The seed publishes no per-feed Fc, Ft, hc (its
// Table 3 lists only the cutting conditions, Figure 13 the force lines): the per-feed "seed"
// numbers printed are those its Table 5 and edge coefficients imply (reference README §2):
// Fc = 15 + 1744 h, Ft = 29 + 1398 h, hc = h / tan(33.7 deg). Each feed is an ensemble of
// SPHCUT_VALIDATION_REALISATIONS (12) seeded realisations.
//
// This test fails. Session 23 read the gap as our convergence; session 25's ppf 20 runs say otherwise
// (core/sph/cutting/README.md, "Session 25"): phi_c does not move with resolution and tau_s falls.
// Session 25, this test with the shipped solver options (AV heating on, seeds 0-11, 2248 s on 2
// loaded cores): phi_c 29.5 +- 0.2 deg (-12.4 %), tau_s 321 +- 3 MPa (-14.5 %), beta_a 35.6 +- 0.5
// deg (-8.0 %), Kte 22.6, Kre 40.0 N/mm, Ktc 1258, Kfc 902 N/mm2; ledger imbalance 0.0-7.6 %. It
// fails on phi_c and tau_s. Session 24 ran it with AV heating off: phi_c 28.8, tau_s 320, beta_a
// 38.3 deg, with ledgers open to 25 %. At ppf 20 (two feeds) phi_c stays and tau_s falls a further
// 10 %. The sticking wall of sessions 12-22 came
// within 10 % on tau_s and beta_a at ppf 6 only through a flank drag that goes as the spacing; its dx -> 0
// forces are the bounded wall's, and those sit -8 / +9 / +10 % from the handbook's Fc (reference §5) where
// the seed's own lines are +13 / +43 / +50 % over it. Its assertions are the issue's and are kept: not tuned
// to pass. History: session 10 (slipping wall, seeds 0-11) phi_c 33.9, tau_s 417 (+11 %), beta_a 32.8 deg
// (-15 %); session 12 (sticking wall, seeds 0-11) phi_c 26.8 (-20 %), tau_s 458 (+22 %), beta_a
// 38.9 deg (+0.5 %).
#include <gtest/gtest.h>

#include <cmath>

#include "core/study/characterisation.hpp"
#include "tests/validation/cutting_validation_common.hpp"

using namespace sphcut;

TEST(CuttingValidation, AA7075ThreeFeedsFitMatchesSeedTable5) {
  sph::OrthogonalSpec s = study::seed_characterisation_spec();
  s.velocity_scale = validation::validation_velocity_scale();
  s.velocity_scale_thermal = "consistent";
  s.particles_per_feed = validation::validation_particles_per_feed(study::kCharacterisationParticlesPerFeed);
  s.tool_thermal = validation::validation_tool_thermal();
  // The shipped characterisation's solver options (AV heating on), not the other validations' (off):
  // this test validates `sphcut characterize`, and with AV heating off the thin cut's ledger
  // opens to 15-25 % (core/sph/cutting/README.md, "Session 25").
  // Each feed an ensemble of seeded realisations (Ft's sd is ~20 % of its mean per run), the fit on
  // the mean forces, its error from the spread of the per-realisation fits.
  study::CharacterisationOptions o;
  // 12, not the other validations' 4: the per-realisation fits' sd is ~6 deg in beta_a, so 4 give
  // a standard error (~3 deg) close to the 10 % band's half-width (3.9 deg) (core/study/README.md,
  // session 10).
  o.realisations = validation::validation_realisations(12);
  o.threads = validation::validation_threads();
  const auto t = study::time_characterisation(s, {50, 200, 250}, {}, o);
  for (const auto& run : t.runs)
    validation::report("AA7075-T6 h=" + std::to_string(int(run.feed_um)) + "um #" + std::to_string(run.realisation),
                       run.result);
  for (const auto& f : t.feeds) {
    const double h_mm = f.feed_um * 1e-3;
    std::printf("[cutting] h %3.0f um (N=%d): Fc %6.1f +- %4.1f (seed %6.1f)  Ft %6.1f +- %4.1f (seed %6.1f) N/mm  "
                "hc %6.1f +- %4.1f um (seed %6.1f)\n",
                f.feed_um, f.fc_n_per_mm.n, f.fc_n_per_mm.mean, f.fc_n_per_mm.stderr_, 15 + 1744.4 * h_mm,
                f.ft_n_per_mm.mean, f.ft_n_per_mm.stderr_, 29 + 1397.6 * h_mm, f.hc_um.mean, f.hc_um.stderr_,
                f.feed_um / std::tan(33.7 * M_PI / 180));
    ASSERT_GT(f.hc_um.n, 0) << "no chip at feed " << f.feed_um;
  }
  const auto& fit = t.fit;
  const auto& e = t.error;
  std::printf("[cutting] AA7075-T6 fit on the mean forces: Kte %.1f N/mm Kre %.1f N/mm Ktc %.0f Kfc %.0f N/mm2 phi_c %.1f "
              "(+- %.1f) deg tau_s %.0f (+- %.0f) MPa beta_a %.1f (+- %.1f) deg (seed: 15, 29, 1744, 1398, 33.7, 375, "
              "38.7); %.0f s%s%s\n",
              fit.kte_n_per_mm, fit.kre_n_per_mm, fit.ktc_n_per_mm2, fit.kfc_n_per_mm2, fit.shear_angle_deg,
              e.shear_angle_deg.stderr_, fit.shear_stress_mpa, e.shear_stress_mpa.stderr_, fit.friction_angle_deg,
              e.friction_angle_deg.stderr_, t.total_wall_s, t.fit_note.empty() ? "" : "; ", t.fit_note.c_str());
  EXPECT_NEAR(fit.shear_angle_deg, 33.7, 0.1 * 33.7);
  EXPECT_NEAR(fit.shear_stress_mpa, 375, 0.1 * 375);
  EXPECT_NEAR(fit.friction_angle_deg, 38.7, 0.1 * 38.7);
}
