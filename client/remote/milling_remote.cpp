#include "client/remote/milling_remote.hpp"

namespace sphcut::cli {
namespace {

v1::PredictForcesRequest to_proto(const std::string& material, double rake_deg, double edge_radius_um,
                                  const milling::MillingRequest& r) {
  v1::PredictForcesRequest req;
  req.set_material_name(material);
  req.mutable_edge()->set_rake_deg(rake_deg);
  req.mutable_edge()->set_edge_radius_um(edge_radius_um);
  auto* c = req.mutable_cutter();
  c->set_type(milling::to_string(r.cutter.type));
  c->set_diameter_mm(r.cutter.diameter_mm);
  c->set_flutes(r.cutter.flutes);
  c->set_helix_deg(r.cutter.helix_deg);
  c->set_corner_radius_mm(r.cutter.corner_radius_mm);
  c->set_flute_length_mm(r.cutter.flute_length_mm);
  req.set_feed_per_tooth_mm(r.feed_per_tooth_mm);
  req.set_axial_depth_mm(r.axial_depth_mm);
  req.set_radial_depth_mm(r.radial_depth_mm);
  req.set_up_milling(r.up_milling);
  req.set_spindle_rpm(r.spindle_rpm);
  req.set_slope_deg(r.slope_deg);
  req.set_model(milling::to_string(r.model));
  req.set_angle_step_deg(r.angle_step_deg);
  req.set_zmap_cell_mm(r.zmap_cell_mm);
  req.set_edge_element_mm(r.edge_element_mm);
  return req;
}

milling::SeriesSummary from_proto(const v1::SeriesSummary& s) { return {s.min(), s.max(), s.mean()}; }

template <class Field>
std::vector<double> vec(const Field& f) {
  return {f.begin(), f.end()};
}

}  // namespace

ServicePrediction predict_with_cached_coefficients(const SessionOptions& options, const std::string& material,
                                                   double rake_deg, double edge_radius_um,
                                                   const milling::MillingRequest& request) {
  SessionOptions o = options;
  o.run_jobs = false;  // a prediction never runs SPH jobs
  Session session(o);
  v1::PredictForcesResponse resp;
  check(session.milling().PredictForces(make_context().get(), to_proto(material, rake_deg, edge_radius_um, request), &resp));
  v1::GetCoefficientSetRequest get;
  get.set_name(resp.coefficient_set());
  v1::CoefficientSet set;
  check(session.coefficients().GetCoefficientSet(make_context().get(), get, &set));

  ServicePrediction out;
  out.coefficient_set = set.name();
  out.coefficients = coeff::CoefficientModel::from_orthogonal(
      {set.shear_stress_mpa(), set.shear_angle_deg(), set.friction_angle_deg(), set.rake_deg()},
      {set.kte_n_per_mm(), set.kre_n_per_mm(), set.kae_n_per_mm()});
  milling::MillingPrediction& p = out.prediction;
  p.angle_deg = vec(resp.angle_deg());
  p.fx_n = vec(resp.fx_n());
  p.fy_n = vec(resp.fy_n());
  p.fz_n = vec(resp.fz_n());
  p.torque_nm = vec(resp.torque_nm());
  p.power_w = vec(resp.power_w());
  p.fx = from_proto(resp.fx());
  p.fy = from_proto(resp.fy());
  p.fz = from_proto(resp.fz());
  p.torque = from_proto(resp.torque());
  p.power = from_proto(resp.power());
  p.elapsed_ms = resp.elapsed_ms();
  p.edge_elements = resp.edge_elements();
  p.zmap_cell_mm = resp.zmap_cell_mm();
  p.model = milling::to_string(request.model);
  return out;
}

}  // namespace sphcut::cli
