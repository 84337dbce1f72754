// Where the tool wall's Coulomb bound acts (OrthogonalSpec::wall_friction_faces): the normals and
// per-particle coefficients each mode gives the solver, on a real scene's tool particles.
#include <gtest/gtest.h>

#include <cmath>

#include "core/sph/cutting/orthogonal_spec.hpp"
#include "core/sph/cutting/workpiece_scene.hpp"
#include "tests/unit/sph/cutting/seed_cut_spec.hpp"

using namespace sphcut::sph;

namespace {
OrthogonalSpec spec() { return test::seed_cut_spec(200, 4); }

// A real scene's tool particles (the wall modes do not change the scene).
struct ToolScene {
  ToolProfile tool;
  ParticleSet ps;
  Eigen::Vector2d origin;
  explicit ToolScene(const OrthogonalSpec& s) : tool(tool_profile(s)) {
    const SceneLayout scene = plan_scene(scene_options(s), tool);
    ps = build_scene_particles(scene, tool, 2810, 293, true);
    origin = tool_position_m(scene, s.speed_m_per_s, 0);
  }
};

// The coefficients one mode gives each face (every particle with its face's unit normal); counts
// the flank's and the rake face's and edge's particles.
struct FaceCoefficients {
  std::size_t flank = 0, rake_or_edge = 0;
};

FaceCoefficients check_faces(const OrthogonalSpec& s, const ToolScene& t, double flank_mu,
                             double rake_and_edge_mu) {
  const auto normals = wall_friction_normals(s, t.tool, t.ps, t.origin);
  const auto mu = wall_friction_coefficients(s, t.tool, t.ps, t.origin);
  FaceCoefficients count;
  for (std::size_t i = 0; i < t.ps.size(); ++i) {
    if (t.ps.kind[i] != static_cast<std::uint8_t>(ParticleKind::kTool)) continue;
    const auto id = std::size_t(t.ps.id[i]);
    EXPECT_LT(id, normals.size());
    EXPECT_LT(id, mu.size());
    if (id >= normals.size() || id >= mu.size()) return count;
    EXPECT_NEAR(normals[id].norm(), 1.0, 1e-12);
    const ToolFace face =
        t.tool.face_of(Eigen::Vector2d(t.ps.x_m[i] - t.origin.x(), t.ps.y_m[i] - t.origin.y()));
    if (face == ToolFace::kClearanceFace || face == ToolFace::kWearLand) {
      EXPECT_DOUBLE_EQ(mu[id], flank_mu);
      ++count.flank;
    } else if (face == ToolFace::kRakeFace || face == ToolFace::kCuttingEdge) {
      EXPECT_DOUBLE_EQ(mu[id], rake_and_edge_mu);
      ++count.rake_or_edge;
    }
  }
  return count;
}
}  // namespace

// "no_adhesion": the flank keeps the Coulomb bound's mu; the rake face and the edge get the large,
// finite sticking coefficient (they stick where pressed and let go where they would pull).
TEST(WallFrictionFaces, NoAdhesionKeepsTheFlankBoundAndLimitsTheRakeFaceToPressure) {
  auto s = spec();
  s.wall_friction_faces = "no_adhesion";
  EXPECT_NO_THROW(validate(s));
  const ToolScene t(s);
  const FaceCoefficients count = check_faces(s, t, kDefaultWallFriction, kStickWherePressedWallFriction);
  EXPECT_GT(count.flank, 10u);
  EXPECT_GT(count.rake_or_edge, 10u);
  // The one-coefficient mode gives no per-particle list.
  s.wall_friction_faces = "all";
  EXPECT_TRUE(wall_friction_coefficients(s, t.tool, t.ps, t.origin).empty());
  // And the mode is part of the run's identity (its cache key).
  auto flank_spec = spec();
  EXPECT_NE(canonical_json(flank_spec), canonical_json([&] {
              auto n = spec();
              n.wall_friction_faces = "no_adhesion";
              return n;
            }()));
}

// "release": every face, the flank too, sticks where pressed and lets go where it would pull.
TEST(WallFrictionFaces, ReleaseGivesEveryFaceTheStickingCoefficient) {
  auto s = spec();
  s.wall_friction_faces = "release";
  EXPECT_NO_THROW(validate(s));
  const FaceCoefficients count =
      check_faces(s, ToolScene(s), kStickWherePressedWallFriction, kStickWherePressedWallFriction);
  EXPECT_GT(count.flank, 10u);
  EXPECT_GT(count.rake_or_edge, 10u);
}
