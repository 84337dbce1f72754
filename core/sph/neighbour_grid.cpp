#include "core/sph/neighbour_grid.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "core/common/error.hpp"
#include "core/sph/thread_blocks.hpp"

namespace sphcut::sph {

void NeighbourGrid::build(const double* x_m, const double* y_m, std::size_t n, double support_m, int threads) {
  // One parallel region: bounding box and cell indices by thread blocks, the counting sort serial
  // (stable, cheap), the in-cell x sort by cells. The result does not depend on the thread count.
  threads = std::max(1, threads);
  box_.resize(5 * std::size_t(threads));  // per thread: x_lo, x_hi, y_lo, y_hi, sum
  double* box = box_.data();
  std::string failure;
  const double inv_h = 1.0 / support_m, inv_w = kSubCells / support_m;
  double x_lo = 0, y_lo = 0;
  std::size_t ncells = 0;
#pragma omp parallel num_threads(threads)
  {
    const int t = omp_get_thread_num(), team = omp_get_num_threads();
    const auto [i0, i1] = thread_block(n, t, team);
    {
      double lo_x = INFINITY, hi_x = -INFINITY, lo_y = INFINITY, hi_y = -INFINITY;
      // min/max skip NaN, so the sum of all coordinates (NaN if any is) guards the cell indexing.
      double sum = 0;
      for (std::size_t i = i0; i < i1; ++i) {
        sum += x_m[i] + y_m[i];
        lo_x = std::min(lo_x, x_m[i]);
        hi_x = std::max(hi_x, x_m[i]);
        lo_y = std::min(lo_y, y_m[i]);
        hi_y = std::max(hi_y, y_m[i]);
      }
      double* b = box + 5 * t;
      b[0] = lo_x, b[1] = hi_x, b[2] = lo_y, b[3] = hi_y, b[4] = sum;
    }
#pragma omp barrier
#pragma omp single
    {
      double lo_x = INFINITY, hi_x = -INFINITY, lo_y = INFINITY, hi_y = -INFINITY, sum = 0;
      for (int k = 0; k < team; ++k) {
        const double* b = box + 5 * k;
        lo_x = std::min(lo_x, b[0]), hi_x = std::max(hi_x, b[1]);
        lo_y = std::min(lo_y, b[2]), hi_y = std::max(hi_y, b[3]);
        sum += b[4];
      }
      if (n == 0) lo_x = hi_x = lo_y = hi_y = 0;
      const double nx = std::floor((hi_x - lo_x) * inv_w) + 1, ny = std::floor((hi_y - lo_y) * inv_h) + 1;
      if (!std::isfinite(lo_x + hi_x + lo_y + hi_y + sum)) {
        failure = "particle positions are not finite (the run blew up)";
      } else if (nx * ny > 64.0 * kSubCells * static_cast<double>(n) + 4096.0) {
        // A stray particle far away would make a huge, mostly empty grid: treat as a blow-up.
        failure = "particles spread over " + std::to_string(nx) + " x " + std::to_string(ny) + " cells (some flew off)";
      } else {
        x_lo = lo_x, y_lo = lo_y;
        centre_x_ = 0.5 * (lo_x + hi_x);
        centre_y_ = 0.5 * (lo_y + hi_y);
        ncx_ = static_cast<std::int32_t>(nx);
        ncy_ = static_cast<std::int32_t>(ny);
        ncells = static_cast<std::size_t>(ncx_) * ncy_;
        cell_start_.assign(ncells + 1, 0);
        cell_of_old_.resize(n);
        order_.resize(n);
        cell_of_sorted_.resize(n);
      }
    }
    if (failure.empty())
      for (std::size_t i = i0; i < i1; ++i) {
        const auto cx = std::min<std::int32_t>(static_cast<std::int32_t>((x_m[i] - x_lo) * inv_w), ncx_ - 1);
        const auto cy = std::min<std::int32_t>(static_cast<std::int32_t>((y_m[i] - y_lo) * inv_h), ncy_ - 1);
        cell_of_old_[i] = cy * ncx_ + cx;
      }
#pragma omp barrier
#pragma omp single
    if (failure.empty()) {
      for (std::size_t i = 0; i < n; ++i) ++cell_start_[cell_of_old_[i] + 1];
      for (std::size_t c = 0; c < ncells; ++c) cell_start_[c + 1] += cell_start_[c];
      // Counting sort, stable so that particle order inside a cell stays deterministic.
      fill_.assign(cell_start_.begin(), cell_start_.end() - 1);
      for (std::size_t i = 0; i < n; ++i) {
        const std::int32_t c = cell_of_old_[i];
        const std::int32_t k = fill_[c]++;
        order_[k] = static_cast<std::int32_t>(i);
        cell_of_sorted_[k] = c;
      }
    }
    // Inside each cell, by x (stable insertion sort: a handful per cell, and nearly sorted from the
    // last step). A cell row is then sorted by x, so padded_rows can trim it to the support in x.
#pragma omp for schedule(static)
    for (std::size_t c = 0; c < ncells; ++c) {
      for (std::int32_t k = cell_start_[c] + 1; k < cell_start_[c + 1]; ++k) {
        const std::int32_t moving = order_[k];
        const double xm = x_m[moving];
        std::int32_t j = k;
        for (; j > cell_start_[c] && x_m[order_[j - 1]] > xm; --j) order_[j] = order_[j - 1];
        order_[j] = moving;
      }
    }
  }
  if (!failure.empty()) throw NumericalFailure(failure);
}

}  // namespace sphcut::sph
