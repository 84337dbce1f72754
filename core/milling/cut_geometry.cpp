#include "core/milling/cut_geometry.hpp"

#include <cmath>
#include <numbers>

namespace sphcut::milling {

CutGeometry make_cut_geometry(const MillingRequest& r, double element_mm) {
  constexpr double kDeg = std::numbers::pi / 180.0;
  CutGeometry g;
  g.flutes = r.cutter.flutes;
  g.radius_mm = r.cutter.radius_mm();
  g.feed_per_tooth_mm = r.feed_per_tooth_mm;
  g.feed_x = std::cos(r.slope_deg * kDeg);
  g.feed_z = std::sin(r.slope_deg * kDeg);
  g.top_slope = std::tan(r.slope_deg * kDeg);
  g.axial_depth_mm = r.axial_depth_mm;
  const double ae = r.radial_depth_mm;
  if (ae > 0 && ae < r.cutter.diameter_mm) {
    g.wall_side = r.up_milling ? +1 : -1;
    g.wall_y_mm = g.radius_mm - ae;
  }
  // On a slope the stock top rises to ap + |tan| R0 on one side of the tool.
  g.z_top_max_mm =
      std::min(r.cutter.effective_flute_length_mm(), r.axial_depth_mm + std::abs(g.top_slope) * g.radius_mm);
  g.steps_per_rev = std::max(1, static_cast<int>(std::lround(360.0 / r.angle_step_deg)));
  g.step_rad = 2 * std::numbers::pi / g.steps_per_rev;
  g.elements = discretize_flute(r.cutter, g.z_top_max_mm, element_mm);
  g.coefficients.reserve(g.elements.size());
  for (const auto& e : g.elements) g.coefficients.push_back(r.coefficients.at_helix_deg(e.local_helix_deg));
  return g;
}

}  // namespace sphcut::milling
