// Chip ratio from the chip flow (mass conservation) on synthetic chips with a known answer.
#include <gtest/gtest.h>

#include <cmath>

#include "core/sph/cutting/chip_measurement.hpp"

using namespace sphcut::sph;

namespace {
void push(ParticleSet& ps, const Eigen::Vector2d& x, const Eigen::Vector2d& v, double rho, double mass) {
  ps.x_m.push_back(x.x()), ps.y_m.push_back(x.y());
  ps.vx_m_per_s.push_back(v.x()), ps.vy_m_per_s.push_back(v.y());
  ps.rho_kg_per_m3.push_back(rho), ps.mass_kg_per_m.push_back(mass);
  ps.kind.push_back(static_cast<std::uint8_t>(ParticleKind::kWorkpiece));
}

struct Case {
  ToolProfile tool{ToolGeometry{10, 7, 20e-6, 0, 0}};
  SceneLayout scene{};
  ParticleSet ps;
  Eigen::Vector2d origin{3e-3, -100e-6};
  Case(double ratio, double hc_m, double rho_factor) {
    SceneOptions o;
    o.feed_m = 100e-6;
    o.particles_per_feed = 5;
    scene = plan_scene(o, tool);
    const double dx = scene.dx_m, rho0 = 2810, v = 100, h = o.feed_m;
    const Eigen::Vector2d up = tool.rake_direction(), n = tool.rake_normal();
    const double offset = -tool.rake_plane_distance_m(Eigen::Vector2d::Zero());
    // A straight chip on the rake face, leaving at ratio * V relative to the tool (moving at -V).
    for (double u = 0.5 * dx; u < 6 * h; u += dx)
      for (double d = 0.5 * dx; d < hc_m; d += dx)
        push(ps, origin + u * up + (d + offset) * n, Eigen::Vector2d(-v, 0) + ratio * v * up, rho_factor * rho0,
             rho0 * dx * dx);
    // Uncut material at rest ahead of the tool and below the uncut surface: not chip.
    for (double x = origin.x() - 10 * h; x < origin.x() - dx; x += dx)
      for (double y = -0.5 * dx; y > -2 * h; y -= dx) push(ps, {x, y}, {0, 0}, rho0, rho0 * dx * dx);
  }
};
}  // namespace

TEST(ChipFlow, SpeedRatioOfASteadyStraightChipIsTheChipRatio) {
  Case c(0.6, 175e-6, 1.0);
  const ChipFlow f = measure_chip_flow(c.ps, c.tool, c.scene, c.origin, 100, 2810);
  ASSERT_GT(f.particles, 0u);
  EXPECT_NEAR(f.speed_ratio, 0.6, 1e-12);
  // nine rows of 20 um from 10 um to 170 um off the rake face: extent 160 um + one spacing
  EXPECT_NEAR(f.band_thickness_m, 180e-6, 1e-9);
}

TEST(ChipFlow, DenserChipCarriesMoreMassAtTheSameSpeed) {
  // rho0 h V = rho hc v: a 2 % denser chip at the same speed means a 2 % higher h/hc.
  Case c(0.5, 150e-6, 1.02);
  EXPECT_NEAR(measure_chip_flow(c.ps, c.tool, c.scene, c.origin, 100, 2810).speed_ratio, 0.51, 1e-12);
}

TEST(ChipFlow, NoChipNoParticles) {
  Case c(0.5, 150e-6, 1.0);
  ParticleSet uncut;
  for (std::size_t i = 0; i < c.ps.size(); ++i)
    if (c.ps.y_m[i] < 0) push(uncut, {c.ps.x_m[i], c.ps.y_m[i]}, {0, 0}, 2810, c.ps.mass_kg_per_m[i]);
  const ChipFlow f = measure_chip_flow(uncut, c.tool, c.scene, c.origin, 100, 2810);
  EXPECT_EQ(f.particles, 0u);
  EXPECT_EQ(f.speed_ratio, 0.0);
}
