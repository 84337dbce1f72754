#pragma once
// Run time against error of the Z-map milling model: the same request at several Z-map cell
// sizes and rotation steps, each compared with the analytic (Lee-Altintas) model at the same
// angles. Error = RMS over the revolution of |F_zmap - F_analytic| (3D vector) / peak |F_analytic|.
#include <string>
#include <vector>

#include "core/milling/prediction.hpp"

namespace sphcut::study {

/// One configuration of the sweep.
struct MillingConvergenceRow {
  double zmap_cell_mm = 0, angle_step_deg = 0;
  double edge_element_mm = 0;       ///< 0 = each model's default
  double rms_error_over_peak = 0;   ///< relative, see the file comment
  double peak_force_n = 0;          ///< peak |F| of the analytic model
  double zmap_ms_per_rev = 0, analytic_ms_per_rev = 0;  ///< compute time of one revolution
  long steps_per_rev = 0;
};

/// The seed's Table 6 case (Lamikiz: AA7075-T6, ball R0 = 4 mm, 2 flutes, helix 30 deg, 0.15
/// mm/tooth, ap 2 mm, slot) with Altintas' constant slotting coefficients, flat surface.
milling::MillingRequest reference_milling_request();

/// Varies the cell size at `base.angle_step_deg`, then the angle step at the default cell size
/// (base.zmap_cell_mm, 0 = model default), then the edge element length (both models the
/// same). Cells in [0.002, 1] mm, steps in [0.05, 10] deg, elements in [0.001, 1] mm
/// (InvalidArgument "zmap_cell_mm" / "angle_step_deg" / "edge_element_mm").
std::vector<MillingConvergenceRow> run_milling_convergence(const milling::MillingRequest& base,
                                                           const std::vector<double>& cells_mm,
                                                           const std::vector<double>& angle_steps_deg,
                                                           const std::vector<double>& elements_mm = {});

/// Compares one Z-map configuration with the analytic model (exposed for tests).
MillingConvergenceRow compare_zmap_to_analytic(milling::MillingRequest request);

std::string milling_convergence_text(const std::vector<MillingConvergenceRow>& rows);
std::string milling_convergence_json(const std::vector<MillingConvergenceRow>& rows);
/// PNG of error (%) against time per revolution (ms), log axes: one series per swept axis
/// (the first cell_rows rows, the next step_rows rows, the rest).
void write_milling_convergence_png(const std::string& path, const std::vector<MillingConvergenceRow>& rows,
                                   std::size_t cell_rows, std::size_t step_rows);

}  // namespace sphcut::study
