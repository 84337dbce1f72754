#include "core/sph/tool_boundary.hpp"

#include <cmath>

#include "core/sph/kernel.hpp"
#include "core/sph/particles.hpp"

namespace sphcut::sph {
namespace {
template <class Kernel>
void extrapolate(const NeighbourGrid& grid, std::size_t n, const double* x, const double* y, const std::uint8_t* kind,
                 const double* rho, const Kernel kern, int threads, double* txx, double* tyy, double* txy) {
  constexpr auto kTool = static_cast<std::uint8_t>(ParticleKind::kTool);
#pragma omp parallel for schedule(dynamic, 64) num_threads(threads)
  for (std::size_t a = 0; a < n; ++a) {
    if (kind[a] != kTool) continue;
    IndexRange rows[3];
    grid.rows(a, rows);
    double sw = 0, wxx = 0, wyy = 0;
    for (const IndexRange& row : rows)
      for (std::int32_t b = row.begin; b < row.end; ++b) {
        if (kind[b] == kTool) continue;
        const double dx = x[a] - x[b], dy = y[a] - y[b];
        double w, f;
        kern.eval(std::sqrt(dx * dx + dy * dy), w, f);
        const double rho2 = w * rho[b] * rho[b];
        sw += w;
        wxx += rho2 * txx[b];
        wyy += rho2 * tyy[b];
      }
    // Only tool entries are written and only non-tool entries read: no race between threads.
    const double scale = sw > 0 ? 1.0 / (sw * rho[a] * rho[a]) : 0.0;
    txx[a] = tyy[a] = 0.5 * (wxx + wyy) * scale;
    txy[a] = 0.0;
  }
}
}  // namespace

void tool_boundary_stress(const NeighbourGrid& grid, std::size_t n, const double* x, const double* y,
                          const std::uint8_t* kind, const double* rho, KernelKind kernel, double h, int threads,
                          double* txx, double* tyy, double* txy) {
  if (kernel == KernelKind::kWendlandC2)
    extrapolate(grid, n, x, y, kind, rho, WendlandC2Kernel(h), threads, txx, tyy, txy);
  else
    extrapolate(grid, n, x, y, kind, rho, CubicSplineKernel(h), threads, txx, tyy, txy);
}

}  // namespace sphcut::sph
