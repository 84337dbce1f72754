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
// core/sph/cutting/README.md. With the default tool wall (it slips at ~k/2) this test, 1 thread,
// reads phi_c 32.9 deg, tau_s 474 MPa, beta_a 28.0 deg (fails tau_s and beta_a); with the option
// tool_shear_from_material (a sticking wall) phi_c 27.6 deg, tau_s 396 MPa, beta_a 43.7 deg (fails
// phi_c and beta_a; over three realisations beta_a 37.7 deg on the mean forces, phi_c 26.7-27.6).
#include <gtest/gtest.h>

#include <cmath>

#include "core/coeff/orthogonal_fit.hpp"
#include "tests/validation/cutting_validation_common.hpp"

using namespace sphcut;

TEST(CuttingValidation, AA7075ThreeFeedsFitMatchesSeedTable5) {
  std::vector<coeff::OrthogonalSample> samples;
  for (double feed : {50.0, 200.0, 250.0}) {
    sph::OrthogonalSpec s;
    s.material_name = "AA7075-T6";
    s.feed_um = feed;
    s.rake_deg = 0;
    s.clearance_deg = 7;
    s.edge_radius_um = 20;
    s.speed_m_per_s = 10;
    s.velocity_scale = validation::validation_velocity_scale();
    s.velocity_scale_thermal = "consistent";
    s.particles_per_feed = validation::validation_particles_per_feed(6);  // sphcut characterize's default
    s.threads = validation::validation_threads();
    s.solver = validation::validation_solver_options();
    const auto r = sph::run_orthogonal(s);
    validation::report("AA7075-T6 h=" + std::to_string(int(feed)) + "um", r);
    const double h_mm = feed * 1e-3;
    std::printf("[cutting] h %3.0f um: Fc %6.1f (seed %6.1f)  Ft %6.1f (seed %6.1f) N/mm  hc %6.1f um, from the flow "
                "%6.1f (seed %6.1f)\n",
                feed, r.fc_n_per_mm, 15 + 1744.4 * h_mm, r.ft_n_per_mm, 29 + 1397.6 * h_mm, r.chip_thickness_um,
                r.chip_flow_ratio > 0 ? feed / r.chip_flow_ratio : 0.0, feed / std::tan(33.7 * M_PI / 180));
    ASSERT_GT(r.chip_thickness_um, 0) << "no chip at feed " << feed;
    samples.push_back({h_mm, r.fc_n_per_mm, r.ft_n_per_mm, r.chip_thickness_um * 1e-3});
  }
  const auto fit = coeff::fit_orthogonal(samples, 1.0, 0.0);
  std::printf("[cutting] AA7075-T6 fit: Kte %.1f N/mm Kre %.1f N/mm Ktc %.0f Kfc %.0f N/mm2 phi_c %.1f deg "
              "tau_s %.0f MPa beta_a %.1f deg (seed: 15, 29, 1744, 1398, 33.7, 375, 38.7)\n",
              fit.kte_n_per_mm, fit.kre_n_per_mm, fit.ktc_n_per_mm2, fit.kfc_n_per_mm2, fit.shear_angle_deg,
              fit.shear_stress_mpa, fit.friction_angle_deg);
  EXPECT_NEAR(fit.shear_angle_deg, 33.7, 0.1 * 33.7);
  EXPECT_NEAR(fit.shear_stress_mpa, 375, 0.1 * 375);
  EXPECT_NEAR(fit.friction_angle_deg, 38.7, 0.1 * 38.7);
}
