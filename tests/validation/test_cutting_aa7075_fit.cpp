// Validation (label: validation): AA7075-T6, seed Table 3 (feeds 50, 200, 250 um, rake 0, edge
// radius 20 um, 10 m/s) at the real cutting speed and the default resolution of `sphcut
// characterize` (ppf 6; SPHCUT_VALIDATION_VELOCITY_SCALE / _PPF override), with heat conduction
// (real Péclet number 10-52 < 100). The seed's §2.2 runs x10: here x10 gives Ft ~15 % below the
// x1 run at 50 and 250 um even with the thermally consistent scaling (k x 10), and without it
// Fc 21 % low at 50 um (core/study/README.md). Then the coefficient fit (seed eq.
// 5-8) to phi_c, tau_s, beta_a, compared with seed Table 5 (33.7 deg, 375 MPa, 38.7 deg) within
// 10 %. Kte, Kre are reported (seed: 15 and 29 N/mm). The seed publishes no per-feed Fc, Ft, hc
// (its Table 3 lists only the cutting conditions, Figure 13 the force lines): the per-feed
// "seed" numbers printed are those its Table 5 and edge coefficients imply (reference README §2):
// Fc = 15 + 1744 h, Ft = 29 + 1398 h, hc = h / tan(33.7 deg). Measured: core/study/README.md and
// core/sph/cutting/README.md. Each feed is an ensemble of SPHCUT_VALIDATION_REALISATIONS (4) seeded
// realisations (one run's Ft moves by ~20 %). Session 10, fit on the mean forces (SE from the
// per-realisation fits): seeds 0-11 (this test, 766 s) phi_c 33.9 +- 0.2 deg, tau_s 417 +- 29 MPa
// (+11 %), beta_a 32.8 +- 1.9 deg (-15 %): fails tau_s and beta_a; 24 realisations phi_c 34.2,
// tau_s 436 +- 17 (+16 %), beta_a 30.9 +- 1.3 (-20 %, 6 SE): Ft is low at the larger feeds (267 /
// 264 N/mm at 200 / 250 um against the seed's 308 / 378), the slipping tool wall
// (core/sph/cutting/README.md); with tool_shear_from_material (a sticking wall, session 4, one run)
// phi_c 27.6 deg, tau_s 396 MPa, beta_a 43.7 deg (fails phi_c). Session 12, the sticking wall the
// default, seeds 0-11 (498 s): phi_c 26.8 +- 0.1 deg (-20 %), tau_s 458 +- 6 MPa (+22 %), beta_a
// 38.9 +- 0.8 deg (+0.5 %), Ktc 1918, Kfc 1547 N/mm2 (+10 %, +11 %): fails phi_c and tau_s; the
// chip is 29-40 % thicker than the seed's implied one (hc 104.6 / 386.8 / 482.0 um).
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
  s.solver = validation::validation_solver_options();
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
