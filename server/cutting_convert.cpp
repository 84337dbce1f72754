#include "server/cutting_convert.hpp"

#include <initializer_list>
#include <map>
#include <string>
#include <utility>

#include "core/common/error.hpp"
#include "server/material_convert.hpp"

namespace sphcut::server {
namespace {

double or_default(double v, double fallback) { return v != 0.0 ? v : fallback; }

// The enum named by `value` among `choices`; "" keeps `current`; anything else is refused by field.
template <class E>
E named_choice(const char* field, const std::string& value, std::initializer_list<std::pair<const char*, E>> choices,
               E current) {
  if (value.empty()) return current;
  std::string allowed;
  for (const auto& [name, e] : choices) {
    if (value == name) return e;
    allowed += std::string(allowed.empty() ? "'" : " or '") + name + "'";
  }
  throw InvalidArgument(field, "must be " + allowed + ", got '" + value + "'");
}

const char* kernel_name(sph::KernelKind k) {
  return k == sph::KernelKind::kCubicSpline ? "cubic" : "wendland";
}

const char* form_name(sph::ArtificialStressForm f) {
  return f == sph::ArtificialStressForm::kClosingPairs ? "closing_pairs" : "gray_monaghan";
}

// Named as in the run's settings JSON (core canonical_json), so a client reads back what it sent.
void apply_numerics(const v1::SolverSettings& p, sph::SolverOptions& o) {
  o.kernel = named_choice("solver.kernel", p.kernel(),
                          {{"cubic", sph::KernelKind::kCubicSpline}, {"wendland", sph::KernelKind::kWendlandC2}},
                          o.kernel);
  o.artificial_stress_form = named_choice("solver.artificial_stress_form", p.artificial_stress_form(),
                                          {{"gray_monaghan", sph::ArtificialStressForm::kGrayMonaghan},
                                           {"closing_pairs", sph::ArtificialStressForm::kClosingPairs}},
                                          o.artificial_stress_form);
  o.pair_precision = named_choice("solver.pair_precision", p.pair_precision(),
                                  {{"double", sph::PairPrecision::kDouble}, {"float", sph::PairPrecision::kFloat}},
                                  o.pair_precision);
  if (p.has_h_over_dx()) o.h_over_dx = p.h_over_dx();
  if (p.has_cfl()) o.cfl = p.cfl();
  if (p.has_av_alpha()) o.av_alpha = p.av_alpha();
  if (p.has_av_beta()) o.av_beta = p.av_beta();
  if (p.has_av_heating()) o.av_heating = p.av_heating();
  if (p.has_artificial_stress_eps()) o.artificial_stress_eps = p.artificial_stress_eps();
  if (p.has_artificial_stress_n()) o.artificial_stress_n = p.artificial_stress_n();
  if (p.has_xsph_eps()) o.xsph_eps = p.xsph_eps();
  if (p.has_renormalise()) o.renormalise = p.renormalise();
  if (p.has_renormalise_min_det()) o.renormalise_min_det = p.renormalise_min_det();
  if (p.has_renormalise_momentum()) o.renormalise_momentum = p.renormalise_momentum();
  if (p.has_fused_renormalisation()) o.fused_renormalisation = p.fused_renormalisation();
  if (p.has_neighbour_skin()) o.neighbour_skin = p.neighbour_skin();
  if (p.has_tension_cutoff_mpa()) o.tension_cutoff_pa = p.tension_cutoff_mpa() * 1e6;
  if (p.has_heat_conduction()) o.heat_conduction = p.heat_conduction();
  if (p.has_thermal_softening()) o.thermal_softening = p.thermal_softening();
  if (p.has_rate_hardening()) o.rate_hardening = p.rate_hardening();
  if (p.has_tool_stress_from_material()) o.tool_stress_from_material = p.tool_stress_from_material();
  if (p.has_tool_shear_from_material()) o.tool_shear_from_material = p.tool_shear_from_material();
  if (p.has_second_order_gradient()) o.second_order_gradient = p.second_order_gradient();
  if (p.has_stress_estimate_from_actual_rate())
    o.stress_estimate_from_actual_rate = p.stress_estimate_from_actual_rate();
}

void apply_settings(const v1::SolverSettings& p, sph::OrthogonalSpec& s) {
  s.particles_per_feed = or_default(p.particles_per_feed(), s.particles_per_feed);
  s.cut_length_mm = p.cut_length_mm();
  s.workpiece_margin_um = p.workpiece_margin_um();
  s.workpiece_depth_um = p.workpiece_depth_um();
  s.velocity_scale = or_default(p.velocity_scale(), s.velocity_scale);
  s.mass_scale = or_default(p.mass_scale(), s.mass_scale);
  if (!p.contact().empty()) s.contact = p.contact();
  s.eos = p.eos();
  s.friction = p.friction();
  s.tool_backstop_dx = p.tool_backstop_dx();
  s.penetration_stop_dx = p.penetration_stop_dx();
  if (p.has_wall_friction()) s.wall_friction = p.wall_friction();
  s.sticking_wall = p.sticking_wall();
  if (!p.wall_friction_faces().empty()) s.wall_friction_faces = p.wall_friction_faces();
  if (!p.velocity_scale_thermal().empty()) s.velocity_scale_thermal = p.velocity_scale_thermal();
  if (!p.conduction().empty()) s.conduction = p.conduction();
  if (!p.tool_thermal().empty()) s.tool_thermal = p.tool_thermal();
  s.tool_conductivity_w_per_m_k = p.tool_conductivity_w_per_m_k();
  s.tool_density_kg_m3 = p.tool_density_kg_m3();
  s.tool_cp_j_per_kg_k = p.tool_cp_j_per_kg_k();
  s.steady_stop_tol = p.steady_stop_tol();
  s.active_zone_feeds = p.active_zone_feeds();
  s.threads = p.threads();
  if (p.max_steps() != 0) s.max_steps = long(p.max_steps());
  s.realisation_seed = p.realisation_seed();
  apply_numerics(p, s.solver);
}

// Core names of fields that the API keeps elsewhere than at the top of OrthogonalSpec.
const std::map<std::string, std::string>& field_paths() {
  static const std::map<std::string, std::string> paths = [] {
    std::map<std::string, std::string> m{
        {"material", "material_name"},
        {"jc.tm_k", "custom_material.melt_temperature_k"},
        {"jc.tr_k", "custom_material.room_temperature_k"},
        {"jc.eps_rate0_per_s", "custom_material.reference_strain_rate_per_s"}};
    for (const char* f : {"rake_deg", "clearance_deg", "edge_radius_um", "wear_land_um", "wear_angle_deg"})
      m[f] = std::string("edge.") + f;
    // clang-format off
    for (const char* f :
         {"particles_per_feed", "cut_length_mm", "workpiece_margin_um", "workpiece_depth_um", "velocity_scale",
          "mass_scale", "contact", "eos", "friction", "tool_backstop_dx", "penetration_stop_dx", "wall_friction",
          "wall_friction_faces", "sticking_wall", "threads", "max_steps", "realisation_seed", "steady_stop_tol",
          "active_zone_feeds", "conduction", "velocity_scale_thermal", "tool_thermal", "tool_conductivity_w_per_m_k",
          "tool_density_kg_m3", "tool_cp_j_per_kg_k"})
      m[f] = std::string("solver.") + f;
    // clang-format on
    for (const char* f : {"youngs_pa", "poisson", "density_kg_m3", "cp_j_per_kg_k", "conductivity_w_per_m_k",
                          "taylor_quinney"})
      m[f] = std::string("custom_material.") + f;
    for (const char* f : {"a_pa", "b_pa", "n", "c", "m"})
      m[std::string("jc.") + f] = std::string("custom_material.jc_") + f;
    for (const char* f : {"a", "b", "c", "d"})
      m[std::string("jc.tanh_") + f] = std::string("custom_material.tanh_softening.") + f;
    m["mg_s"] = "custom_material.mie_gruneisen.hugoniot_s";
    m["mg_gamma0"] = "custom_material.mie_gruneisen.gruneisen_gamma0";
    return m;
  }();
  return paths;
}

}  // namespace

std::string proto_field_name(const std::string& core_field) {
  const auto it = field_paths().find(core_field);
  return it == field_paths().end() ? core_field : it->second;  // feed_um, speed_m_per_s, solver.*
}

sph::OrthogonalSpec to_core_spec(const v1::OrthogonalSpec& p) {
  sph::OrthogonalSpec s{};  // core defaults for everything the request leaves unset
  s.material_name = p.material_name();
  if (p.material_name().empty()) s.custom_material = to_core_material(p.custom_material());
  s.feed_um = p.feed_um();
  s.rake_deg = p.edge().rake_deg();
  s.clearance_deg = or_default(p.edge().clearance_deg(), s.clearance_deg);
  s.edge_radius_um = p.edge().edge_radius_um();
  s.wear_land_um = p.edge().wear_land_um();
  s.wear_angle_deg = p.edge().wear_angle_deg();
  s.speed_m_per_s = p.speed_m_per_s();
  apply_settings(p.solver(), s);
  return s;
}

void validate_spec(const v1::OrthogonalSpec& spec) {
  const sph::OrthogonalSpec core = to_core_spec(spec);
  try {
    sph::validate(core);
  } catch (const InvalidArgument& e) {
    throw InvalidArgument(proto_field_name(e.field()), e.message());
  }
}

v1::SolverSettings to_proto_solver_settings(const sph::OrthogonalSpec& s) {
  const sph::OrthogonalSpec d{};
  const sph::SolverOptions& o = s.solver;
  const sph::SolverOptions& od = d.solver;
  v1::SolverSettings p;
  if (s.particles_per_feed != d.particles_per_feed) p.set_particles_per_feed(s.particles_per_feed);
  if (s.velocity_scale != d.velocity_scale) p.set_velocity_scale(s.velocity_scale);
  if (s.mass_scale != d.mass_scale) p.set_mass_scale(s.mass_scale);
  if (s.contact != d.contact) p.set_contact(s.contact);
  if (s.velocity_scale_thermal != d.velocity_scale_thermal)
    p.set_velocity_scale_thermal(s.velocity_scale_thermal);
  if (s.conduction != d.conduction) p.set_conduction(s.conduction);
  if (s.tool_thermal != d.tool_thermal) p.set_tool_thermal(s.tool_thermal);
  p.set_tool_conductivity_w_per_m_k(s.tool_conductivity_w_per_m_k);  // core default 0 = proto unset
  p.set_tool_density_kg_m3(s.tool_density_kg_m3);
  p.set_tool_cp_j_per_kg_k(s.tool_cp_j_per_kg_k);
  p.set_cut_length_mm(s.cut_length_mm);  // core default 0 = proto unset
  p.set_workpiece_margin_um(s.workpiece_margin_um);
  p.set_workpiece_depth_um(s.workpiece_depth_um);
  p.set_friction(s.friction);
  p.set_eos(s.eos);
  p.set_tool_backstop_dx(s.tool_backstop_dx);
  p.set_penetration_stop_dx(s.penetration_stop_dx);
  if (s.wall_friction) p.set_wall_friction(*s.wall_friction);
  p.set_sticking_wall(s.sticking_wall);
  if (s.wall_friction_faces != d.wall_friction_faces) p.set_wall_friction_faces(s.wall_friction_faces);
  p.set_steady_stop_tol(s.steady_stop_tol);
  p.set_active_zone_feeds(s.active_zone_feeds);
  p.set_threads(s.threads);
  if (s.max_steps != d.max_steps) p.set_max_steps(s.max_steps);
  p.set_realisation_seed(s.realisation_seed);
  if (o.kernel != od.kernel) p.set_kernel(kernel_name(o.kernel));
  if (o.artificial_stress_form != od.artificial_stress_form)
    p.set_artificial_stress_form(form_name(o.artificial_stress_form));
  if (o.pair_precision != od.pair_precision)
    p.set_pair_precision(o.pair_precision == sph::PairPrecision::kFloat ? "float" : "double");
  if (o.h_over_dx != od.h_over_dx) p.set_h_over_dx(o.h_over_dx);
  if (o.cfl != od.cfl) p.set_cfl(o.cfl);
  if (o.av_alpha != od.av_alpha) p.set_av_alpha(o.av_alpha);
  if (o.av_beta != od.av_beta) p.set_av_beta(o.av_beta);
  if (o.av_heating != od.av_heating) p.set_av_heating(o.av_heating);
  if (o.artificial_stress_eps != od.artificial_stress_eps)
    p.set_artificial_stress_eps(o.artificial_stress_eps);
  if (o.artificial_stress_n != od.artificial_stress_n) p.set_artificial_stress_n(o.artificial_stress_n);
  if (o.xsph_eps != od.xsph_eps) p.set_xsph_eps(o.xsph_eps);
  if (o.renormalise != od.renormalise) p.set_renormalise(o.renormalise);
  if (o.renormalise_min_det != od.renormalise_min_det) p.set_renormalise_min_det(o.renormalise_min_det);
  if (o.renormalise_momentum != od.renormalise_momentum) p.set_renormalise_momentum(o.renormalise_momentum);
  if (o.fused_renormalisation != od.fused_renormalisation) p.set_fused_renormalisation(o.fused_renormalisation);
  if (o.neighbour_skin != od.neighbour_skin) p.set_neighbour_skin(o.neighbour_skin);
  if (o.tension_cutoff_pa != od.tension_cutoff_pa) p.set_tension_cutoff_mpa(o.tension_cutoff_pa * 1e-6);
  if (o.heat_conduction != od.heat_conduction) p.set_heat_conduction(o.heat_conduction);
  if (o.thermal_softening != od.thermal_softening) p.set_thermal_softening(o.thermal_softening);
  if (o.rate_hardening != od.rate_hardening) p.set_rate_hardening(o.rate_hardening);
  if (o.tool_stress_from_material != od.tool_stress_from_material)
    p.set_tool_stress_from_material(o.tool_stress_from_material);
  if (o.tool_shear_from_material != od.tool_shear_from_material)
    p.set_tool_shear_from_material(o.tool_shear_from_material);
  if (o.second_order_gradient != od.second_order_gradient)
    p.set_second_order_gradient(o.second_order_gradient);
  if (o.stress_estimate_from_actual_rate != od.stress_estimate_from_actual_rate)
    p.set_stress_estimate_from_actual_rate(o.stress_estimate_from_actual_rate);
  return p;
}

v1::OrthogonalSpec to_proto_spec(const sph::OrthogonalSpec& s) {
  v1::OrthogonalSpec p;
  if (s.custom_material)
    *p.mutable_custom_material() = to_proto_material(*s.custom_material);
  else
    p.set_material_name(s.material_name);
  p.mutable_edge()->set_rake_deg(s.rake_deg);
  p.mutable_edge()->set_clearance_deg(s.clearance_deg);
  p.mutable_edge()->set_edge_radius_um(s.edge_radius_um);
  p.mutable_edge()->set_wear_land_um(s.wear_land_um);
  p.mutable_edge()->set_wear_angle_deg(s.wear_angle_deg);
  p.set_feed_um(s.feed_um);
  p.set_speed_m_per_s(s.speed_m_per_s);
  *p.mutable_solver() = to_proto_solver_settings(s);
  return p;
}

}  // namespace sphcut::server
