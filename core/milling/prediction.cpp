#include "core/milling/prediction.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "core/common/error.hpp"
#include "core/milling/analytic_model.hpp"
#include "core/milling/cut_geometry.hpp"
#include "core/milling/zmap_model.hpp"

namespace sphcut::milling {
namespace {
// The rule that keeps the cut on the flutes (and, for the Z-map, on the ball), as a field.
const char* const kClimbRule = "axial_depth_mm + |tan(slope_deg)| R0";

}  // namespace

MillingModel parse_model(const std::string& text) {
  if (text == "analytic") return MillingModel::kAnalytic;
  if (text == "zmap") return MillingModel::kZmap;
  throw InvalidArgument("model", "must be one of analytic, zmap; got '" + text + "'");
}

std::string to_string(MillingModel model) { return model == MillingModel::kZmap ? "zmap" : "analytic"; }

void validate(const MillingRequest& r) {
  validate(r.cutter);
  const double d = r.cutter.diameter_mm;
  require_in_range("feed_per_tooth_mm", r.feed_per_tooth_mm, 1e-6, 0.25 * d);
  require_in_range("axial_depth_mm", r.axial_depth_mm, 1e-6, r.cutter.effective_flute_length_mm());
  require_in_range("radial_depth_mm", r.radial_depth_mm, 0.0, d);
  require_in_left_open_range("spindle_rpm", r.spindle_rpm, 0.0, 1e6);
  require_in_open_range("slope_deg", r.slope_deg, -45.0, 45.0);
  require_in_range("angle_step_deg", r.angle_step_deg, 0.05, 10.0);
  if (r.zmap_cell_mm != 0) require_in_range("zmap_cell_mm", r.zmap_cell_mm, 0.002, 1.0);
  // A cell size the analytic model would ignore is a request for the other model, not a no-op.
  if (r.model == MillingModel::kAnalytic && r.zmap_cell_mm != 0)
    throw InvalidArgument("zmap_cell_mm",
                          "applies to model zmap only (the analytic prediction has no Z-map), got " +
                              format_number(r.zmap_cell_mm) + " mm");
  if (r.edge_element_mm != 0) require_in_range("edge_element_mm", r.edge_element_mm, 0.001, 1.0);
  r.coefficients.validate();
  // On an inclined surface the cut climbs |tan(slope)| R0 above the axial depth on one side: past
  // the flutes the edge does not cut, and the forces would be silently short. The depth, the slope
  // and the flute length break the rule together: the field is the rule.
  const double r0 = r.cutter.radius_mm(), flute_mm = r.cutter.effective_flute_length_mm();
  const double climb_mm = r.axial_depth_mm + std::abs(std::tan(r.slope_deg * std::numbers::pi / 180)) * r0;
  const std::string climb = "got " + format_number(r.axial_depth_mm) + " + |tan(" + format_number(r.slope_deg) + ")| " +
                            format_number(r0) + " = " + format_number(climb_mm) + " mm";
  if (climb_mm > flute_mm + 1e-12)
    throw InvalidArgument(
        kClimbRule,
        "must be <= the flute length " + format_number(flute_mm) + " mm" +
            (r.cutter.flute_length_mm > 0 ? " (flute_length_mm)" : " (the diameter: flute_length_mm unset)") +
            ": past it the edge does not cut, " + climb);
  if (r.model == MillingModel::kZmap) {
    if (r.cutter.type != CutterType::kBall)
      throw InvalidArgument("cutter", "model zmap supports ball only (use model analytic for flat and bull)");
    if (climb_mm > r0 + 1e-12)
      throw InvalidArgument(kClimbRule, "with model zmap must be <= R0 = " + format_number(r0) +
                                            " mm (the Z-map cuts with the ball only), " + climb);
    // The grid spans the tool's reach over about a revolution's travel (zmap_forces): refuse what
    // would not fit in memory before allocating it.
    const double w = r.zmap_cell_mm > 0 ? r.zmap_cell_mm : default_zmap_cell_mm(r.cutter);
    const double d_mm = 2 * r.cutter.radius_mm(), travel_mm = 2 * r.feed_per_tooth_mm * r.cutter.flutes;
    const double cells = (d_mm + travel_mm + 4 * w) / w * ((d_mm + 4 * w) / w);
    if (cells > kMaxZmapCells) {
      char msg[240];
      std::snprintf(msg, sizeof msg,
                    "a Z-map of ~%.3g cells (a %.4g mm tool at %.4g mm cells) is over the limit of %.3g; use cells of "
                    "at least %.3g mm",
                    cells, d_mm, w, kMaxZmapCells, w * std::sqrt(cells / kMaxZmapCells) * 1.01);
      throw InvalidArgument("zmap_cell_mm", msg);
    }
  }
}

SeriesSummary summarize(const std::vector<double>& v) {
  SeriesSummary s;
  if (v.empty()) return s;
  s.min = *std::min_element(v.begin(), v.end());
  s.max = *std::max_element(v.begin(), v.end());
  double sum = 0;
  for (double x : v) sum += x;
  s.mean = sum / static_cast<double>(v.size());
  return s;
}

MillingPrediction predict_milling_forces(const MillingRequest& r) {
  validate(r);
  const auto start = std::chrono::steady_clock::now();
  MillingPrediction p;
  p.model = to_string(r.model);
  ForceHistory h;
  if (r.model == MillingModel::kZmap) {
    const double element = r.edge_element_mm > 0 ? r.edge_element_mm : default_zmap_element_mm(r.cutter);
    p.zmap_cell_mm = r.zmap_cell_mm > 0 ? r.zmap_cell_mm : default_zmap_cell_mm(r.cutter);
    const CutGeometry g = make_cut_geometry(r, element);
    p.edge_elements = static_cast<long>(g.elements.size());
    h = zmap_forces(g, r.cutter, p.zmap_cell_mm);
  } else {
    const double element = r.edge_element_mm > 0 ? r.edge_element_mm : default_analytic_element_mm(r.cutter);
    const CutGeometry g = make_cut_geometry(r, element);
    p.edge_elements = static_cast<long>(g.elements.size());
    h = analytic_forces(g);
  }
  const size_t n = h.fx_n.size();
  const double omega_rad_per_s = r.spindle_rpm * 2 * std::numbers::pi / 60.0;
  p.angle_deg.resize(n);
  p.torque_nm.resize(n);
  p.power_w.resize(n);
  for (size_t k = 0; k < n; ++k) {
    p.angle_deg[k] = 360.0 * static_cast<double>(k) / static_cast<double>(n);
    p.torque_nm[k] = h.torque_n_mm[k] * 1e-3;
    p.power_w[k] = p.torque_nm[k] * omega_rad_per_s;
  }
  p.fx_n = std::move(h.fx_n);
  p.fy_n = std::move(h.fy_n);
  p.fz_n = std::move(h.fz_n);
  p.fx = summarize(p.fx_n);
  p.fy = summarize(p.fy_n);
  p.fz = summarize(p.fz_n);
  p.torque = summarize(p.torque_nm);
  p.power = summarize(p.power_w);
  p.elapsed_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return p;
}

}  // namespace sphcut::milling
