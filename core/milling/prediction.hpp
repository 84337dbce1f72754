#pragma once
// Milling force prediction: the request (cutter, cut, coefficients, model), its validation, and
// the force history over one revolution. Forces are ON THE TOOL in the frame of DESIGN.md §5
// (z up the tool axis from the tip, feed along +x, rotation clockwise seen from the spindle,
// angles clockwise from +y). Lengths in mm, forces in N, torque in N m, power in W.
#include <string>
#include <vector>

#include "core/coeff/coefficient_model.hpp"
#include "core/milling/cutter.hpp"

namespace sphcut::milling {

enum class MillingModel { kAnalytic, kZmap };
/// "analytic" | "zmap" -> MillingModel; InvalidArgument naming "model" otherwise.
MillingModel parse_model(const std::string& text);
std::string to_string(MillingModel model);

struct MillingRequest {
  Cutter cutter;
  double feed_per_tooth_mm = 0.1;  ///< c, measured along the (possibly inclined) path, in (0, D/4]
  double axial_depth_mm = 1.0;     ///< ap: stock top above the tool tip (vertical), in (0, flute length]
  double radial_depth_mm = 0.0;    ///< AE in [0, D]; 0 (or D) = full slot
  bool up_milling = false;         ///< AE < D: stock on the up-milling side (entry at zero chip); else down
  double spindle_rpm = 10000;      ///< for power only, in (0, 1e6]
  /// Inclination of the machined surface and of the straight tool path, in (-45, 45):
  /// > 0 up-hill (path rises along +x), < 0 down-hill. The depth ap stays constant along the path.
  double slope_deg = 0.0;
  MillingModel model = MillingModel::kAnalytic;
  double angle_step_deg = 1.0;   ///< rotation step, in [0.05, 10]; rounded so 360/step is whole
  double zmap_cell_mm = 0.0;     ///< Z-map cell size, 0 = default (R0 / 200); else [0.002, 1]
  double edge_element_mm = 0.0;  ///< edge element length, 0 = default per model; else [0.001, 1]
  coeff::CoefficientModel coefficients;
};

/// Throws InvalidArgument naming the field ("axial_depth_mm", "cutter", ...) and its range.
void validate(const MillingRequest& request);

struct SeriesSummary {
  double min = 0, max = 0, mean = 0;
};
SeriesSummary summarize(const std::vector<double>& values);

struct MillingPrediction {
  std::vector<double> angle_deg;  ///< rotation of flute 1 at the tip, one revolution
  std::vector<double> fx_n, fy_n, fz_n, torque_nm, power_w;
  SeriesSummary fx, fy, fz, torque, power;
  double elapsed_ms = 0;    ///< compute time of the model (wall clock)
  std::string model;        ///< "analytic" | "zmap"
  long edge_elements = 0;   ///< elements per flute used
  double zmap_cell_mm = 0;  ///< cell size used (zmap only)
};

/// Runs the requested model. Throws InvalidArgument for bad requests.
MillingPrediction predict_milling_forces(const MillingRequest& request);

}  // namespace sphcut::milling
