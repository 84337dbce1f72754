// The penetration floor of the particle contact: only particles deeper than the floor and moving
// further in are touched; their inward velocity relative to the tool goes, nothing else; and the
// kinetic energy change is the tool's work less the dissipation it reports (a closed ledger).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/common/error.hpp"
#include "core/sph/cutting/penetration_stop.hpp"
#include "core/sph/cutting/workpiece_scene.hpp"

using namespace sphcut::sph;
using Eigen::Vector2d;

namespace {
double kinetic(const ParticleSet& ps) {
  double e = 0;
  for (std::size_t i = 0; i < ps.size(); ++i)
    e += 0.5 * ps.mass_kg_per_m[i] * (ps.vx_m_per_s[i] * ps.vx_m_per_s[i] + ps.vy_m_per_s[i] * ps.vy_m_per_s[i]);
  return e;
}
}  // namespace

TEST(PenetrationStop, RemovesOnlyTheInwardRelativeVelocityOfDeepParticles) {
  ToolProfile tool({5, 7, 20e-6, 0, 0});
  const double dx = 10e-6, v = 30;
  PenetrationStop stop(tool, 0.25 * dx, {-v, 0});
  const ToolDistance face = tool.query(150e-6 * tool.rake_direction());  // a point of the rake face
  const Vector2d on_rake = face.closest_m, n = face.normal;
  ASSERT_NEAR(n.dot(tool.rake_normal()), 1, 1e-12);
  const Vector2d v_tool(-v, 0);
  // 0.5 dx deep, moving in at 4 m/s relative to the tool and sliding along the face at 7 m/s
  const Vector2d v_in = v_tool - 4.0 * n + 7.0 * tool.rake_direction();
  const Vector2d dv = stop.velocity_change(tool.query(on_rake - 0.5 * dx * n), v_in);
  EXPECT_NEAR((v_in + dv - v_tool).dot(n), 0, 1e-12);                      // no normal relative motion left
  EXPECT_NEAR((v_in + dv).dot(tool.rake_direction()), v_in.dot(tool.rake_direction()), 1e-12);  // slip kept
  // moving out, or shallower than the floor, or outside: untouched
  EXPECT_EQ(stop.velocity_change(tool.query(on_rake - 0.5 * dx * n), v_tool + 4.0 * n).norm(), 0);
  EXPECT_EQ(stop.velocity_change(tool.query(on_rake - 0.2 * dx * n), v_in).norm(), 0);
  EXPECT_EQ(stop.velocity_change(tool.query(on_rake + 0.2 * dx * n), v_in).norm(), 0);
  EXPECT_THROW(PenetrationStop(tool, 0, {-v, 0}), sphcut::InvalidArgument);
}

TEST(PenetrationStop, KineticEnergyChangeIsToolWorkLessDissipation) {
  ToolProfile tool({0, 7, 20e-6, 100e-6, 0});  // a worn tool: rake face, edge, land, clearance face
  SceneOptions o;
  o.feed_m = 100e-6;
  o.particles_per_feed = 10;
  const SceneLayout s = plan_scene(o, tool);
  const double v = 60, t = 2e-6;
  const Vector2d origin = tool_position_m(s, v, t);
  PenetrationStop stop(tool, 0.25 * s.dx_m, {-v, 0});
  // Particles scattered in and around the tool tip, moving every which way.
  ParticleSet ps;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> pos(-60e-6, 160e-6), vel(-200, 200);
  for (int k = 0; k < 400; ++k) {
    ps.x_m.push_back(origin.x() + pos(rng));
    ps.y_m.push_back(origin.y() + pos(rng));
    ps.vx_m_per_s.push_back(vel(rng));
    ps.vy_m_per_s.push_back(vel(rng));
    ps.mass_kg_per_m.push_back(1e-7 * (1 + k % 3));
    ps.kind.push_back(std::uint8_t(k % 10 == 0 ? ParticleKind::kTool : ParticleKind::kWorkpiece));
  }
  const ParticleSet before = ps;
  const double ke0 = kinetic(ps);
  const PenetrationStopStep r = stop.apply(ps, origin);
  ASSERT_GT(r.stopped, 10u);
  EXPECT_NEAR(kinetic(ps) - ke0, r.tool_work_j_per_m - r.dissipated_j_per_m, 1e-12 * ke0);
  EXPECT_GT(r.dissipated_j_per_m, 0);
  Vector2d momentum(0, 0), by_face(0, 0);
  std::size_t changed = 0;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    const Vector2d dv(ps.vx_m_per_s[i] - before.vx_m_per_s[i], ps.vy_m_per_s[i] - before.vy_m_per_s[i]);
    momentum += ps.mass_kg_per_m[i] * dv;
    if (dv.norm() == 0) continue;
    ++changed;
    EXPECT_EQ(ps.kind[i], std::uint8_t(ParticleKind::kWorkpiece));
    const ToolDistance q = tool.query(Vector2d(ps.x_m[i], ps.y_m[i]) - origin);
    EXPECT_NEAR(q.distance_m, -0.25 * s.dx_m, 1e-15);  // put back on the floor
    EXPECT_NEAR((Vector2d(ps.vx_m_per_s[i], ps.vy_m_per_s[i]) - Vector2d(-v, 0)).dot(q.normal), 0, 1e-9);
  }
  EXPECT_EQ(changed, r.stopped);
  // every workpiece particle now lies at or above the floor; the ones deeper before were moved
  std::size_t deep_before = 0;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (ps.kind[i] != std::uint8_t(ParticleKind::kWorkpiece)) continue;
    deep_before += tool.signed_distance_m(Vector2d(before.x_m[i], before.y_m[i]) - origin) < -0.25 * s.dx_m;
    EXPECT_GE(tool.signed_distance_m(Vector2d(ps.x_m[i], ps.y_m[i]) - origin), -0.25 * s.dx_m - 1e-15);
  }
  EXPECT_EQ(r.moved, deep_before);
  EXPECT_GT(r.moved, r.stopped);  // some were moving out already
  for (const auto& f : r.impulse_by_face) by_face += f;
  // action = reaction, and the split by face adds up
  EXPECT_NEAR((momentum + r.impulse_on_tool_n_s_per_m).norm(), 0, 1e-12 * momentum.norm());
  EXPECT_NEAR((by_face - r.impulse_on_tool_n_s_per_m).norm(), 0, 1e-12 * momentum.norm());
}
