#pragma once
// Cell grid for the neighbour search, apart from the physics (STYLE.md habit 2). build() sorts
// particles by cell with a counting sort; after the caller applies order() to its arrays, the
// candidate cells of a particle are three contiguous index ranges (one per cell row), which the
// physics passes loop over directly. Inside a cell particles are sorted by x, so each row is
// sorted by x and padded_rows trims it to the support. Cells are one support tall and 1/kSubCells support wide;
// narrower cells (2, 4) give up to 25 % fewer candidates but shorter rows for `omp simd`, and
// measured no faster, so the default is square cells (3x3 neighbourhood).
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace sphcut::sph {

/// Index range [begin, end) of candidate neighbours (includes the particle itself).
struct IndexRange {
  std::int32_t begin, end;
};

class NeighbourGrid {
 public:
  /// Bins n particles into cells support_m tall (>= the kernel support 2h), support_m/kSubCells wide. Throws
  /// NumericalFailure on non-finite positions or a domain too large for the grid (particles flew off).
  /// threads: OpenMP threads for the binning and the in-cell sort (same result for any count).
  void build(const double* x_m, const double* y_m, std::size_t n, double support_m, int threads = 1);

  static constexpr std::int32_t kSubCells = 1;  ///< cells per support in x

  /// order()[k] = the old index of the particle that goes to sorted place k.
  const std::vector<std::int32_t>& order() const { return order_; }
  /// [begin, end) of the sorted places whose particle changed (order()[k] != k): outside it the
  /// order is the identity. Particles move a small fraction of a cell per step, so on the cutting
  /// bench scene half the builds change nothing and the rest ~20 % of the places on average.
  std::pair<std::size_t, std::size_t> moved_range() const { return moved_; }

  /// The three row ranges of candidates of sorted particle i (empty rows have begin == end).
  inline void rows(std::size_t i, IndexRange out[3]) const {
    const std::int32_t c = cell_of_sorted_[i];
    const std::int32_t cx = c % ncx_, cy = c / ncx_;
    const std::int32_t lo_x = cx > kSubCells ? cx - kSubCells : 0;
    const std::int32_t hi_x = cx + kSubCells < ncx_ ? cx + kSubCells : ncx_ - 1;
    for (int k = 0; k < 3; ++k) {
      const std::int32_t row = cy - 1 + k;
      if (row < 0 || row >= ncy_) {
        out[k] = {0, 0};
      } else {
        out[k] = {cell_start_[row * ncx_ + lo_x], cell_start_[row * ncx_ + hi_x + 1]};
      }
    }
  }

  /// Trim bounds of the last particle passed to padded_rows with a RowTrim: the next particle of
  /// the same cell (sorted by x, so its bounds only move right) continues from them instead of
  /// scanning its rows from their ends again. One per loop over increasing sorted indices.
  struct RowTrim {
    std::int32_t cell = -1;
    IndexRange r[3];
    std::int32_t raw_end[3];
  };

  /// rows() reshaped for vector loops: each row trimmed to the particles with |x - x_i| < support_m
  /// (rows are sorted by x, see build), rows less than `multiple` apart merged, and each range
  /// widened to a multiple of `multiple` candidates where room allows, so the loops rarely fall
  /// into their scalar remainder. Ranges stay disjoint and in [0, n), and hold every particle
  /// closer than support_m; every other particle they hold is at least support_m away (trimmed
  /// from a row, or outside the 3x3 cells), where the compact kernels give exactly zero weight and
  /// gradient, so its pair terms are exactly zero. x_sorted: positions in sorted order, or null
  /// for no trimming (it pays only in loops with a costly pair body); Real = float for the float
  /// pair sums (positions relative to centre_x_m(): rounding keeps the order, and a trimmed
  /// particle's float kernel value is zero to round-off). Unused entries of out are empty.
  template <class Real = double>
  inline void padded_rows(std::size_t i, IndexRange out[3], std::int32_t multiple, const Real* x_sorted,
                          double support_m) const {
    RowTrim fresh;
    padded_rows(i, out, multiple, x_sorted, support_m, fresh);
  }

  /// padded_rows, continuing the x trimming from `trim` (same result).
  template <class Real = double>
  inline void padded_rows(std::size_t i, IndexRange out[3], std::int32_t multiple, const Real* x_sorted,
                          double support_m, RowTrim& trim) const {
    IndexRange r[3];
    if (!x_sorted) {
      rows(i, r);
    } else {
      const Real lo = x_sorted[i] - Real(support_m), hi = x_sorted[i] + Real(support_m);
      const std::int32_t cell = cell_of_sorted_[i];
      // Trimmed row: [first x > lo, first x >= hi) of the (x-sorted) raw row.
      if (cell != trim.cell) {  // from the raw row's ends
        rows(i, trim.r);
        for (int k = 0; k < 3; ++k) {
          IndexRange& row = trim.r[k];
          trim.raw_end[k] = row.end;
          while (row.begin < row.end && x_sorted[row.begin] <= lo) ++row.begin;
          while (row.end > row.begin && x_sorted[row.end - 1] >= hi) --row.end;
        }
        trim.cell = cell;
      } else {  // from the last particle's bounds, which only move right
        for (int k = 0; k < 3; ++k) {
          IndexRange& row = trim.r[k];
          const std::int32_t raw_end = trim.raw_end[k];
          while (row.begin < raw_end && x_sorted[row.begin] <= lo) ++row.begin;
          if (row.end < row.begin) row.end = row.begin;
          while (row.end < raw_end && x_sorted[row.end] < hi) ++row.end;
        }
      }
      for (int k = 0; k < 3; ++k) r[k] = trim.r[k];
    }
    int m = 0;  // merged, non-empty, in increasing order (sorted by cell = row-major)
    for (int k = 0; k < 3; ++k) {
      if (r[k].begin == r[k].end) continue;
      if (m > 0 && r[k].begin - out[m - 1].end < multiple) out[m - 1].end = r[k].end;
      else out[m++] = r[k];
    }
    const auto n = static_cast<std::int32_t>(cell_of_sorted_.size());
    std::int32_t floor = 0;
    for (int k = 0; k < m; ++k) {
      const std::int32_t ceil = k + 1 < m ? out[k + 1].begin : n;
      const std::int32_t len = out[k].end - out[k].begin;
      std::int32_t add = (len + multiple - 1) / multiple * multiple - len;
      const std::int32_t up = add < ceil - out[k].end ? add : ceil - out[k].end;
      out[k].end += up;
      add -= up;
      out[k].begin -= add < out[k].begin - floor ? add : out[k].begin - floor;
      floor = out[k].end;
    }
    for (int k = m; k < 3; ++k) out[k] = {0, 0};
  }

  std::int32_t cells_x() const { return ncx_; }
  /// Centre of the particles' bounding box at the last build (m): the origin of the float
  /// positions of the float pair sums, so that they keep ~1e-7 of the domain size.
  double centre_x_m() const { return centre_x_; }
  double centre_y_m() const { return centre_y_; }
  std::int32_t cells_y() const { return ncy_; }

 private:
  std::int32_t ncx_ = 0, ncy_ = 0;
  double centre_x_ = 0, centre_y_ = 0;
  std::vector<std::int32_t> cell_start_;      // size ncx*ncy + 1, prefix sums
  std::vector<std::int32_t> cell_of_sorted_;  // cell index of each sorted particle
  std::vector<std::int32_t> cell_of_old_;     // scratch
  std::vector<std::int32_t> order_;
  std::vector<std::int32_t> counts_;       // scratch of the counting sort: per thread, per cell
  std::vector<double> box_;                // scratch: per-thread bounding box and coordinate sum
  std::vector<std::size_t> moved_of_thread_;  // scratch: per-thread first and last changed place + 1
  std::pair<std::size_t, std::size_t> moved_{0, 0};
};

/// Reorders v in place by order (v_new[k] = v_old[order[k]]) over the sorted places [begin, end),
/// outside which order must be the identity (NeighbourGrid::moved_range); scratch: resized as needed.
template <class T>
void apply_order(std::vector<T>& v, const std::vector<std::int32_t>& order, std::vector<T>& scratch,
                 std::size_t begin, std::size_t end) {
  scratch.resize(end - begin);
  for (std::size_t k = begin; k < end; ++k) scratch[k - begin] = v[order[k]];
  std::copy(scratch.begin(), scratch.end(), v.begin() + std::ptrdiff_t(begin));
}

}  // namespace sphcut::sph
