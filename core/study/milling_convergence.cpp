#include "core/study/milling_convergence.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>

#include "core/common/error.hpp"
#include "core/io/plot.hpp"

namespace sphcut::study {

milling::MillingRequest reference_milling_request() {
  milling::MillingRequest r;
  r.cutter.type = milling::CutterType::kBall;
  r.cutter.diameter_mm = 8;
  r.cutter.flutes = 2;
  r.cutter.helix_deg = 30;
  r.feed_per_tooth_mm = 0.15;
  r.axial_depth_mm = 2;
  r.radial_depth_mm = 0;
  r.angle_step_deg = 1;
  coeff::CuttingCoefficients k;
  k.ktc_n_per_mm2 = 2172.1, k.krc_n_per_mm2 = 848.90, k.kac_n_per_mm2 = -725.07;
  k.kte_n_per_mm = 17.29, k.kre_n_per_mm = 7.79, k.kae_n_per_mm = -6.63;
  r.coefficients = coeff::CoefficientModel::constant(k);
  return r;
}

MillingConvergenceRow compare_zmap_to_analytic(milling::MillingRequest request) {
  milling::MillingRequest analytic = request;  // the reference: the same cut, without a Z-map
  analytic.model = milling::MillingModel::kAnalytic;
  analytic.zmap_cell_mm = 0;
  const auto a = milling::predict_milling_forces(analytic);
  request.model = milling::MillingModel::kZmap;
  const auto z = milling::predict_milling_forces(request);
  if (a.fx_n.size() != z.fx_n.size())
    throw NumericalFailure("analytic and Z-map models returned different angle counts");
  MillingConvergenceRow row;
  row.zmap_cell_mm = z.zmap_cell_mm;
  row.angle_step_deg = a.angle_deg.size() > 1 ? a.angle_deg[1] - a.angle_deg[0] : request.angle_step_deg;
  row.steps_per_rev = long(a.fx_n.size());
  row.edge_element_mm = request.edge_element_mm;
  double sum = 0, peak = 0;
  for (std::size_t k = 0; k < a.fx_n.size(); ++k) {
    const double dx = z.fx_n[k] - a.fx_n[k], dy = z.fy_n[k] - a.fy_n[k], dz = z.fz_n[k] - a.fz_n[k];
    sum += dx * dx + dy * dy + dz * dz;
    peak = std::max(peak, std::sqrt(a.fx_n[k] * a.fx_n[k] + a.fy_n[k] * a.fy_n[k] + a.fz_n[k] * a.fz_n[k]));
  }
  row.peak_force_n = peak;
  row.rms_error_over_peak = peak > 0 ? std::sqrt(sum / double(a.fx_n.size())) / peak : 0;
  row.zmap_ms_per_rev = z.elapsed_ms;
  row.analytic_ms_per_rev = a.elapsed_ms;
  return row;
}

std::vector<MillingConvergenceRow> run_milling_convergence(const milling::MillingRequest& base,
                                                           const std::vector<double>& cells_mm,
                                                           const std::vector<double>& angle_steps_deg,
                                                           const std::vector<double>& elements_mm) {
  for (double c : cells_mm) require_in_range("zmap_cell_mm", c, 0.002, 1.0);
  for (double e : elements_mm) require_in_range("edge_element_mm", e, 0.001, 1.0);
  for (double s : angle_steps_deg) require_in_range("angle_step_deg", s, 0.05, 10.0);
  std::vector<MillingConvergenceRow> rows;
  for (double c : cells_mm) {
    auto r = base;
    r.zmap_cell_mm = c;
    rows.push_back(compare_zmap_to_analytic(r));
  }
  for (double s : angle_steps_deg) {
    auto r = base;
    r.angle_step_deg = s;
    rows.push_back(compare_zmap_to_analytic(r));
  }
  for (double e : elements_mm) {
    auto r = base;
    r.edge_element_mm = e;
    rows.push_back(compare_zmap_to_analytic(r));
  }
  return rows;
}

std::string milling_convergence_text(const std::vector<MillingConvergenceRow>& rows) {
  std::string out;
  char buf[256];
  std::snprintf(buf, sizeof buf, "%10s %9s %8s %8s %12s %10s %12s %12s\n", "cell_mm", "step_deg", "elem_mm", "steps", "rms/peak_%",
                "peak_N", "zmap_ms/rev", "analyt_ms/rev");
  out += buf;
  for (const auto& r : rows) {
    std::snprintf(buf, sizeof buf, "%10.4f %9.3f %8.4f %8ld %12.3f %10.1f %12.2f %12.2f\n", r.zmap_cell_mm,
                  r.angle_step_deg, r.edge_element_mm, r.steps_per_rev, 100 * r.rms_error_over_peak, r.peak_force_n, r.zmap_ms_per_rev,
                  r.analytic_ms_per_rev);
    out += buf;
  }
  return out;
}

std::string milling_convergence_json(const std::vector<MillingConvergenceRow>& rows) {
  nlohmann::json arr = nlohmann::json::array();
  for (const auto& r : rows)
    arr.push_back({{"zmap_cell_mm", r.zmap_cell_mm},
                   {"angle_step_deg", r.angle_step_deg},
                   {"edge_element_mm", r.edge_element_mm},
                   {"steps_per_rev", r.steps_per_rev},
                   {"rms_error_over_peak", r.rms_error_over_peak},
                   {"peak_force_n", r.peak_force_n},
                   {"zmap_ms_per_rev", r.zmap_ms_per_rev},
                   {"analytic_ms_per_rev", r.analytic_ms_per_rev}});
  return arr.dump(2);
}

void write_milling_convergence_png(const std::string& path, const std::vector<MillingConvergenceRow>& rows,
                                   std::size_t cell_rows, std::size_t step_rows) {
  io::PlotSeries cells{"Z-map cell size sweep", {}, {}}, steps{"angle step sweep", {}, {}};
  io::PlotSeries elems{"edge element sweep", {}, {}};
  for (std::size_t i = 0; i < rows.size(); ++i) {
    auto& s = i < cell_rows ? cells : i < cell_rows + step_rows ? steps : elems;
    s.x.push_back(std::max(rows[i].zmap_ms_per_rev, 1e-3));
    s.y.push_back(std::max(100 * rows[i].rms_error_over_peak, 1e-4));
  }
  io::LinePlotOptions o;
  o.title = "Z-map vs analytic model";
  o.x_label = "time per revolution (ms)";
  o.y_label = "RMS |dF| / peak |F| (%)";
  o.log_x = o.log_y = true;
  o.markers = true;
  std::vector<io::PlotSeries> series;
  if (!cells.x.empty()) series.push_back(cells);
  if (!steps.x.empty()) series.push_back(steps);
  if (!elems.x.empty()) series.push_back(elems);
  io::write_line_plot_png(path, series, o);
}

}  // namespace sphcut::study
