#include "core/milling/height_field.hpp"

#include <algorithm>
#include <cmath>

namespace sphcut::milling {

HeightField::HeightField(double x0_mm, double y0_mm, double cell_mm, int nx, int ny)
    : x0_(x0_mm), y0_(y0_mm), cell_(cell_mm), inv_cell_(1.0 / cell_mm), nx_(nx), ny_(ny), z_(static_cast<size_t>(nx) * ny, kEmptyZ) {}

double HeightField::volume_above_mm3(double z_floor_mm) const {
  double v = 0;
  for (double h : z_)
    if (h > z_floor_mm) v += h - z_floor_mm;
  return v * cell_ * cell_;
}

}  // namespace sphcut::milling
