#pragma once
// The Z-map of seed §4.2: stock as a height field on a regular grid of square cells. The material
// of cell (i, j) is the column below z(i, j); an empty cell holds kEmptyZ.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace sphcut::milling {

class HeightField {
 public:
  static constexpr double kEmptyZ = -1e30;

  /// Grid whose cell (0, 0) has its lower-left corner at (x0_mm, y0_mm); all heights kEmptyZ.
  HeightField(double x0_mm, double y0_mm, double cell_mm, int nx, int ny);

  int nx() const { return nx_; }
  int ny() const { return ny_; }
  double cell_mm() const { return cell_; }
  double center_x_mm(int i) const { return x0_ + (i + 0.5) * cell_; }
  double center_y_mm(int j) const { return y0_ + (j + 0.5) * cell_; }
  /// Index range of cells whose centres may lie in [lo, hi] (clamped to the grid; empty if lo > hi).
  void x_range(double lo_mm, double hi_mm, int& first, int& last) const {
    index_range(lo_mm, hi_mm, x0_, nx_, first, last);
  }
  void y_range(double lo_mm, double hi_mm, int& first, int& last) const {
    index_range(lo_mm, hi_mm, y0_, ny_, first, last);
  }

  /// x in units of cells, measured so that cell i's centre lies at i (x_range's arithmetic, for
  /// hot loops that shift one set of bounds by many tool positions).
  double x_index(double x_mm) const { return (x_mm - x0_) * inv_cell_ - 0.5; }
  double inv_cell() const { return inv_cell_; }

  double& z(int i, int j) { return z_[static_cast<std::size_t>(j) * nx_ + i]; }
  double z(int i, int j) const { return z_[static_cast<std::size_t>(j) * nx_ + i]; }
  /// Total material volume above z_floor_mm (mm^3), for tests.
  double volume_above_mm3(double z_floor_mm) const;

 private:
  // The index bounds via clamped integer truncation: std::ceil / std::floor are not single
  // instructions on baseline x86-64, and this is called for every row of every element's sweep.
  void index_range(double lo, double hi, double origin, int n, int& first, int& last) const {
    const double f = std::clamp((lo - origin) * inv_cell_ - 0.5, -1.0, static_cast<double>(n));
    const double l = std::clamp((hi - origin) * inv_cell_ - 0.5, -1.0, static_cast<double>(n));
    const int fi = static_cast<int>(f), li = static_cast<int>(l);
    first = std::max(0, fi + (f > fi ? 1 : 0));     // ceil
    last = std::min(n - 1, li - (l < li ? 1 : 0));  // floor
  }
  double x0_, y0_, cell_, inv_cell_;
  int nx_, ny_;
  std::vector<double> z_;
};

}  // namespace sphcut::milling
