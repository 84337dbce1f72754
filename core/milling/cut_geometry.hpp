#pragma once
// What both force models share about the cut: the feed direction, the stock (top plane parallel
// to the path at depth ap, and the vertical wall of a partial radial immersion), the edge elements
// with their coefficients, and the projection of elementary forces onto x, y, z (seed eq. 2 / 4).
#include <vector>

#include "core/coeff/coefficient_model.hpp"
#include "core/milling/cutter.hpp"
#include "core/milling/prediction.hpp"

namespace sphcut::milling {

struct CutGeometry {
  int flutes = 2;
  double radius_mm = 4;
  double feed_per_tooth_mm = 0.1;
  double feed_x = 1, feed_z = 0;  ///< unit feed direction (cos slope, sin slope)
  double top_slope = 0;           ///< tan(slope): stock top z = ap + top_slope * x (tool frame)
  double axial_depth_mm = 1;
  int wall_side = 0;        ///< 0 slot, +1 stock at y >= wall_y (up milling), -1 at y <= -wall_y (down)
  double wall_y_mm = 0;     ///< R0 - AE
  double z_top_max_mm = 1;  ///< highest stock point the flute can meet (top of the elements)
  double step_rad = 0;      ///< rotation step
  int steps_per_rev = 360;
  std::vector<EdgeElement> elements;
  std::vector<coeff::CuttingCoefficients> coefficients;  ///< one per element

  /// True when the point (x, y) of the tool frame lies on the stock side of the wall.
  bool inside_wall(double x_mm, double y_mm) const {
    return wall_side == 0 || (wall_side > 0 ? y_mm >= wall_y_mm : y_mm <= -wall_y_mm);
  }
  double stock_top_z_mm(double x_mm) const { return axial_depth_mm + top_slope * x_mm; }
};

/// Builds the shared geometry for a validated request, with elements of length element_mm.
CutGeometry make_cut_geometry(const MillingRequest& request, double element_mm);

/// Forces on the tool from one element at angular position psi_rad: seed eq. 1 with the chip
/// area (h db) and, when the edge touches material, the edge length; projected with seed eq. 2.
/// Adds to f[0..2] (N) and torque (N mm).
inline void add_element_force(const EdgeElement& e, const coeff::CuttingCoefficients& k, double sin_psi,
                              double cos_psi, double chip_area_mm2, bool edge_in_contact, double f[3],
                              double& torque_n_mm) {
  const double ds = edge_in_contact ? e.edge_length_mm : 0.0;
  const double ft = k.ktc_n_per_mm2 * chip_area_mm2 + k.kte_n_per_mm * ds;
  const double fr = k.krc_n_per_mm2 * chip_area_mm2 + k.kre_n_per_mm * ds;
  const double fa = k.kac_n_per_mm2 * chip_area_mm2 + k.kae_n_per_mm * ds;
  f[0] += -sin_psi * e.sin_kappa * fr - cos_psi * ft - sin_psi * e.cos_kappa * fa;
  f[1] += -cos_psi * e.sin_kappa * fr + sin_psi * ft - cos_psi * e.cos_kappa * fa;
  f[2] += e.cos_kappa * fr - e.sin_kappa * fa;
  torque_n_mm += ft * e.r_mm;
}

}  // namespace sphcut::milling
