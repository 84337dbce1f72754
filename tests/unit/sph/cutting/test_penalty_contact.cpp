// Penalty contact: normal force from penetration, Coulomb friction on the projected tangential
// velocity, and action = reaction between the particles and the tool.
#include <gtest/gtest.h>

#include <cmath>

#include "core/common/error.hpp"
#include "core/sph/cutting/penalty_contact.hpp"

using namespace sphcut::sph;
using Eigen::Vector2d;

namespace {
SceneLayout layout_for(const ToolProfile& tool) {
  SceneOptions o;
  o.feed_m = 100e-6;
  o.particles_per_feed = 5;
  return plan_scene(o, tool);
}
}  // namespace

TEST(PenaltyContact, NormalForceIsStiffnessTimesPenetration) {
  ToolProfile tool({10, 7, 0, 0, 0});
  const auto s = layout_for(tool);
  const double e = 70e9;
  PenaltyContact c(tool, s, 10, e, {1.0, 0.0, 0.0, 0.5, 0.01});
  const Vector2d p = 100e-6 * tool.rake_direction() + 0.2 * s.dx_m * tool.rake_normal();
  const Vector2d f = c.particle_force(p, {0, 0}, 1e-6);
  EXPECT_NEAR(f.norm(), e * 0.3 * s.dx_m, 1e-6 * f.norm());
  EXPECT_NEAR(f.normalized().dot(tool.rake_normal()), 1, 1e-12);
  EXPECT_EQ(c.particle_force(100e-6 * tool.rake_direction() + 0.6 * s.dx_m * tool.rake_normal(), {0, 0}, 1e-6).norm(), 0);
}

TEST(PenaltyContact, FrictionActsOnlyOnTheProjectedTangentialVelocity) {
  ToolProfile tool({10, 7, 0, 0, 0});
  const auto s = layout_for(tool);
  const double mu = 0.4;
  PenaltyContact c(tool, s, 10, 70e9, {1.0, 0.0, mu, 0.5, 0.01});
  const Vector2d p = 100e-6 * tool.rake_direction() + 0.1 * s.dx_m * tool.rake_normal();
  // sliding up the rake face at 5 m/s >> regularisation speed: |Ft| = mu |Fn|, opposing the slip
  const Vector2d f = c.particle_force(p, 5.0 * tool.rake_direction(), 1e-6);
  const double fn = f.dot(tool.rake_normal()), ft = f.dot(tool.rake_direction());
  EXPECT_NEAR(ft / fn, -mu, 1e-3 * mu);
  // pure normal approach along the inclined normal, friction on: no tangential force at all
  // (a component-wise "tangential velocity" would give one here)
  const Vector2d g = c.particle_force(p, -2.0 * tool.rake_normal(), 1e-6);
  EXPECT_NEAR(g.dot(tool.rake_direction()), 0, 1e-9 * g.norm());
}

TEST(PenaltyContact, ToolForceIsMinusTheSumOfParticleForces) {
  ToolProfile tool({0, 7, 10e-6, 0, 0});
  const auto s = layout_for(tool);
  PenaltyContact c(tool, s, 10, 70e9, {1.0, 0.2, 0.3, 0.5, 0.01});
  ParticleSet ps;
  const double t = 1e-6;
  const Eigen::Vector2d origin = tool_position_m(s, 10, t);
  for (int k = 0; k < 20; ++k) {  // a column straddling the rake face
    ps.x_m.push_back(origin.x() - 10e-6 - 2e-6 * (k % 5));
    ps.y_m.push_back(origin.y() + 15e-6 + 8e-6 * k);
    ps.vx_m_per_s.push_back(0.5 * k);
    ps.vy_m_per_s.push_back(1.0);
    ps.mass_kg_per_m.push_back(1e-6 * (1 + k));
    ps.kind.push_back(std::uint8_t(ParticleKind::kWorkpiece));
  }
  std::vector<double> ax(ps.size(), 0), ay(ps.size(), 0);
  const Vector2d f_tool = c(ps, ax, ay, t);
  double sx = 0, sy = 0;
  for (std::size_t i = 0; i < ps.size(); ++i) sx += ax[i] * ps.mass_kg_per_m[i], sy += ay[i] * ps.mass_kg_per_m[i];
  EXPECT_GT(f_tool.x(), 0);  // material pushes the tool back against its motion (-x)
  EXPECT_NEAR(f_tool.x(), -sx, 1e-9 * std::abs(sx));
  EXPECT_NEAR(f_tool.y(), -sy, 1e-9 * std::abs(sx));
}

// A negative standoff makes the spring a backstop for the particle contact: nothing at the surface
// or just inside it, the normal law beyond the given depth, through the quick cull of the sweep too.
TEST(PenaltyContact, NegativeStandoffActsOnlyDeeperInsideTheTool) {
  ToolProfile tool({0, 7, 0, 0, 0});  // sharp: the rake line passes through the tool-frame origin
  const auto s = layout_for(tool);
  const double e = 70e9;
  PenaltyContact c(tool, s, 10, e, {1.0, 0.0, 0.0, -0.25, 0.01});
  const Vector2d on_rake = 100e-6 * tool.rake_direction();
  EXPECT_EQ(c.particle_force(on_rake + 0.1 * s.dx_m * tool.rake_normal(), {0, 0}, 1e-6).norm(), 0);   // outside
  EXPECT_EQ(c.particle_force(on_rake - 0.2 * s.dx_m * tool.rake_normal(), {0, 0}, 1e-6).norm(), 0);   // 0.2 dx in
  const Vector2d f = c.particle_force(on_rake - 0.75 * s.dx_m * tool.rake_normal(), {0, 0}, 1e-6);  // 0.75 dx in
  EXPECT_NEAR(f.norm(), e * 0.5 * s.dx_m, 1e-6 * f.norm());
  EXPECT_NEAR(f.normalized().dot(tool.rake_normal()), 1, 1e-12);  // pushed out
  // the same particle through the sweep (world frame, tool at its t = 0 position)
  ParticleSet ps;
  const Vector2d w = tool_position_m(s, 10, 0) + on_rake - 0.75 * s.dx_m * tool.rake_normal();
  ps.x_m.push_back(w.x());
  ps.y_m.push_back(w.y());
  ps.vx_m_per_s.push_back(-10);  // moving with the tool
  ps.vy_m_per_s.push_back(0);
  ps.mass_kg_per_m.push_back(1e-6);
  ps.kind.push_back(std::uint8_t(ParticleKind::kWorkpiece));
  std::vector<double> ax(1, 0), ay(1, 0);
  const Vector2d f_tool = c(ps, ax, ay, 0);
  EXPECT_NEAR(f_tool.norm(), f.norm(), 1e-9 * f.norm());
  EXPECT_THROW(PenaltyContact(tool, s, 10, e, {1.0, 0.0, 0.0, -1.5, 0.01}), sphcut::InvalidArgument);
}
