#include "core/sph/renormalisation.hpp"

#include <cmath>
#include <numeric>

#include "core/sph/kernel.hpp"
#include "core/sph/solver.hpp"

namespace sphcut::sph {

namespace {
template <class Kernel>
std::size_t matrices(const NeighbourGrid& grid, const double* x, const double* y, const double* vol,
                     std::size_t n, const Kernel& kern, double min_det, const std::uint8_t* skip, double* bxx,
                     double* bxy, double* byy, int threads) {
  std::size_t fallbacks = 0;
#pragma omp parallel for schedule(static) num_threads(threads) reduction(+ : fallbacks)
  for (std::size_t a = 0; a < n; ++a) {
    if (skip && skip[a]) {
      bxx[a] = 1.0; bxy[a] = 0.0; byy[a] = 1.0;
      continue;
    }
    IndexRange rows[3];
    grid.rows(a, rows);
    const double xa = x[a], ya = y[a];
    double mxx = 0, mxy = 0, myy = 0;
    for (const IndexRange& row : rows) {
#pragma omp simd reduction(+ : mxx, mxy, myy)
      for (std::int32_t b = row.begin; b < row.end; ++b) {
        const double dx = xa - x[b], dy = ya - y[b];
        double w, f;
        kern.eval(std::sqrt(dx * dx + dy * dy), w, f);
        const double c = -vol[b] * f;  // (x_b - x_a)_i (F (x_a - x_b))_j = -F dx_i dx_j
        mxx += c * dx * dx;
        mxy += c * dx * dy;
        myy += c * dy * dy;
      }
    }
    const double det = mxx * myy - mxy * mxy;
    if (std::abs(det) < min_det) {
      bxx[a] = 1.0; bxy[a] = 0.0; byy[a] = 1.0;
      ++fallbacks;
    } else {
      const double inv = 1.0 / det;
      bxx[a] = myy * inv; bxy[a] = -mxy * inv; byy[a] = mxx * inv;
    }
  }
  return fallbacks;
}
}  // namespace

std::size_t renormalisation_matrices(const NeighbourGrid& grid, const double* x, const double* y, const double* vol,
                                     std::size_t n, KernelKind kernel, double h_m, double min_det,
                                     const std::uint8_t* skip, double* bxx, double* bxy, double* byy,
                                     int threads) {
  if (kernel == KernelKind::kWendlandC2)
    return matrices(grid, x, y, vol, n, WendlandC2Kernel(h_m), min_det, skip, bxx, bxy, byy, threads);
  return matrices(grid, x, y, vol, n, CubicSplineKernel(h_m), min_det, skip, bxx, bxy, byy, threads);
}

std::vector<Eigen::Vector2d> sph_gradient(const ParticleSet& p, const std::vector<double>& f, double h_m,
                                          KernelKind kernel, bool renormalise) {
  const std::size_t n = p.size();
  NeighbourGrid grid;
  grid.build(p.x_m.data(), p.y_m.data(), n, 2.0 * h_m);
  const auto& order = grid.order();
  std::vector<double> x(n), y(n), vol(n), fs(n), bxx(n, 1.0), bxy(n, 0.0), byy(n, 1.0);
  for (std::size_t k = 0; k < n; ++k) {
    x[k] = p.x_m[order[k]];
    y[k] = p.y_m[order[k]];
    vol[k] = p.mass_kg_per_m[order[k]] / p.rho_kg_per_m3[order[k]];
    fs[k] = f[order[k]];
  }
  if (renormalise)
    renormalisation_matrices(grid, x.data(), y.data(), vol.data(), n, kernel, h_m, 1e-6, nullptr, bxx.data(),
                             bxy.data(), byy.data(), 1);
  std::vector<Eigen::Vector2d> out(n);
  for (std::size_t a = 0; a < n; ++a) {
    IndexRange rows[3];
    grid.rows(a, rows);
    double gx = 0, gy = 0;
    for (const IndexRange& row : rows) {
      for (std::int32_t b = row.begin; b < row.end; ++b) {
        const double dx = x[a] - x[b], dy = y[a] - y[b];
        double w = 0, fk = 0;
        if (kernel == KernelKind::kWendlandC2)
          WendlandC2Kernel(h_m).eval(std::sqrt(dx * dx + dy * dy), w, fk);
        else
          CubicSplineKernel(h_m).eval(std::sqrt(dx * dx + dy * dy), w, fk);
        gx += vol[b] * (fs[b] - fs[a]) * fk * dx;
        gy += vol[b] * (fs[b] - fs[a]) * fk * dy;
      }
    }
    out[order[a]] = Eigen::Vector2d(bxx[a] * gx + bxy[a] * gy, bxy[a] * gx + byy[a] * gy);
  }
  return out;
}

}  // namespace sphcut::sph
