// Where the tool wall's Coulomb bound acts (OrthogonalSpec::wall_friction_faces): the normals and
// per-particle coefficients each mode gives the solver, on a real scene's tool particles.
#include <gtest/gtest.h>

#include <cmath>

#include "core/sph/cutting/orthogonal_spec.hpp"
#include "core/sph/cutting/workpiece_scene.hpp"

using namespace sphcut::sph;

namespace {
OrthogonalSpec spec() {
  OrthogonalSpec s;
  s.material_name = "AA7075-T6";
  s.feed_um = 200;
  s.rake_deg = 0;
  s.clearance_deg = 7;
  s.edge_radius_um = 20;
  s.speed_m_per_s = 10;
  s.particles_per_feed = 4;
  return s;
}
}  // namespace

// "no_adhesion": every tool particle gets its face's normal; the flank keeps the Coulomb bound's
// mu, the rake face and the edge have no Coulomb limit (they only let go where they would pull).
TEST(WallFrictionFaces, NoAdhesionKeepsTheFlankBoundAndLimitsTheRakeFaceToPressure) {
  auto s = spec();
  s.wall_friction_faces = "no_adhesion";
  EXPECT_NO_THROW(validate(s));
  const ToolProfile tool = tool_profile(s);
  const SceneLayout scene = plan_scene(scene_options(s), tool);
  const ParticleSet ps = build_scene_particles(scene, tool, 2810, 293, true);
  const Eigen::Vector2d origin = tool_position_m(scene, s.speed_m_per_s, 0);
  const auto normals = wall_friction_normals(s, tool, ps, origin);
  const auto mu = wall_friction_coefficients(s, tool, ps, origin);
  std::size_t flank = 0, rake_or_edge = 0;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (ps.kind[i] != static_cast<std::uint8_t>(ParticleKind::kTool)) continue;
    const auto id = std::size_t(ps.id[i]);
    ASSERT_LT(id, normals.size());
    ASSERT_LT(id, mu.size());
    EXPECT_NEAR(normals[id].norm(), 1.0, 1e-12);
    const ToolFace face = tool.face_of(Eigen::Vector2d(ps.x_m[i] - origin.x(), ps.y_m[i] - origin.y()));
    if (face == ToolFace::kClearanceFace || face == ToolFace::kWearLand) {
      EXPECT_DOUBLE_EQ(mu[id], kDefaultWallFriction);
      ++flank;
    } else if (face == ToolFace::kRakeFace || face == ToolFace::kCuttingEdge) {
      EXPECT_TRUE(std::isinf(mu[id]) && mu[id] > 0);
      ++rake_or_edge;
    }
  }
  EXPECT_GT(flank, 10u);
  EXPECT_GT(rake_or_edge, 10u);
  // The other modes give one coefficient for all: no per-particle list.
  s.wall_friction_faces = "all";
  EXPECT_TRUE(wall_friction_coefficients(s, tool, ps, origin).empty());
  // And the mode is part of the run's identity (its cache key).
  auto flank_spec = spec();
  EXPECT_NE(canonical_json(flank_spec), canonical_json([&] {
              auto n = spec();
              n.wall_friction_faces = "no_adhesion";
              return n;
            }()));
}
