// The rake face's contact layer (secondary shear zone) on synthetic layers with known fields.
#include <gtest/gtest.h>

#include <cmath>

#include "core/sph/cutting/rake_layer.hpp"

using namespace sphcut::sph;

namespace {
constexpr double kFeed = 100e-6, kSpeed = 50;

struct Fields {
  double eps_p, temperature_k, shear_pa, slip_m_per_s, pressure_pa = 0;
};

void push(ParticleSet& ps, const Eigen::Vector2d& x, ParticleKind kind, const Fields& f,
          const ToolProfile& tool) {
  // Deviatoric stress tau (t n^T + n t^T) in the rake face's frame: t.S.n = tau.
  const Eigen::Vector2d t = tool.rake_direction(), n = tool.rake_normal();
  ps.x_m.push_back(x.x()), ps.y_m.push_back(x.y());
  const Eigen::Vector2d v = Eigen::Vector2d(-kSpeed, 0) + f.slip_m_per_s * t;  // the tool moves at (-V, 0)
  ps.vx_m_per_s.push_back(v.x()), ps.vy_m_per_s.push_back(v.y());
  ps.sxx_pa.push_back(2 * f.shear_pa * t.x() * n.x());
  ps.syy_pa.push_back(2 * f.shear_pa * t.y() * n.y());
  ps.sxy_pa.push_back(f.shear_pa * (t.x() * n.y() + t.y() * n.x()));
  ps.szz_pa.push_back(0);
  ps.p_pa.push_back(f.pressure_pa);
  ps.eps_p.push_back(f.eps_p), ps.temperature_k.push_back(f.temperature_k);
  ps.kind.push_back(static_cast<std::uint8_t>(kind));
}

struct Layer {
  ToolProfile tool{ToolGeometry{10, 7, 20e-6, 0, 0}};
  SceneLayout scene{};
  Eigen::Vector2d origin{3e-3, -kFeed};
  ParticleSet ps;
  Layer() {
    SceneOptions o;
    o.feed_m = kFeed;
    o.particles_per_feed = 10;
    scene = plan_scene(o, tool);
  }
  // A point `d` off the rake face, `height` up it (tool frame measured along the face).
  Eigen::Vector2d at(double height, double d) const {
    const double offset = -tool.rake_plane_distance_m(Eigen::Vector2d::Zero());
    return origin + height * tool.rake_direction() + (d + offset) * tool.rake_normal();
  }
};
}  // namespace

TEST(RakeLayer, BinsTheFaceMaterialByDistanceWithItsFieldsAndTraction) {
  Layer c;
  // Rows at 2.5, 7.5 and 22.5 um off the face (bins 0, 1 and 4 of 5 um), 4 particles each, 1.1 to
  // 1.9 feeds up the face: strain and heat fall off the face, the traction is 300 MPa in the first row.
  const double rows_m[] = {2.5e-6, 7.5e-6, 22.5e-6};
  const Fields fields[] = {{6.0, 700, 300e6, 0.5}, {3.0, 600, 200e6, 10}, {1.0, 400, -50e6, 20}};
  for (int r = 0; r < 3; ++r)
    for (double height : {1.1 * kFeed, 1.3 * kFeed, 1.6 * kFeed, 1.9 * kFeed})
      push(c.ps, c.at(height, rows_m[r]), ParticleKind::kWorkpiece, fields[r], c.tool);
  // Not the layer: below and above the sampled stretch, beyond half a feed, and tool particles.
  const Fields other{99, 9999, 9e9, 99};
  push(c.ps, c.at(0.9 * kFeed, 2.5e-6), ParticleKind::kWorkpiece, other, c.tool);
  push(c.ps, c.at(2.1 * kFeed, 2.5e-6), ParticleKind::kWorkpiece, other, c.tool);
  push(c.ps, c.at(1.5 * kFeed, 0.55 * kFeed), ParticleKind::kWorkpiece, other, c.tool);
  push(c.ps, c.at(1.5 * kFeed, -2.5e-6), ParticleKind::kTool, other, c.tool);

  RakeLayerSampler sampler(c.tool, c.scene, kSpeed);
  sampler.add(c.ps, c.origin, 1e-6);
  sampler.add(c.ps, c.origin, 2e-6);
  const RakeLayerProfile p = sampler.profile(0);
  EXPECT_EQ(p.states, 2u);
  EXPECT_DOUBLE_EQ(p.bin_width_um, 5);
  EXPECT_DOUBLE_EQ(p.band_from_um, 100);
  EXPECT_DOUBLE_EQ(p.band_to_um, 200);
  ASSERT_EQ(p.distance_um.size(), 3u);
  const double centres_um[] = {2.5, 7.5, 22.5};
  for (int r = 0; r < 3; ++r) {
    EXPECT_NEAR(p.distance_um[r], centres_um[r], 1e-9);
    EXPECT_DOUBLE_EQ(p.particles[r], 4);
    EXPECT_NEAR(p.eps_p[r], fields[r].eps_p, 1e-12);
    EXPECT_NEAR(p.temperature_k[r], fields[r].temperature_k, 1e-9);
    EXPECT_NEAR(p.shear_stress_mpa[r], fields[r].shear_pa * 1e-6, 1e-6);
    EXPECT_NEAR(p.slip_speed_m_per_s[r], fields[r].slip_m_per_s, 1e-9);
  }
}

TEST(RakeLayer, ChipSlidingUpARakeFaceThatHoldsItDragsTheToolUpTheFace) {
  // A shear flow whose speed up the face grows away from it: the material's own stress from that
  // rate (S_xy = G dv_y/dx for rake 0, where the face looks along -x) must read as a positive traction.
  Layer c;
  c.tool = ToolProfile(ToolGeometry{0, 7, 20e-6, 0, 0});
  const double g_pa = 27e9, rate_per_s = -1e6;  // dv_y/dx < 0: faster further from the face (at -x)
  Fields f{1, 500, 0, 0};
  push(c.ps, c.at(1.5 * kFeed, 2.5e-6), ParticleKind::kWorkpiece, f, c.tool);
  c.ps.sxx_pa[0] = c.ps.syy_pa[0] = 0;
  c.ps.sxy_pa[0] = g_pa * rate_per_s * 1e-9;  // a nanosecond of that rate
  RakeLayerSampler sampler(c.tool, c.scene, kSpeed);
  sampler.add(c.ps, c.origin, 0);
  const RakeLayerProfile p = sampler.profile(0);
  ASSERT_EQ(p.shear_stress_mpa.size(), 1u);
  EXPECT_NEAR(p.shear_stress_mpa[0], 27.0, 1e-9);  // 27 MPa, up the face
}

TEST(RakeLayer, AveragesOnlyTheStatesFromTheSteadyWindowOn) {
  Layer c;
  ParticleSet early = c.ps, late = c.ps;
  push(early, c.at(1.5 * kFeed, 2.5e-6), ParticleKind::kWorkpiece, {1, 300, 0, 0}, c.tool);
  push(late, c.at(1.5 * kFeed, 2.5e-6), ParticleKind::kWorkpiece, {5, 800, 0, 0}, c.tool);
  RakeLayerSampler sampler(c.tool, c.scene, kSpeed);
  sampler.add(early, c.origin, 1e-6);
  sampler.add(late, c.origin, 3e-6);
  const RakeLayerProfile p = sampler.profile(2e-6);
  EXPECT_EQ(p.states, 1u);
  ASSERT_EQ(p.eps_p.size(), 1u);
  EXPECT_DOUBLE_EQ(p.eps_p[0], 5);
  EXPECT_DOUBLE_EQ(p.temperature_k[0], 800);
  const RakeLayerProfile none = sampler.profile(4e-6);
  EXPECT_EQ(none.states, 0u);
  EXPECT_TRUE(none.distance_um.empty());
}

TEST(RakeLayer, AlongTheFaceGivesTheContactRowsStressDistributionAndContactLength) {
  // A contact row 2.5 um off the face from 0.5 to 2.5 feeds up it, with a pressure that falls
  // linearly to zero at 2.5 feeds (Zorev's normal stress) and a shear stress capped at 250 MPa
  // (sticking) below 1.5 feeds; a second row at 15 um (beyond feed / 10) is not the contact row.
  Layer c;
  const auto pressure_pa = [](double height) { return 1e9 * (2.5 * kFeed - height) / (2 * kFeed); };
  const auto shear_pa = [&](double height) { return std::min(250e6, 0.5 * pressure_pa(height)); };
  for (double height = 0.5 * kFeed + 1e-6; height < 2.5 * kFeed; height += 2e-6) {
    push(c.ps, c.at(height, 2.5e-6), ParticleKind::kWorkpiece,
         {2, 500, shear_pa(height), 0, pressure_pa(height)}, c.tool);
    push(c.ps, c.at(height, 15e-6), ParticleKind::kWorkpiece, {9, 999, 9e9, 0, 9e9}, c.tool);
  }
  RakeLayerSampler sampler(c.tool, c.scene, kSpeed);
  for (int k = 0; k < 4; ++k) sampler.add(c.ps, c.origin, k * 1e-6);
  const RakeLayerProfile p = sampler.profile(0);
  EXPECT_DOUBLE_EQ(p.along_bin_um, 25);
  // Bins of 25 um from 50 to 250 um: the 20 um edge's arc ends below them at this rake angle.
  ASSERT_EQ(p.along_height_um.size(), 8u);
  for (std::size_t b = 0; b < 8; ++b) {
    const double centre = p.along_height_um[b] * 1e-6;
    EXPECT_NEAR(centre, 0.5 * kFeed + (b + 0.5) * 0.25 * kFeed, 1e-9);
    EXPECT_NEAR(p.along_particles[b], 12.5, 0.51);  // 25 um of a row every 2 um
    // A linear field's bin mean is its value at the mean height of the bin's points.
    EXPECT_NEAR(p.along_pressure_mpa[b], pressure_pa(centre) * 1e-6, 10);
    EXPECT_GT(p.along_shear_stress_mpa[b], 0);
    EXPECT_LE(p.along_shear_stress_mpa[b], 250 + 1e-9);
    EXPECT_DOUBLE_EQ(p.along_temperature_k[b], 500);
  }
  EXPECT_NEAR(p.along_shear_stress_mpa[0], 250, 1e-6);  // sticking
  EXPECT_LT(p.along_shear_stress_mpa[7], 50);           // sliding near the contact's end
  EXPECT_DOUBLE_EQ(p.contact_height_um, 250);
}
