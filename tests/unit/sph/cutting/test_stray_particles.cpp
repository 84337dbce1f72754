// Stray-particle guard and snapshot helpers.
#include <gtest/gtest.h>

#include <cmath>

#include "core/common/error.hpp"
#include "core/sph/cutting/particle_snapshot.hpp"
#include "core/sph/cutting/stray_particles.hpp"

using namespace sphcut::sph;

TEST(StrayParticles, RunawayParticlesAreParkedApartUnderTheWorkpiece) {
  ToolProfile tool({0, 7, 0, 0, 0});
  SceneOptions o;
  o.feed_m = 100e-6;
  o.particles_per_feed = 4;
  const auto s = plan_scene(o, tool);
  auto ps = build_scene_particles(s, tool, 2700, 293, false);
  const std::size_t n = 13;  // particles 10..12 sit in the top row, away from the clamped columns
  ASSERT_EQ(ps.kind[10], std::uint8_t(ParticleKind::kWorkpiece));
  ps.vx_m_per_s[n - 1] = 500;                 // 50x the tool speed
  ps.y_m[n - 2] = 1.0;                        // a metre away
  ps.vx_m_per_s[n - 3] = 80;                  // fast jitter (8x): stays
  StrayParticleGuard guard(s, 10.0);
  EXPECT_EQ(guard.retire(ps), 2u);
  EXPECT_EQ(guard.retire(ps), 0u);            // parked particles are kFixed: not retired again
  EXPECT_EQ(guard.retired(), 2u);
  EXPECT_EQ(ps.kind[n - 1], std::uint8_t(ParticleKind::kFixed));
  EXPECT_EQ(ps.kind[n - 3], std::uint8_t(ParticleKind::kWorkpiece));
  EXPECT_EQ(ps.vx_m_per_s[n - 1], 0);
  // parked below the base, out of kernel reach of the base and of each other
  for (std::size_t i : {n - 1, n - 2}) EXPECT_LT(ps.y_m[i], -s.workpiece_height_m - 5 * s.dx_m);
  const double gap = std::hypot(ps.x_m[n - 1] - ps.x_m[n - 2], ps.y_m[n - 1] - ps.y_m[n - 2]);
  EXPECT_GE(gap, 3 * s.dx_m - 1e-12);
}

TEST(StrayParticles, ASlowCutKeepsParticlesMovingAtStressWaveSpeeds) {
  ToolProfile tool({0, 7, 0, 0, 0});
  SceneOptions o;
  o.feed_m = 100e-6;
  o.particles_per_feed = 4;
  const auto s = plan_scene(o, tool);
  // Ti6Al4V (Lesuer): A + B = 2190 MPa, rho 4430, c0 ~ 6170 m/s -> 2 sigma / (rho c0) ~ 160 m/s.
  const double floor = elastic_wave_particle_speed_m_per_s(2190e6, 4430, 6170);
  EXPECT_NEAR(floor, 2 * 2190e6 / (4430.0 * 6170), 1e-9);
  EXPECT_GT(floor, 150);
  for (double f : {0.0, floor}) {
    auto ps = build_scene_particles(s, tool, 4430, 293, false);
    ps.vx_m_per_s[12] = 60;   // 60x a 1 m/s tool, but a stress wave's speed
    ps.vx_m_per_s[11] = 400;  // beyond both: a runaway
    StrayParticleGuard guard(s, 1.0, 30.0, 0, f);
    EXPECT_EQ(guard.retire(ps), f > 0 ? 1u : 2u) << "floor " << f;
    EXPECT_EQ(ps.kind[11], std::uint8_t(ParticleKind::kFixed));
  }
}

TEST(ParticleSnapshot, VonMisesOfUniaxialStressIsTheStress) {
  const double sigma = 300e6;  // deviator of uniaxial sigma along x (plane strain szz carried)
  EXPECT_NEAR(von_mises_pa(2 * sigma / 3, -sigma / 3, -sigma / 3, 0), sigma, 1e-6);
  const double tau = 100e6;    // pure shear: sqrt(3) tau
  EXPECT_NEAR(von_mises_pa(0, 0, 0, tau), std::sqrt(3.0) * tau, 1e-6);
}

TEST(ParticleSnapshot, FieldsRoundTripToTheSameParticles) {
  ToolProfile tool({0, 7, 0, 0, 0});
  SceneOptions o;
  o.feed_m = 100e-6;
  o.particles_per_feed = 3;
  auto ps = build_scene_particles(plan_scene(o, tool), tool, 2700, 293, true);
  ps.sxy_pa[5] = 1.5e8;
  ps.eps_p[7] = 0.25;
  sphcut::io::Snapshot snap;
  snap.x_m = ps.x_m, snap.y_m = ps.y_m;
  for (auto& [name, v] : snapshot_fields(ps)) snap.fields[name] = v;
  const auto back = particles_from_snapshot(snap);
  ASSERT_EQ(back.size(), ps.size());
  EXPECT_EQ(back.kind, ps.kind);
  EXPECT_EQ(back.id, ps.id);
  EXPECT_EQ(back.sxy_pa[5], 1.5e8);
  EXPECT_EQ(back.eps_p[7], 0.25);
  snap.fields.erase("rho");
  EXPECT_THROW(particles_from_snapshot(snap), sphcut::InvalidArgument);
}
