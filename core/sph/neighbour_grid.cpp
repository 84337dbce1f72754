#include "core/sph/neighbour_grid.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/common/error.hpp"

namespace sphcut::sph {

void NeighbourGrid::build(const double* x_m, const double* y_m, std::size_t n, double support_m) {
  double x_lo = INFINITY, x_hi = -INFINITY, y_lo = INFINITY, y_hi = -INFINITY;
  // min/max skip NaN, so the sum of all coordinates (NaN if any is) guards the cell indexing.
  double sum = 0;
  for (std::size_t i = 0; i < n; ++i) {
    sum += x_m[i] + y_m[i];
    x_lo = std::min(x_lo, x_m[i]);
    x_hi = std::max(x_hi, x_m[i]);
    y_lo = std::min(y_lo, y_m[i]);
    y_hi = std::max(y_hi, y_m[i]);
  }
  if (n == 0) {
    x_lo = x_hi = y_lo = y_hi = 0;
  }
  if (!std::isfinite(x_lo + x_hi + y_lo + y_hi + sum))
    throw NumericalFailure("particle positions are not finite (the run blew up)");
  centre_x_ = 0.5 * (x_lo + x_hi);
  centre_y_ = 0.5 * (y_lo + y_hi);
  const double inv_w = kSubCells / support_m, inv_h = 1.0 / support_m;
  const double nx = std::floor((x_hi - x_lo) * inv_w) + 1, ny = std::floor((y_hi - y_lo) * inv_h) + 1;
  // A stray particle far away would make a huge, mostly empty grid: treat as a blow-up.
  if (nx * ny > 64.0 * kSubCells * static_cast<double>(n) + 4096.0)
    throw NumericalFailure("particles spread over " + std::to_string(nx) + " x " + std::to_string(ny) +
                           " cells (some flew off)");
  ncx_ = static_cast<std::int32_t>(nx);
  ncy_ = static_cast<std::int32_t>(ny);
  const std::size_t ncells = static_cast<std::size_t>(ncx_) * ncy_;
  cell_start_.assign(ncells + 1, 0);
  cell_of_old_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto cx = std::min<std::int32_t>(static_cast<std::int32_t>((x_m[i] - x_lo) * inv_w), ncx_ - 1);
    const auto cy = std::min<std::int32_t>(static_cast<std::int32_t>((y_m[i] - y_lo) * inv_h), ncy_ - 1);
    const std::int32_t c = cy * ncx_ + cx;
    cell_of_old_[i] = c;
    ++cell_start_[c + 1];
  }
  for (std::size_t c = 0; c < ncells; ++c) cell_start_[c + 1] += cell_start_[c];
  // Counting sort, stable so that particle order inside a cell stays deterministic.
  order_.resize(n);
  cell_of_sorted_.resize(n);
  std::vector<std::int32_t> fill(cell_start_.begin(), cell_start_.end() - 1);
  for (std::size_t i = 0; i < n; ++i) {
    const std::int32_t c = cell_of_old_[i];
    const std::int32_t k = fill[c]++;
    order_[k] = static_cast<std::int32_t>(i);
    cell_of_sorted_[k] = c;
  }
  // Inside each cell, by x (stable insertion sort: a handful per cell, and nearly sorted from the
  // last step). A cell row is then sorted by x, so padded_rows can trim it to the support in x.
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

}  // namespace sphcut::sph
