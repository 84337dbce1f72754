// The recent chip's thickness (ChipMeasurement::recent_thickness_m) on a synthetic chip whose
// part cut last is thicker than its tip: the whole chip's mean mixes the two, the recent one
// reads the part cut last only.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/sph/cutting/chip_measurement.hpp"

using namespace sphcut::sph;

namespace {
struct Chip {
  ToolProfile tool{ToolGeometry{0, 7, 20e-6, 0, 0}};
  SceneLayout scene{};
  ParticleSet ps;
  std::vector<double> initial_x_m_of_id;
  Eigen::Vector2d origin{3e-3, -95e-6};  // rows off the chip boundaries y = dx/2 and 3 dx/2
  double h = 100e-6;

  void push(const Eigen::Vector2d& x, double x0_m) {
    ps.x_m.push_back(x.x()), ps.y_m.push_back(x.y());
    ps.vx_m_per_s.push_back(0), ps.vy_m_per_s.push_back(0);
    ps.rho_kg_per_m3.push_back(2810), ps.mass_kg_per_m.push_back(2810 * scene.dx_m * scene.dx_m);
    ps.eps_p.push_back(1.0);
    ps.kind.push_back(static_cast<std::uint8_t>(ParticleKind::kWorkpiece));
    ps.id.push_back(std::int32_t(initial_x_m_of_id.size()));
    initial_x_m_of_id.push_back(x0_m);
  }

  // A straight chip up the rake face: `recent_hc_m` thick below 8 feeds up the face (material
  // that lay 2 feeds behind the tool), `tip_hc_m` above it, to 14 feeds (material 30 feeds back).
  Chip(double recent_hc_m, double tip_hc_m) {
    SceneOptions o;
    o.feed_m = h;
    o.particles_per_feed = 5;
    scene = plan_scene(o, tool);
    const double dx = scene.dx_m;
    const Eigen::Vector2d up = tool.rake_direction(), n = tool.rake_normal();
    const double offset = -tool.rake_plane_distance_m(Eigen::Vector2d::Zero());
    for (double u = 0.5 * dx; u < 14 * h; u += dx) {
      const bool recent = u < 8 * h;
      for (double d = 0.5 * dx; d < (recent ? recent_hc_m : tip_hc_m); d += dx)
        push(origin + u * up + (d + offset) * n, origin.x() + (recent ? 2 : 30) * h);
    }
    // Uncut material ahead of the tool, below the uncut surface: not chip.
    for (double x = origin.x() - 10 * h; x < origin.x() - dx; x += dx)
      for (double y = -0.5 * dx; y > -2 * h; y -= dx) push({x, y}, x);
  }
};
}  // namespace

TEST(RecentChip, ReadsThePartCutLastAndNotTheThinTip) {
  Chip c(200e-6, 100e-6);
  const RecentChip recent{&c.initial_x_m_of_id, kRecentChipFeeds * c.h};
  const ChipMeasurement m = measure_chip(c.ps, c.tool, c.scene, c.origin, recent);
  const double dx = c.scene.dx_m;
  // Each particle stands for a cell dx wide: ten rows of 20 um measure 200 um.
  EXPECT_NEAR(m.recent_thickness_m, 200e-6, 0.25 * dx);
  // The whole chip's mean carries the tip's 100 um.
  EXPECT_LT(m.thickness_m, 200e-6 - 2 * dx);
  EXPECT_GT(m.thickness_m, 100e-6 + 2 * dx);
}

TEST(RecentChip, NothingCutRecentlyOrNoPositionsGiveNoReading) {
  Chip c(200e-6, 100e-6);
  // A one-feed reach: every chip particle lay 2 or 30 feeds back.
  const RecentChip short_reach{&c.initial_x_m_of_id, 1 * c.h};
  EXPECT_EQ(measure_chip(c.ps, c.tool, c.scene, c.origin, short_reach).recent_thickness_m, 0.0);
  const ChipMeasurement plain = measure_chip(c.ps, c.tool, c.scene, c.origin);
  EXPECT_EQ(plain.recent_thickness_m, 0.0);
  EXPECT_GT(plain.thickness_m, 0.0);
}
