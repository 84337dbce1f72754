#include "core/sph/tool_wall_friction.hpp"

#include <algorithm>
#include <cmath>

#include "core/sph/kernel.hpp"
#include "core/sph/particles.hpp"

namespace sphcut::sph {
namespace {
constexpr auto kTool = static_cast<std::uint8_t>(ParticleKind::kTool);

// One pair (material b, tool a) as the fused pass summed it for b: g = grad_b W_ba and the stress
// part of the force on b, m_b m_a (C_b + C_a) g.
struct Pair {
  std::int32_t b;
  Eigen::Vector2d g, force;
};

// What the bound takes out of a force or a velocity: slip times its tangential part, release
// times its normal part.
inline Eigen::Vector2d taken_out(const Eigen::Vector2d& v, const Eigen::Vector2d& n, double slip, double release) {
  const double vn = v.dot(n);
  return slip * (v - vn * n) + release * vn * n;
}

template <class Kernel>
WallFrictionStats bound(const NeighbourGrid& grid, std::size_t n, const WallFrictionInputs& in,
                        const WallFrictionOutputs& out, const WallFriction& wall, const Kernel& kern) {
  WallFrictionStats stats;
  std::vector<Pair> pairs;
  for (std::size_t a = 0; a < n; ++a) {
    if (in.kind[a] != kTool) continue;
    const auto id = std::size_t(in.id[a]);
    if (id >= wall.normal_of_id.size()) continue;
    const Eigen::Vector2d nrm = wall.normal_of_id[id];
    if (nrm.squaredNorm() == 0) continue;
    pairs.clear();
    Eigen::Vector2d total(0, 0);
    IndexRange rows[3];
    grid.rows(a, rows);
    for (const IndexRange& row : rows)
      for (std::int32_t b = row.begin; b < row.end; ++b) {
        if (in.kind[b] == kTool) continue;
        const double dx = in.x_m[b] - in.x_m[a], dy = in.y_m[b] - in.y_m[a];
        double w, f;
        kern.eval(std::sqrt(dx * dx + dy * dy), w, f);
        if (f == 0) continue;
        const Eigen::Vector2d g(f * dx, f * dy);
        const double mm = in.mass[a] * in.mass[b];
        const double pxx = in.cxx[b] + in.cxx[a], pxy = in.cxy[b] + in.cxy[a];
        const double pyx = in.cyx[b] + in.cyx[a], pyy = in.cyy[b] + in.cyy[a];
        const Pair p{b, g, mm * Eigen::Vector2d(pxx * g.x() + pxy * g.y(), pyx * g.x() + pyy * g.y())};
        total += p.force;
        pairs.push_back(p);
      }
    // Coulomb on the particle's whole stress traction: pressing (N > 0) bounds the tangential
    // part; a wall that would pull (N < 0) lets go, its normal part too.
    const double normal = total.dot(nrm);
    const double tangential = (total - normal * nrm).norm();
    const double mu = id < wall.mu_of_id.size() ? wall.mu_of_id[id] : wall.mu;
    const double limit = std::isinf(mu) ? (normal > 0 ? mu : 0.0) : mu * std::max(normal, 0.0);
    const double release = normal < 0 ? 1.0 : 0.0;
    if (tangential <= limit && release == 0) continue;
    const double slip = tangential > limit ? 1.0 - limit / tangential : 0.0;  // 1 - lambda
    ++stats.slipping_particles;
    stats.released_particles += release > 0;
    const double inv_ma = 1.0 / in.mass[a];
    const Eigen::Vector2d va(in.vx[a], in.vy[a]);
    const double vol_a = in.volume[a];
    for (const Pair& p : pairs) {
      const std::int32_t b = p.b;
      const Eigen::Vector2d df = -taken_out(p.force, nrm, slip, release);  // on b; the tool particle gets -df
      out.ax[b] += df.x() / in.mass[b];
      out.ay[b] += df.y() / in.mass[b];
      out.ax[a] -= df.x() * inv_ma;
      out.ay[a] -= df.y() * inv_ma;
      // The same parts of the relative velocity v_a - v_b: off b's velocity gradient (raw term
      // V_a (v_a - v_b) (x) g, times b's B) and off the tool's contact-power sum
      // (m_b (v_a - v_b) (x) grad_a W_ab, grad_a W_ab = -g).
      const Eigen::Vector2d t = taken_out(va - Eigen::Vector2d(in.vx[b], in.vy[b]), nrm, slip, release);
      const double rxx = -vol_a * t.x() * p.g.x(), rxy = -vol_a * t.x() * p.g.y();
      const double ryx = -vol_a * t.y() * p.g.x(), ryy = -vol_a * t.y() * p.g.y();
      const double bxx = in.bxx[b], bxy = in.bxy[b], byy = in.byy[b];
      out.lxx[b] += rxx * bxx + rxy * bxy;
      out.lxy[b] += rxx * bxy + rxy * byy;
      out.lyx[b] += ryx * bxx + ryy * bxy;
      out.lyy[b] += ryx * bxy + ryy * byy;
      const double mb = in.mass[b];
      out.g_xx[a] += mb * t.x() * p.g.x();
      out.g_xy[a] += mb * t.x() * p.g.y();
      out.g_yx[a] += mb * t.y() * p.g.x();
      out.g_yy[a] += mb * t.y() * p.g.y();
    }
  }
  return stats;
}

}  // namespace

WallFrictionStats bound_tool_wall_traction(const NeighbourGrid& grid, std::size_t n, const WallFrictionInputs& in,
                                           const WallFrictionOutputs& out, const WallFriction& wall, KernelKind kernel,
                                           double h_m) {
  if (kernel == KernelKind::kWendlandC2) return bound(grid, n, in, out, wall, WendlandC2Kernel(h_m));
  return bound(grid, n, in, out, wall, CubicSplineKernel(h_m));
}

}  // namespace sphcut::sph
