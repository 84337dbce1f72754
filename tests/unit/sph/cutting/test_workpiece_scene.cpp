// Scene layout: sizes, lattice, clamped particles and tool placement follow from feed and tool.
#include <gtest/gtest.h>

#include <cmath>

#include "core/common/error.hpp"
#include "core/sph/cutting/workpiece_scene.hpp"

using namespace sphcut::sph;

TEST(WorkpieceScene, AutoSizedFromFeedWithToolAtDepthFeed) {
  ToolProfile tool({5, 7, 25e-6, 0, 0});
  SceneOptions o;
  o.feed_m = 250e-6;
  o.particles_per_feed = 5;
  const auto s = plan_scene(o, tool);
  EXPECT_NEAR(s.dx_m, 50e-6, 1e-15);
  EXPECT_NEAR(s.cut_length_m, 2.5e-3, 1e-12);  // 10 feeds
  EXPECT_GE(s.workpiece_length_m, s.cut_length_m + 3 * o.feed_m - 1e-12);
  EXPECT_GE(s.workpiece_height_m, 3 * o.feed_m);
  EXPECT_NEAR(s.tool_start_m.y(), -o.feed_m, 1e-15);
  // the tool surface starts half a spacing behind the end face over the whole cut depth
  double min_gap = 1;
  for (double y = -o.feed_m; y <= 0; y += 1e-6) {
    const Eigen::Vector2d local = Eigen::Vector2d(s.workpiece_length_m, y) - s.tool_start_m;
    min_gap = std::min(min_gap, tool.signed_distance_m(local));
  }
  EXPECT_NEAR(min_gap, 0.5 * s.dx_m, 0.05 * s.dx_m);

  const auto ps = build_scene_particles(s, tool, 2700, 294, true);
  const long nx = std::lround(s.workpiece_length_m / s.dx_m), ny = std::lround(s.workpiece_height_m / s.dx_m);
  long work = 0, fixed = 0, toolp = 0;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (ps.kind[i] == std::uint8_t(ParticleKind::kWorkpiece)) ++work;
    if (ps.kind[i] == std::uint8_t(ParticleKind::kFixed)) ++fixed;
    if (ps.kind[i] == std::uint8_t(ParticleKind::kTool)) {
      ++toolp;
      const double d = tool.signed_distance_m(Eigen::Vector2d(ps.x_m[i], ps.y_m[i]) - s.tool_start_m);
      EXPECT_LT(d, 0);
      EXPECT_GT(d, -3 * s.dx_m);
    }
    EXPECT_NEAR(ps.mass_kg_per_m[i], 2700 * s.dx_m * s.dx_m, 1e-15);
  }
  EXPECT_EQ(work + fixed, nx * ny);
  EXPECT_EQ(fixed, 3 * nx + 3 * (ny - 3));
  EXPECT_GT(toolp, 30);
  // the machined surface y = -feed falls exactly between two particle rows
  const double rows = o.feed_m / s.dx_m;
  EXPECT_NEAR(rows, std::round(rows), 1e-9);
}

TEST(WorkpieceScene, RejectsBadFeedNamingTheFlag) {
  ToolProfile tool({0, 7, 0, 0, 0});
  SceneOptions o;
  o.feed_m = 0;
  try {
    plan_scene(o, tool);
    FAIL();
  } catch (const sphcut::InvalidArgument& e) {
    EXPECT_EQ(e.field(), "feed_um");
  }
}
