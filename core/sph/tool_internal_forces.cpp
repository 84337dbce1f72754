#include "core/sph/tool_internal_forces.hpp"

#include <cmath>

#include "core/sph/artificial_stress.hpp"
#include "core/sph/kernel.hpp"
#include "core/sph/particles.hpp"

namespace sphcut::sph {
namespace {
constexpr auto kTool = static_cast<std::uint8_t>(ParticleKind::kTool);

template <class Kernel>
void cross_pairs(const NeighbourGrid& grid, std::size_t n, const ToolPairTerms& in,
                 const std::vector<std::uint8_t>& group_of_id, const Kernel& kern,
                 std::vector<Eigen::Vector2d>& by_group) {
  auto group = [&](std::size_t i) {
    const auto id = std::size_t(in.id[i]);
    return id < group_of_id.size() ? std::size_t(group_of_id[id]) : std::size_t(0);
  };
  const bool with_as = in.rxx && in.inv_w_dx > 0;
  // Only particles with a borrowed stress push: those with material within reach. A pair of two
  // such particles is taken from its lower index; one with a stress-free partner from its loaded end.
  auto loaded = [&](std::size_t i) {
    return in.cxx[i] != 0 || in.cxy[i] != 0 || in.cyx[i] != 0 || in.cyy[i] != 0 ||
           (with_as && (in.rxx[i] != 0 || in.rxy[i] != 0 || in.ryy[i] != 0));
  };
  for (std::size_t a = 0; a < n; ++a) {
    if (in.kind[a] != kTool || !loaded(a)) continue;
    const std::size_t ga = group(a);
    IndexRange rows[3];
    grid.rows(a, rows);
    for (const IndexRange& row : rows)
      for (std::int32_t b = row.begin; b < row.end; ++b) {
        if (in.kind[b] != kTool || std::size_t(b) == a || (std::size_t(b) < a && loaded(std::size_t(b)))) continue;
        const std::size_t gb = group(std::size_t(b));
        if (gb == ga) continue;
        const double dx = in.x_m[a] - in.x_m[b], dy = in.y_m[a] - in.y_m[b];
        double w, f;
        kern.eval(std::sqrt(dx * dx + dy * dy), w, f);
        if (f == 0) continue;
        const double gx = f * dx, gy = f * dy;  // grad_a W_ab
        double pxx = in.cxx[a] + in.cxx[b], pxy = in.cxy[a] + in.cxy[b];
        double pyx = in.cyx[a] + in.cyx[b], pyy = in.cyy[a] + in.cyy[b];
        if (with_as) {
          const double fw = w * in.inv_w_dx;
          const double fn = in.artificial_stress_closing ? artificial_stress_closing_factor(fw, in.artificial_stress_n)
                                                         : artificial_stress_factor(fw, in.artificial_stress_n);
          const double qxy = fn * (in.rxy[a] + in.rxy[b]);
          pxx += fn * (in.rxx[a] + in.rxx[b]);
          pxy += qxy;
          pyx += qxy;
          pyy += fn * (in.ryy[a] + in.ryy[b]);
        }
        const double mm = in.mass[a] * in.mass[b];
        const Eigen::Vector2d on_a = mm * Eigen::Vector2d(pxx * gx + pxy * gy, pyx * gx + pyy * gy);
        by_group[ga] += on_a;
        by_group[gb] -= on_a;
      }
  }
}

}  // namespace

void cross_group_tool_forces(const NeighbourGrid& grid, std::size_t n, const ToolPairTerms& in,
                             const std::vector<std::uint8_t>& group_of_id, KernelKind kernel, double h_m,
                             std::vector<Eigen::Vector2d>& by_group) {
  for (auto& f : by_group) f.setZero();
  if (kernel == KernelKind::kWendlandC2)
    cross_pairs(grid, n, in, group_of_id, WendlandC2Kernel(h_m), by_group);
  else
    cross_pairs(grid, n, in, group_of_id, CubicSplineKernel(h_m), by_group);
}

}  // namespace sphcut::sph
