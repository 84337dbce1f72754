// proto PredictForcesRequest + CoefficientSet -> core MillingRequest -> proto response.
#include "core/common/error.hpp"
#include "server/milling_service.hpp"

#include "core/milling/prediction.hpp"

namespace sphcut::server {
namespace {

double or_default(double v, double fallback) { return v != 0.0 ? v : fallback; }

milling::MillingRequest to_core(const v1::CoefficientSet& set, const v1::PredictForcesRequest& req) {
  milling::MillingRequest r;
  r.cutter.type = milling::parse_cutter_type(req.cutter().type().empty() ? "ball" : req.cutter().type());
  r.cutter.diameter_mm = req.cutter().diameter_mm();
  r.cutter.flutes = req.cutter().flutes();
  r.cutter.helix_deg = req.cutter().helix_deg();
  r.cutter.corner_radius_mm = req.cutter().corner_radius_mm();
  r.cutter.flute_length_mm = req.cutter().flute_length_mm();
  r.feed_per_tooth_mm = req.feed_per_tooth_mm();
  r.axial_depth_mm = req.axial_depth_mm();
  r.radial_depth_mm = req.radial_depth_mm();
  r.up_milling = req.up_milling();
  r.spindle_rpm = or_default(req.spindle_rpm(), 10000);
  r.slope_deg = req.slope_deg();
  r.model = milling::parse_model(req.model().empty() ? "analytic" : req.model());
  r.angle_step_deg = or_default(req.angle_step_deg(), 1.0);
  r.zmap_cell_mm = req.zmap_cell_mm();
  r.edge_element_mm = req.edge_element_mm();
  // Shearing coefficients per edge element from the oblique transform at its local helix.
  r.coefficients = coeff::CoefficientModel::from_orthogonal(
      {set.shear_stress_mpa(), set.shear_angle_deg(), set.friction_angle_deg(), set.rake_deg()},
      {set.kte_n_per_mm(), set.kre_n_per_mm(), set.kae_n_per_mm()});
  milling::validate(r);
  return r;
}

void copy_summary(const milling::SeriesSummary& s, v1::SeriesSummary* out) {
  out->set_min(s.min);
  out->set_max(s.max);
  out->set_mean(s.mean);
}

}  // namespace

void predict_with_set(const v1::CoefficientSet& set, const v1::PredictForcesRequest& req,
                      v1::PredictForcesResponse* out) {
  const milling::MillingPrediction p = milling::predict_milling_forces(to_core(set, req));
  out->set_coefficient_set(set.name());
  *out->mutable_angle_deg() = {p.angle_deg.begin(), p.angle_deg.end()};
  *out->mutable_fx_n() = {p.fx_n.begin(), p.fx_n.end()};
  *out->mutable_fy_n() = {p.fy_n.begin(), p.fy_n.end()};
  *out->mutable_fz_n() = {p.fz_n.begin(), p.fz_n.end()};
  *out->mutable_torque_nm() = {p.torque_nm.begin(), p.torque_nm.end()};
  *out->mutable_power_w() = {p.power_w.begin(), p.power_w.end()};
  copy_summary(p.fx, out->mutable_fx());
  copy_summary(p.fy, out->mutable_fy());
  copy_summary(p.fz, out->mutable_fz());
  copy_summary(p.torque, out->mutable_torque());
  copy_summary(p.power, out->mutable_power());
  out->set_elapsed_ms(p.elapsed_ms);
  out->set_edge_elements(p.edge_elements);
  out->set_zmap_cell_mm(p.zmap_cell_mm);
}

}  // namespace sphcut::server
