// The Coulomb bound on the tool particles' wall (tool_wall_friction.hpp), on one evaluation's
// pair sums: the bounded traction, momentum, and the power identity that keeps the energy ledger
// closed. The pair sums here are brute force over all pairs, independent of the fused pass.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "core/sph/kernel.hpp"
#include "core/sph/neighbour_grid.hpp"
#include "core/sph/tool_wall_friction.hpp"
#include "tests/unit/sph/sph_test_blocks.hpp"

namespace sphcut::sph {
namespace {

constexpr auto kTool = static_cast<std::uint8_t>(ParticleKind::kTool);

// Tool rows under a material layer, in the grid's sorted order, with random stress terms and
// velocities (the tool moving rigidly), and the stress part of the pair sums of the fused pass:
// a = sum_b m_b (C_a + C_b) grad_a W_ab, L = sum_b V_b (v_b - v_a) (x) grad_a W_ab (B = I), and
// the tool's contact-power sums G = sum_b m_b (v_a - v_b) (x) grad_a W_ab over material b.
struct WallScene {
  double dx = 1e-5, h = 1.3e-5, rho = 2700;
  std::size_t n = 0;
  NeighbourGrid grid;
  std::vector<double> x, y, vx, vy, m, vol, cxx, cxy, cyx, cyy, bxx, bxy, byy;
  std::vector<std::uint8_t> kind;
  std::vector<std::int32_t> id;
  std::vector<double> ax, ay, lxx, lxy, lyx, lyy, gxx, gxy, gyx, gyy;

  explicit WallScene(unsigned seed, double pressure_pa) {
    ParticleSet p;
    testing::add_block(p, 14, 3, dx, 0.0, -3 * dx, rho, ParticleKind::kTool);
    testing::add_block(p, 10, 4, dx, 2 * dx, 0.0, rho, ParticleKind::kWorkpiece);
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-1, 1);
    for (std::size_t i = 0; i < p.size(); ++i)
      if (p.kind[i] != kTool) p.x_m[i] += 0.1 * dx * u(rng), p.y_m[i] += 0.1 * dx * u(rng);
    grid.build(p.x_m.data(), p.y_m.data(), p.size(), 2 * h);
    n = p.size();
    for (std::size_t k = 0; k < n; ++k) {
      const auto i = std::size_t(grid.order()[k]);
      x.push_back(p.x_m[i]);
      y.push_back(p.y_m[i]);
      kind.push_back(p.kind[i]);
      id.push_back(p.id[i]);
    }
    const double inv_rho2 = 1.0 / (rho * rho);
    for (std::size_t a = 0; a < n; ++a) {
      const bool tool = kind[a] == kTool;
      vx.push_back(tool ? -10.0 : 3.0 * u(rng));
      vy.push_back(tool ? 0.0 : 3.0 * u(rng));
      m.push_back(rho * dx * dx);
      vol.push_back(dx * dx);
      // sigma = s - p I: the layer pressed (p > 0 on average) with random shear of the same order
      const double p_a = pressure_pa * (1 + 0.5 * u(rng)), s_xx = 0.3 * pressure_pa * u(rng);
      const double s_xy = pressure_pa * u(rng);
      cxx.push_back((s_xx - p_a) * inv_rho2);
      cyy.push_back((-s_xx - p_a) * inv_rho2);
      cxy.push_back(s_xy * inv_rho2);
      cyx.push_back(s_xy * inv_rho2);
      bxx.push_back(1);
      bxy.push_back(0);
      byy.push_back(1);
    }
    for (auto* v : {&ax, &ay, &lxx, &lxy, &lyx, &lyy, &gxx, &gxy, &gyx, &gyy}) v->assign(n, 0.0);
    const WendlandC2Kernel kern(h);
    for (std::size_t a = 0; a < n; ++a)
      for (std::size_t b = 0; b < n; ++b) {
        if (a == b) continue;
        const double rx = x[a] - x[b], ry = y[a] - y[b];
        double w, f;
        kern.eval(std::hypot(rx, ry), w, f);
        const double gx = f * rx, gy = f * ry;
        ax[a] += m[b] * ((cxx[a] + cxx[b]) * gx + (cxy[a] + cxy[b]) * gy);
        ay[a] += m[b] * ((cyx[a] + cyx[b]) * gx + (cyy[a] + cyy[b]) * gy);
        const double dvx = vx[b] - vx[a], dvy = vy[b] - vy[a];
        lxx[a] += vol[b] * dvx * gx;
        lxy[a] += vol[b] * dvx * gy;
        lyx[a] += vol[b] * dvy * gx;
        lyy[a] += vol[b] * dvy * gy;
        if (kind[a] == kTool && kind[b] != kTool) {
          gxx[a] -= m[b] * dvx * gx;
          gxy[a] -= m[b] * dvx * gy;
          gyx[a] -= m[b] * dvy * gx;
          gyy[a] -= m[b] * dvy * gy;
        }
      }
  }

  // Force on the tool particle a from the material (the negative of what it exerts).
  Eigen::Vector2d tool_particle_force(std::size_t a) const {
    Eigen::Vector2d f(0, 0);
    const WendlandC2Kernel kern(h);
    for (std::size_t b = 0; b < n; ++b) {
      if (kind[b] == kTool) continue;
      const double rx = x[a] - x[b], ry = y[a] - y[b];
      double w, fk;
      kern.eval(std::hypot(rx, ry), w, fk);
      const double gx = fk * rx, gy = fk * ry;
      f += m[a] * m[b] * Eigen::Vector2d((cxx[a] + cxx[b]) * gx + (cxy[a] + cxy[b]) * gy,
                                         (cyx[a] + cyx[b]) * gx + (cyy[a] + cyy[b]) * gy);
    }
    return f;
  }

  // Every tool particle faces up (outward normal +y).
  WallFriction wall(double mu) const {
    WallFriction w;
    w.mu = mu;
    std::int32_t max_id = 0;
    for (std::int32_t i : id) max_id = std::max(max_id, i);
    w.normal_of_id.assign(std::size_t(max_id) + 1, Eigen::Vector2d::Zero());
    for (std::size_t a = 0; a < n; ++a)
      if (kind[a] == kTool) w.normal_of_id[std::size_t(id[a])] = Eigen::Vector2d(0, 1);
    return w;
  }

  WallFrictionStats apply(const WallFriction& w) {
    const WallFrictionInputs in{x.data(),   y.data(),   vx.data(),  vy.data(),  m.data(),   vol.data(),
                                kind.data(), id.data(), cxx.data(), cxy.data(), cyx.data(), cyy.data(),
                                bxx.data(), bxy.data(), byy.data()};
    const WallFrictionOutputs out{ax.data(),  ay.data(),  lxx.data(), lxy.data(), lyx.data(),
                                  lyy.data(), gxx.data(), gxy.data(), gyx.data(), gyy.data()};
    return bound_tool_wall_traction(grid, n, in, out, w, KernelKind::kWendlandC2, h);
  }

  // Power of all internal forces on all particles, sum m a.v; the material's stress power
  // sum_b m_b (sigma_b / rho_b) : L_b (equal densities: sigma / rho = rho C); the tool's
  // borrowed-stress power sum_a m_a C_a : G_a (the ledger's contact term).
  double force_power() const {
    double p = 0;
    for (std::size_t a = 0; a < n; ++a) p += m[a] * (ax[a] * vx[a] + ay[a] * vy[a]);
    return p;
  }
  double material_stress_power() const {
    double p = 0;
    for (std::size_t a = 0; a < n; ++a)
      if (kind[a] != kTool)
        p += m[a] * rho * (cxx[a] * lxx[a] + cxy[a] * lxy[a] + cyx[a] * lyx[a] + cyy[a] * lyy[a]);
    return p;
  }
  double tool_stress_power() const {
    double p = 0;
    for (std::size_t a = 0; a < n; ++a)
      if (kind[a] == kTool) p += m[a] * (cxx[a] * gxx[a] + cxy[a] * gxy[a] + cyx[a] * gyx[a] + cyy[a] * gyy[a]);
    return p;
  }
};

TEST(ToolWallFriction, BoundsEachToolParticlesTractionByMuTimesItsPressure) {
  for (const double mu : {0.0, 0.3, 1.0}) {
    WallScene s(7, 200e6);
    std::vector<Eigen::Vector2d> before(s.n);
    for (std::size_t a = 0; a < s.n; ++a)
      if (s.kind[a] == kTool) before[a] = s.tool_particle_force(a);
    const std::vector<double> ax0 = s.ax, ay0 = s.ay;
    const WallFrictionStats stats = s.apply(s.wall(mu));
    long touched = 0, pressed = 0;
    for (std::size_t a = 0; a < s.n; ++a) {
      if (s.kind[a] != kTool) continue;
      // the force on the tool particle from the material, and what the bound added to it
      const Eigen::Vector2d was = before[a];
      const Eigen::Vector2d f_on_tool = was + s.m[a] * Eigen::Vector2d(s.ax[a] - ax0[a], s.ay[a] - ay0[a]);
      if (was.norm() == 0) continue;
      ++touched;
      // force on the material from this particle = -f_on_tool; its normal part pushes along +y
      const double normal = -f_on_tool.y(), tangential = std::abs(f_on_tool.x());
      const double scale = was.norm();
      if (-was.y() < 0) {  // the wall would pull: it lets go entirely
        EXPECT_NEAR(f_on_tool.norm(), 0.0, 1e-12 * scale);
        continue;
      }
      ++pressed;
      EXPECT_NEAR(normal, -was.y(), 1e-12 * scale);  // the pressure is untouched
      EXPECT_LE(tangential, mu * normal + 1e-12 * scale);
      if (std::abs(was.x()) <= mu * normal)  // within the cone: sticks, unchanged
        EXPECT_NEAR(f_on_tool.x(), was.x(), 1e-12 * scale);
      else  // slips at the bound, in its own direction
        EXPECT_NEAR(f_on_tool.x(), std::copysign(mu * normal, was.x()), 1e-12 * scale);
    }
    EXPECT_GT(touched, 10);
    EXPECT_GT(pressed, 5);
    EXPECT_GT(stats.slipping_particles, 0);
  }
}

TEST(ToolWallFriction, KeepsMomentumAndTheStressPowerIdentityToRoundOff) {
  // Before and after the bound: the pairs' force power equals the material's stress power
  // (with the opposite sign) plus the tool's borrowed-stress power, pair by pair. The ledger
  // stays closed because all three move together.
  for (const unsigned seed : {1u, 2u, 3u}) {
    WallScene s(seed, 150e6);
    const double balance0 = s.force_power() + s.material_stress_power() - s.tool_stress_power();
    const double scale = std::abs(s.force_power()) + std::abs(s.material_stress_power());
    EXPECT_NEAR(balance0, 0.0, 1e-10 * scale);  // the identity holds for the unbounded sums
    std::vector<double> ax0 = s.ax, ay0 = s.ay;
    const double fp0 = s.force_power();
    const WallFrictionStats stats = s.apply(s.wall(0.2));
    ASSERT_GT(stats.slipping_particles, 0);
    double px = 0, py = 0, pscale = 0;
    for (std::size_t a = 0; a < s.n; ++a) {
      px += s.m[a] * (s.ax[a] - ax0[a]);
      py += s.m[a] * (s.ay[a] - ay0[a]);
      pscale += s.m[a] * std::hypot(ax0[a], ay0[a]);
    }
    EXPECT_NEAR(px, 0.0, 1e-13 * pscale);
    EXPECT_NEAR(py, 0.0, 1e-13 * pscale);
    EXPECT_GT(std::abs(s.force_power() - fp0), 1e-3 * scale);  // the bound did change the power
    const double balance = s.force_power() + s.material_stress_power() - s.tool_stress_power();
    EXPECT_NEAR(balance, 0.0, 1e-10 * scale);
  }
}

TEST(ToolWallFriction, AnInfiniteCoefficientOnlyLetsGoWhereTheWallWouldPull) {
  // No adhesion: per-particle mu = +infinity keeps every pressed particle's traction as it was
  // (sticking, however large its shear) and releases the ones that would pull: a pressed layer
  // and a layer in tension.
  long pressed = 0, pulled = 0;
  for (const double pressure_pa : {200e6, -200e6}) {
    WallScene s(7, pressure_pa);
    std::vector<Eigen::Vector2d> before(s.n);
    for (std::size_t a = 0; a < s.n; ++a)
      if (s.kind[a] == kTool) before[a] = s.tool_particle_force(a);
    const std::vector<double> ax0 = s.ax, ay0 = s.ay;
    WallFriction w = s.wall(0.0);  // the shared coefficient 0 would make every particle slip
    w.mu_of_id.assign(w.normal_of_id.size(), std::numeric_limits<double>::infinity());
    const WallFrictionStats stats = s.apply(w);
    for (std::size_t a = 0; a < s.n; ++a) {
      if (s.kind[a] != kTool || before[a].norm() == 0) continue;
      const Eigen::Vector2d f_on_tool =
          before[a] + s.m[a] * Eigen::Vector2d(s.ax[a] - ax0[a], s.ay[a] - ay0[a]);
      const double scale = before[a].norm();
      if (-before[a].y() < 0) {
        EXPECT_NEAR(f_on_tool.norm(), 0.0, 1e-12 * scale);
        ++pulled;
      } else {
        EXPECT_NEAR((f_on_tool - before[a]).norm(), 0.0, 1e-12 * scale);
        ++pressed;
      }
    }
    EXPECT_EQ(stats.released_particles, stats.slipping_particles);  // nothing slipped: only releases
  }
  EXPECT_GT(pressed, 5);
  EXPECT_GT(pulled, 5);
}

TEST(ToolWallFriction, ParticlesWithoutANormalAreLeftAlone) {
  WallScene s(4, 200e6);
  const auto ax0 = s.ax, lxx0 = s.lxx;
  WallFriction none = s.wall(0.0);
  for (auto& nrm : none.normal_of_id) nrm.setZero();
  const WallFrictionStats stats = s.apply(none);
  EXPECT_EQ(stats.slipping_particles, 0);
  EXPECT_EQ(s.ax, ax0);
  EXPECT_EQ(s.lxx, lxx0);
}

}  // namespace
}  // namespace sphcut::sph
