// The active-zone hook of the Solver: held particles keep their state exactly while still acting
// as neighbours, the tool is never held, and a rule that holds nothing changes nothing.
#include <gtest/gtest.h>

#include <map>

#include "core/sph/solver.hpp"
#include "sph_test_blocks.hpp"

namespace sphcut::sph {
namespace {

constexpr double kDx = 1e-5;

// A free aluminium block struck from the left by a tool block at 20 m/s (as in test_sph_tool).
Solver make_impact() {
  const Material mat = find_material("Al6061-T6");
  ParticleSet p;
  testing::add_block(p, 20, 10, kDx, 0.0, 0.0, mat.density_kg_m3, ParticleKind::kWorkpiece);
  testing::add_block(p, 4, 6, kDx, -4.0 * kDx - 0.2 * kDx, 2.0 * kDx, mat.density_kg_m3, ParticleKind::kTool);
  SolverOptions opt;
  opt.threads = 1;
  Solver s(std::move(p), mat, opt, kDx);
  s.set_tool_velocity(20.0, 0.0);
  return s;
}

struct State {
  double x, y, vx, rho, sxx, t;
};
std::map<int, State> by_id(const ParticleSet& p) {
  std::map<int, State> m;
  for (std::size_t i = 0; i < p.size(); ++i)
    m[p.id[i]] = {p.x_m[i], p.y_m[i], p.vx_m_per_s[i], p.rho_kg_per_m3[i], p.sxx_pa[i], p.temperature_k[i]};
  return m;
}

TEST(ActiveZone, HeldParticlesKeepTheirStateExactly) {
  Solver solver = make_impact();
  const auto before = by_id(solver.particles());
  // Hold the far columns 13..19 of the 20 x 10 block (ids j * 20 + i), and (wrongly asked) every
  // tool particle.
  auto far = [](std::int32_t id) { return id < 200 && id % 20 >= 13; };
  std::size_t held_per_step = 0;
  solver.set_freeze_rule([&](const ParticleSet& p, double, std::vector<std::uint8_t>& frozen) {
    held_per_step = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      frozen[i] = far(p.id[i]) || p.kind[i] == static_cast<std::uint8_t>(ParticleKind::kTool);
      held_per_step += far(p.id[i]);
    }
  });
  const int steps = 60;
  for (int k = 0; k < steps; ++k) solver.step();
  const auto after = by_id(solver.particles());
  int held = 0, moved = 0;
  for (const auto& [id, b] : before) {
    const State& a = after.at(id);
    if (far(id)) {
      ++held;
      EXPECT_EQ(a.x, b.x);
      EXPECT_EQ(a.y, b.y);
      EXPECT_EQ(a.rho, b.rho);
      EXPECT_EQ(a.sxx, b.sxx);
      EXPECT_EQ(a.t, b.t);
    } else if (b.x < 3 * kDx) {
      moved += a.vx > 1.0;  // the struck face is pushed
    }
  }
  EXPECT_EQ(held, 7 * 10);
  EXPECT_GT(moved, 10);
  // the tool is never held: it moved rigidly, and the hook counted only workpiece particles
  for (std::size_t i = 0; i < solver.particles().size(); ++i) {
    if (solver.particles().kind[i] == static_cast<std::uint8_t>(ParticleKind::kTool)) {
      EXPECT_DOUBLE_EQ(solver.particles().vx_m_per_s[i], 20.0);
    }
  }
  EXPECT_EQ(held_per_step, std::size_t(held));
  EXPECT_DOUBLE_EQ(solver.frozen_particle_steps(), double(held * steps));
  EXPECT_LT(solver.tool_force_n_per_m().x(), 0.0);
}

TEST(ActiveZone, ARuleThatHoldsNothingChangesNothing) {
  Solver plain = make_impact(), hooked = make_impact();
  int calls = 0;
  hooked.set_freeze_rule([&](const ParticleSet&, double, std::vector<std::uint8_t>&) { ++calls; });
  for (int k = 0; k < 40; ++k) {
    plain.step();
    hooked.step();
  }
  EXPECT_EQ(calls, 40);
  EXPECT_EQ(hooked.frozen_particle_steps(), 0.0);
  const auto a = by_id(plain.particles()), b = by_id(hooked.particles());
  for (const auto& [id, s] : a) {
    EXPECT_EQ(s.x, b.at(id).x);
    EXPECT_EQ(s.sxx, b.at(id).sxx);
  }
  EXPECT_EQ(plain.tool_force_n_per_m(), hooked.tool_force_n_per_m());
}

}  // namespace
}  // namespace sphcut::sph
