#include "core/sph/tool_boundary.hpp"

#include <cmath>
#include <vector>

#include "core/sph/chunked_sums.hpp"
#include "core/sph/kernel.hpp"
#include "core/sph/particles.hpp"

namespace sphcut::sph {
namespace {
constexpr auto kTool = static_cast<std::uint8_t>(ParticleKind::kTool);

// Calls visit(b, dx, dy, w, f) for every non-tool neighbour b of tool particle a (dx, dy = x_a - x_b;
// W and F = (dW/dr)/r of the kernel): the one neighbour loop of both tool-wall sums.
template <class Kernel, class Visit>
inline void for_material_neighbours(const NeighbourGrid& grid, std::size_t a, const double* x, const double* y,
                                    const std::uint8_t* kind, const Kernel& kern, Visit&& visit) {
  IndexRange rows[3];
  grid.rows(a, rows);
  for (const IndexRange& row : rows)
    for (std::int32_t b = row.begin; b < row.end; ++b) {
      if (kind[b] == kTool) continue;
      const double dx = x[a] - x[b], dy = y[a] - y[b];
      double w, f;
      kern.eval(std::sqrt(dx * dx + dy * dy), w, f);
      visit(b, dx, dy, w, f);
    }
}

template <class Kernel>
void extrapolate(const NeighbourGrid& grid, const std::vector<std::uint32_t>& tools, const double* x,
                 const double* y, const std::uint8_t* kind, const double* rho, const Kernel kern, int threads,
                 bool with_shear, double* txx, double* tyy, double* txy, const ToolMotionSums* motion) {
  // Static halves of the tool list: a dynamic schedule's shared counter cost a cache-line round
  // trip between the cores per chunk (~0.5 us when the host puts them on different dies).
#pragma omp parallel for schedule(static) num_threads(threads)
  for (std::size_t k = 0; k < tools.size(); ++k) {
    const std::size_t a = tools[k];
    double sw = 0, wxx = 0, wyy = 0, wxy = 0;
    double gxx = 0, gxy = 0, gyx = 0, gyy = 0;
    for_material_neighbours(grid, a, x, y, kind, kern, [&](std::int32_t b, double dx, double dy, double w, double f) {
      const double rho2 = w * rho[b] * rho[b];
      sw += w;
      wxx += rho2 * txx[b];
      wyy += rho2 * tyy[b];
      wxy += rho2 * txy[b];
      if (motion) {
        const double mgx = motion->mass[b] * f * dx, mgy = motion->mass[b] * f * dy;
        const double dvx = motion->vx[a] - motion->vx[b], dvy = motion->vy[a] - motion->vy[b];
        gxx += dvx * mgx;
        gxy += dvx * mgy;
        gyx += dvy * mgx;
        gyy += dvy * mgy;
      }
    });
    // Only tool entries are written and only non-tool entries read: no race between threads.
    const double scale = sw > 0 ? 1.0 / (sw * rho[a] * rho[a]) : 0.0;
    txx[a] = tyy[a] = 0.5 * (wxx + wyy) * scale;
    // With the shear at zero the pair sum carries only the material's half of a shear stress
    // across the wall, so the wall transmits ~k/2 of a layer flowing at k (it slips); with it the
    // wall sticks.
    txy[a] = with_shear ? wxy * scale : 0.0;
    if (motion) {
      motion->g_xx[a] = gxx;
      motion->g_xy[a] = gxy;
      motion->g_yx[a] = gyx;
      motion->g_yy[a] = gyy;
    }
  }
}

}  // namespace

double tool_contact_power(std::size_t n, const std::vector<std::uint32_t>& tools, const double* mass,
                          const double* cxx, const double* cxy, const double* cyx, const double* cyy,
                          const ToolMotionSums& g) {
  // Serial (a few microseconds: a parallel region costs more), by the chunks of chunked_sums.hpp
  // added in order, the order the threaded version of it summed in.
  thread_local std::vector<double> part;
  part.assign((n + kSumChunk - 1) / kSumChunk, 0.0);
  for (const std::uint32_t a : tools)
    part[a / kSumChunk] +=
        mass[a] * (cxx[a] * g.g_xx[a] + cxy[a] * g.g_xy[a] + cyx[a] * g.g_yx[a] + cyy[a] * g.g_yy[a]);
  double total = 0;
  for (const double c : part) total += c;
  return total;
}

void tool_boundary_stress(const NeighbourGrid& grid, const std::vector<std::uint32_t>& tools, const double* x,
                          const double* y, const std::uint8_t* kind, const double* rho, KernelKind kernel,
                          double h, int threads, bool with_shear, double* txx, double* tyy, double* txy,
                          const ToolMotionSums* motion) {
  if (kernel == KernelKind::kWendlandC2)
    extrapolate(grid, tools, x, y, kind, rho, WendlandC2Kernel(h), threads, with_shear, txx, tyy, txy,
                motion);
  else
    extrapolate(grid, tools, x, y, kind, rho, CubicSplineKernel(h), threads, with_shear, txx, tyy, txy,
                motion);
}

}  // namespace sphcut::sph
