#include "core/sph/renormalisation.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "core/sph/kernel.hpp"
#include "core/sph/simd_level.hpp"
#include "core/sph/balanced_blocks.hpp"
#include "core/sph/thread_blocks.hpp"
#include "core/sph/solver.hpp"

namespace sphcut::sph {

namespace {
// B for the sorted particles [a0, a1); returns the near-singular fallbacks. Always inlined into
// the per-ISA entry points below (same source, one compilation per instruction set).
// Real: the pair arithmetic (double, or float: float lanes, det and inverse in double).
template <class Real, class Kernel>
[[gnu::always_inline]] inline std::size_t matrices_body(const NeighbourGrid& grid, const Real* x, const Real* y,
                                                        const Real* vol, std::size_t a0, std::size_t a1,
                                                        const Kernel& kern, double support_m, double min_det,
                                                        const std::uint8_t* skip, double* bxx, double* bxy,
                                                        double* byy, IndexRange* rows_out, const Real* trim_src) {
  std::size_t fallbacks = 0;
  // Double: no x trimming, the scans cost more than this cheap pair body saves (callgrind +19 %).
  // Float: trimming makes a row one 16-lane vector instead of two, and the rows are the fused
  // pass's own (same positions, support and width): handed on in rows_out when given.
  constexpr int kL = pair_row_multiple<Real>;
  // trim_src: the positions that ordered the rows (SolverOptions::neighbour_skin), else x
  const Real* trim_x = sizeof(Real) == 4 ? (trim_src ? trim_src : x) : nullptr;
  NeighbourGrid::RowTrim trim;
  for (std::size_t a = a0; a < a1; ++a) {
    IndexRange local[3];
    IndexRange* rows = rows_out ? rows_out + 3 * a : local;
    if (skip && skip[a]) {
      bxx[a] = 1.0; bxy[a] = 0.0; byy[a] = 1.0;
      if (rows_out) grid.padded_rows<Real>(a, rows, kL, trim_x, support_m, trim);
      continue;
    }
    grid.padded_rows<Real>(a, rows, kL, trim_x, support_m, trim);
    const Real xa = x[a], ya = y[a];
    auto pair = [&](std::int32_t b, Real& mxx, Real& mxy, Real& myy) __attribute__((always_inline)) {
      const Real dx = xa - x[b], dy = ya - y[b];
      Real w, f;
      kern.eval(std::sqrt(dx * dx + dy * dy), w, f);
      const Real c = -vol[b] * f;  // (x_b - x_a)_i (F (x_a - x_b))_j = -F dx_i dx_j
      mxx += c * dx * dx;
      mxy += c * dx * dy;
      myy += c * dy * dy;
    };
    // per-lane sums over whole vectors of the padded rows, reduced once per particle (in double)
    Real vxx[kL] = {}, vxy[kL] = {}, vyy[kL] = {};
    for (int k = 0; k < 3; ++k) {
      const IndexRange row = rows[k];
      const std::int32_t whole_end = row.begin + (row.end - row.begin) / kL * kL;
      for (std::int32_t b0 = row.begin; b0 < whole_end; b0 += kL) {
#pragma omp simd
        for (int l = 0; l < kL; ++l) pair(b0 + l, vxx[l], vxy[l], vyy[l]);
      }
      for (std::int32_t b = whole_end; b < row.end; ++b) pair(b, vxx[0], vxy[0], vyy[0]);
    }
    const double mxx = lane_sum(vxx), mxy = lane_sum(vxy), myy = lane_sum(vyy);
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

template <class Real, class Kernel>
using RangeFn = std::size_t (*)(const NeighbourGrid&, const Real*, const Real*, const Real*, std::size_t,
                                std::size_t, const Kernel&, double, double, const std::uint8_t*, double*, double*,
                                double*, IndexRange*, const Real*);

template <class Real, class Kernel>
std::size_t range_generic(const NeighbourGrid& g, const Real* x, const Real* y, const Real* vol,
                          std::size_t a0, std::size_t a1, const Kernel& k, double support_m, double min_det,
                          const std::uint8_t* skip, double* bxx, double* bxy, double* byy, IndexRange* rows, const Real* trim_src) {
  return matrices_body(g, x, y, vol, a0, a1, k, support_m, min_det, skip, bxx, bxy, byy, rows, trim_src);
}
#if defined(__x86_64__)
template <class Real, class Kernel>
[[gnu::target("avx2,fma")]] std::size_t range_avx2(const NeighbourGrid& g, const Real* x, const Real* y,
                                                   const Real* vol, std::size_t a0, std::size_t a1,
                                                   const Kernel& k, double support_m, double min_det, const std::uint8_t* skip,
                                                   double* bxx, double* bxy, double* byy, IndexRange* rows, const Real* trim_src) {
  return matrices_body(g, x, y, vol, a0, a1, k, support_m, min_det, skip, bxx, bxy, byy, rows, trim_src);
}
template <class Real, class Kernel>
[[gnu::target("avx512f,avx512dq,avx512vl,avx2,fma")]] std::size_t range_avx512(
    const NeighbourGrid& g, const Real* x, const Real* y, const Real* vol, std::size_t a0, std::size_t a1,
    const Kernel& k, double support_m, double min_det, const std::uint8_t* skip, double* bxx, double* bxy, double* byy, IndexRange* rows, const Real* trim_src) {
  return matrices_body(g, x, y, vol, a0, a1, k, support_m, min_det, skip, bxx, bxy, byy, rows, trim_src);
}
#endif

template <class Real, class Kernel>
std::size_t matrices(const NeighbourGrid& grid, const Real* x, const Real* y, const Real* vol,
                     std::size_t n, const Kernel& kern, double support_m, double min_det, const std::uint8_t* skip, double* bxx,
                     double* bxy, double* byy, int threads, IndexRange* rows, BalancedBlocks* balance,
                     const Real* trim_src = nullptr) {
  RangeFn<Real, Kernel> fn = &range_generic<Real, Kernel>;
#if defined(__x86_64__)
  if (simd_level() == SimdLevel::kAvx512) fn = &range_avx512<Real, Kernel>;
  else if (simd_level() == SimdLevel::kAvx2) fn = &range_avx2<Real, Kernel>;
#endif
  // Contiguous blocks per thread: balanced by time when `balance` is given (balanced_blocks.hpp),
  // else the split of the step's other loops (thread_blocks.hpp).
  std::size_t fallbacks = 0;
  auto block = [&](std::size_t a0, std::size_t a1) {
    const std::size_t f = fn(grid, x, y, vol, a0, a1, kern, support_m, min_det, skip, bxx, bxy, byy, rows, trim_src);
#pragma omp atomic
    fallbacks += f;
  };
  if (balance) {
    balance->run(n, threads, block);
  } else {
#pragma omp parallel num_threads(threads)
    {
      const auto [a0, a1] = thread_block(n, omp_get_thread_num(), omp_get_num_threads());
      block(a0, a1);
    }
  }
  return fallbacks;
}
}  // namespace

std::size_t renormalisation_matrices(const NeighbourGrid& grid, const double* x, const double* y, const double* vol,
                                     std::size_t n, KernelKind kernel, double h_m, double min_det,
                                     const std::uint8_t* skip, double* bxx, double* bxy, double* byy,
                                     int threads, BalancedBlocks* balance) {
  if (kernel == KernelKind::kWendlandC2)
    return matrices(grid, x, y, vol, n, WendlandC2Kernel(h_m), 2.0 * h_m, min_det, skip, bxx, bxy, byy, threads,
                    nullptr, balance);
  return matrices(grid, x, y, vol, n, CubicSplineKernel(h_m), 2.0 * h_m, min_det, skip, bxx, bxy, byy, threads,
                  nullptr, balance);
}

std::size_t renormalisation_matrices(const NeighbourGrid& grid, const float* x, const float* y, const float* vol,
                                     std::size_t n, KernelKind kernel, double h_m, double min_det,
                                     const std::uint8_t* skip, double* bxx, double* bxy, double* byy,
                                     int threads, IndexRange* rows, BalancedBlocks* balance,
                                     const float* trim_x, double trim_support_m) {
  const double support = trim_support_m > 0 ? trim_support_m : 2.0 * h_m;
  if (kernel == KernelKind::kWendlandC2)
    return matrices(grid, x, y, vol, n, WendlandC2KernelT<float>(h_m), support, min_det, skip, bxx, bxy, byy,
                    threads, rows, balance, trim_x);
  return matrices(grid, x, y, vol, n, CubicSplineKernelT<float>(h_m), support, min_det, skip, bxx, bxy, byy,
                  threads, rows, balance, trim_x);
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
