#include "core/sph/neighbour_grid.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "core/common/error.hpp"
#include "core/sph/thread_blocks.hpp"

namespace sphcut::sph {

void NeighbourGrid::build(const double* x_m, const double* y_m, std::size_t n, double support_m, int threads) {
  // One parallel region: bounding box, cell indices and per-thread cell counts by thread blocks,
  // the counting sort's scatter by the same blocks (thread t's particles of a cell after those of
  // threads < t: the stable serial order), the in-cell x sort by cells. The result does not depend
  // on the thread count. (A serial counting sort between the barriers made the build slower on 2
  // threads than on 1: 56 against 33 us a step on the 4511-particle bench scene; now 42-44 against
  // 36-41 us, what is left being the barriers and the serial prefix over the cells.)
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
        cell_start_.resize(ncells + 1);
        counts_.assign(ncells * std::size_t(team), 0);
        moved_of_thread_.assign(2 * std::size_t(team), 0);
        cell_of_old_.resize(n);
        order_.resize(n);
        cell_of_sorted_.resize(n);
      }
    }
    std::int32_t* count = failure.empty() ? counts_.data() + std::size_t(t) * ncells : nullptr;
    if (count)
      for (std::size_t i = i0; i < i1; ++i) {
        const auto cx = std::min<std::int32_t>(static_cast<std::int32_t>((x_m[i] - x_lo) * inv_w), ncx_ - 1);
        const auto cy = std::min<std::int32_t>(static_cast<std::int32_t>((y_m[i] - y_lo) * inv_h), ncy_ - 1);
        const std::int32_t c = cy * ncx_ + cx;
        cell_of_old_[i] = c;
        ++count[c];
      }
#pragma omp barrier
#pragma omp single
    if (failure.empty()) {  // counts -> each thread's first slot in each cell (cell-major, then thread)
      std::int32_t next = 0;
      for (std::size_t c = 0; c < ncells; ++c) {
        cell_start_[c] = next;
        for (int k = 0; k < team; ++k) {
          std::int32_t& slot = counts_[std::size_t(k) * ncells + c];
          const std::int32_t here = slot;
          slot = next;
          next += here;
        }
      }
      cell_start_[ncells] = next;
    }
    // Counting sort's scatter, stable so that particle order inside a cell stays deterministic.
    if (count)
      for (std::size_t i = i0; i < i1; ++i) {
        const std::int32_t c = cell_of_old_[i];
        const std::int32_t k = count[c]++;
        order_[k] = static_cast<std::int32_t>(i);
        cell_of_sorted_[k] = c;
      }
#pragma omp barrier
    // Inside each cell, by x (stable insertion sort: a handful per cell, and nearly sorted from the
    // last step). A cell row is then sorted by x, so padded_rows can trim it to the support in x.
    // Each thread takes the cells that start in its particle block: cells split evenly gave the
    // first thread the dense workpiece rows and the second the mostly empty rows above them.
    std::size_t c_begin = 0, c_end = 0;
    if (failure.empty()) {
      const auto first_cell_from = [&](std::size_t i) {
        return std::size_t(std::lower_bound(cell_start_.begin(), cell_start_.begin() + std::ptrdiff_t(ncells),
                                            static_cast<std::int32_t>(i)) - cell_start_.begin());
      };
      c_begin = t == 0 ? 0 : first_cell_from(i0);
      c_end = t + 1 == team ? ncells : first_cell_from(i1);
    }
    for (std::size_t c = c_begin; c < c_end; ++c) {
      for (std::int32_t k = cell_start_[c] + 1; k < cell_start_[c + 1]; ++k) {
        const std::int32_t moving = order_[k];
        const double xm = x_m[moving];
        std::int32_t j = k;
        for (; j > cell_start_[c] && x_m[order_[j - 1]] > xm; --j) order_[j] = order_[j - 1];
        order_[j] = moving;
      }
    }
    if (failure.empty()) {  // first and last changed place among this thread's cells (n, 0: none)
      std::size_t first = n, last = 0;
      const std::size_t k_end = std::size_t(cell_start_[c_end]);
      for (std::size_t k = std::size_t(cell_start_[c_begin]); k < k_end; ++k)
        if (order_[k] != static_cast<std::int32_t>(k)) {
          first = std::min(first, k);
          last = k + 1;
        }
      moved_of_thread_[2 * std::size_t(t)] = first;
      moved_of_thread_[2 * std::size_t(t) + 1] = last;
    }
  }
  if (failure.empty()) {
    std::size_t first = n, last = 0;
    for (std::size_t k = 0; k < moved_of_thread_.size() / 2; ++k) {
      first = std::min(first, moved_of_thread_[2 * k]);
      last = std::max(last, moved_of_thread_[2 * k + 1]);
    }
    moved_ = first < last ? std::make_pair(first, last) : std::make_pair(std::size_t(0), std::size_t(0));
  }
  if (!failure.empty()) throw NumericalFailure(failure);
}

}  // namespace sphcut::sph
