#include "core/sph/cutting/orthogonal_spec.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "core/common/error.hpp"
#include "core/common/version.hpp"
#include "core/sph/cutting/penalty_contact.hpp"
#include "core/sph/cutting/penetration_stop.hpp"
#include "core/sph/cutting/realisation.hpp"
#include "core/sph/time_step.hpp"

namespace sphcut::sph {
namespace {

/// The scene's workpiece (the tool's layers left at their default).
SceneOptions workpiece_scene_options(const OrthogonalSpec& s) {
  SceneOptions o;
  o.feed_m = s.feed_um * 1e-6;
  o.particles_per_feed = s.particles_per_feed;
  o.cut_length_m = s.cut_length_mm * 1e-3;
  o.margin_m = s.workpiece_margin_um * 1e-6;
  o.depth_below_cut_m = s.workpiece_depth_um * 1e-6;
  return o;
}

/// The largest time step the run's solver can take: its limit (time_step.hpp) with every particle
/// at rest, as speeds and accelerations only shrink it.
double largest_dt_s(const OrthogonalSpec& s) {
  const Material m = simulated_material(s);  // validate() has resolved the library name already
  const SolverOptions opt = simulated_solver_options(s);
  const double h = opt.h_over_dx * s.feed_um * 1e-6 / s.particles_per_feed;
  return time_step_limit_s(opt, m, h, m.sound_speed_m_per_s(), 0.0);  // as the integrator's
}
const char* kernel_name(KernelKind k) { return k == KernelKind::kCubicSpline ? "cubic" : "wendland"; }

nlohmann::json material_json(const Material& m) {
  nlohmann::json j = {{"name", m.name},
          {"jc", {{"a_pa", m.jc.a_pa}, {"b_pa", m.jc.b_pa}, {"n", m.jc.n}, {"c", m.jc.c}, {"m", m.jc.m},
                  {"tm_k", m.jc.tm_k}, {"tr_k", m.jc.tr_k}, {"eps_rate0_per_s", m.jc.eps_rate0_per_s}}},
          {"youngs_pa", m.youngs_pa}, {"poisson", m.poisson}, {"density_kg_m3", m.density_kg_m3},
          {"cp_j_per_kg_k", m.cp_j_per_kg_k}, {"conductivity_w_per_m_k", m.conductivity_w_per_m_k},
          {"taylor_quinney", m.taylor_quinney},
          {"eos", m.eos == EosKind::kLinear ? "linear" : "mie_gruneisen"}, {"mg_s", m.mg_s},
          {"mg_gamma0", m.mg_gamma0}, {"plastic", m.plastic}};
  // Only a softening law carries it: plain JC materials keep the canonical text (the cache key).
  if (m.jc.tanh.enabled)
    j["jc"]["tanh"] = {{"a", m.jc.tanh.a}, {"b", m.jc.tanh.b}, {"c", m.jc.tanh.c}, {"d", m.jc.tanh.d}};
  return j;
}

nlohmann::json solver_json(const SolverOptions& s) {
  nlohmann::json j = {{"kernel", kernel_name(s.kernel)}, {"h_over_dx", s.h_over_dx}, {"renormalise", s.renormalise},
          {"renormalise_momentum", s.renormalise_momentum},
          {"renormalise_min_det", s.renormalise_min_det}, {"av_alpha", s.av_alpha}, {"av_beta", s.av_beta},
          {"av_heating", s.av_heating}, {"artificial_stress_eps", s.artificial_stress_eps},
          {"artificial_stress_n", s.artificial_stress_n},
          {"artificial_stress_form",
           s.artificial_stress_form == ArtificialStressForm::kClosingPairs ? "closing_pairs" : "gray_monaghan"},
          {"second_order_gradient", s.second_order_gradient}, {"xsph_eps", s.xsph_eps}, {"cfl", s.cfl},
          {"max_dt_s", std::isfinite(s.max_dt_s) ? nlohmann::json(s.max_dt_s) : nlohmann::json("inf")},
          {"heat_conduction", s.heat_conduction}, {"thermal_softening", s.thermal_softening},
          {"rate_hardening", s.rate_hardening}, {"tool_stress_from_material", s.tool_stress_from_material},
          {"tool_shear_from_material", s.tool_shear_from_material},
          {"stress_estimate_from_actual_rate", s.stress_estimate_from_actual_rate},
          {"pair_precision", s.pair_precision == PairPrecision::kFloat ? "float" : "double"},
          {"fused_renormalisation", s.fused_renormalisation}};
  // Only when non-zero: a spec with the every-step sort keeps the canonical text (the cache key) it
  // had before the skin existed, which is right, since its results are the same bits; a default
  // spec (0.02 since session 8) gets a new key.
  if (s.neighbour_skin != 0) j["neighbour_skin"] = s.neighbour_skin;
  if (s.tension_cutoff_pa > 0) j["tension_cutoff_mpa"] = s.tension_cutoff_pa * 1e-6;  // only when set, as above
  return j;
}
}  // namespace

void validate(const OrthogonalSpec& s) {
  if (s.custom_material && !s.material_name.empty())
    throw InvalidArgument("material", "give either a library name or a custom law (--jc), not both");
  if (!s.custom_material && s.material_name.empty())
    throw InvalidArgument("material", "a library name (--material) or a custom law (--jc) is required");
  if (s.custom_material) validate(*s.custom_material);
  else find_material(s.material_name);  // NotFound listing the library: a queued job failed only when it ran
  if (!s.eos.empty() && s.eos != "linear" && s.eos != "mie_gruneisen")
    throw InvalidArgument("eos", "must be 'linear' or 'mie_gruneisen' (empty: the material's own), got '" + s.eos + "'");
  if (s.custom_material && !s.custom_material->hugoniot_given &&
      (s.eos == "mie_gruneisen" || (s.eos.empty() && s.custom_material->eos == EosKind::kMieGruneisen)))
    throw InvalidArgument("eos", "mie_gruneisen needs the law's Hugoniot slope s and Grueneisen gamma0; a custom law "
                                 "carries them only when it gives them (CLI --hugoniot-s and --gruneisen-gamma0, "
                                 "API custom_material.mie_gruneisen)");
  require_in_range("feed_um", s.feed_um, 1, 5000);
  require_in_left_open_range("speed_m_per_s", s.speed_m_per_s, 0, 1000);
  require_in_range("velocity_scale", s.velocity_scale, 1, 100);
  require_in_range("mass_scale", s.mass_scale, 1, 1e4);
  require_in_range("particles_per_feed", s.particles_per_feed, 2, 40);
  require_in_range("cut_length_mm", s.cut_length_mm, 0, 50);
  require_in_range("workpiece_margin_um", s.workpiece_margin_um, 0, 50000);
  require_in_range("workpiece_depth_um", s.workpiece_depth_um, 0, 50000);
  if (s.contact != "particles" && s.contact != "penalty")
    throw InvalidArgument("contact", "must be 'particles' or 'penalty', got '" + s.contact + "'");
  require_in_range("friction", s.friction, 0, 2);
  require_in_range("tool_backstop_dx", s.tool_backstop_dx, 0, 1);
  if (s.tool_backstop_dx > 0 && s.contact != "particles")
    throw InvalidArgument("tool_backstop_dx", "applies only to --contact particles (the penalty contact is the "
                                              "analytic tool already)");
  require_in_range("penetration_stop_dx", s.penetration_stop_dx, 0, 1);
  if (s.penetration_stop_dx > 0 && s.contact != "particles")
    throw InvalidArgument("penetration_stop_dx", "applies only to --contact particles (the penalty contact is the "
                                                 "analytic tool already)");
  if (s.friction > 0 && s.contact != "penalty")
    throw InvalidArgument("friction", "a Coulomb coefficient applies only to --contact penalty (with tool "
                                      "particles friction emerges from the particle interactions)");
  if (s.wall_friction) {
    require_in_range("wall_friction", *s.wall_friction, 0, 2);
    if (s.contact != "particles")
      throw InvalidArgument("wall_friction", "bounds the tool particles' wall: only with --contact particles (the "
                                             "penalty contact has --friction)");
    if (!s.solver.tool_stress_from_material)
      throw InvalidArgument("wall_friction", "needs solver.tool_stress_from_material = true (the wall's borrowed "
                                             "stress is what it bounds)");
    if (s.solver.second_order_gradient)
      throw InvalidArgument("wall_friction", "not with solver.second_order_gradient (its forces are not pair terms)");
  }
  if (s.sticking_wall) {
    if (s.wall_friction)
      throw InvalidArgument("wall_friction",
                            "a Coulomb bound contradicts the sticking wall: give one of them");
    if (s.contact != "particles")
      throw InvalidArgument("sticking_wall",
                            "the sticking wall is the tool particles': only with --contact particles");
  }
  if (s.wall_friction_faces != "flank" && s.wall_friction_faces != "all" &&
      s.wall_friction_faces != "no_adhesion" && s.wall_friction_faces != "release")
    throw InvalidArgument("wall_friction_faces", "must be 'flank', 'all', 'no_adhesion' or 'release', got '" +
                                                     s.wall_friction_faces + "'");
  if (!wall_friction_in_effect(s) && s.wall_friction_faces != "flank")
    throw InvalidArgument("wall_friction_faces",
                          "needs a Coulomb bound on the wall (not with the sticking wall, "
                          "the penalty contact or a wall without borrowed stress)");
  require_in_range("threads", s.threads, 0, 256);
  require_in_range("max_steps", double(s.max_steps), 1, 1e12);
  if (s.realisation_seed < 0)  // the integer bound in full: require_in_range prints 2.14748e+09
    throw InvalidArgument("realisation_seed", "must be in [0, " + std::to_string(kMaxRealisationSeed) + "], got " +
                                                  std::to_string(s.realisation_seed));
  require_in_range("steady_stop_tol", s.steady_stop_tol, 0, 0.5);
  require_in_range("active_zone_feeds", s.active_zone_feeds, 0, 100);
  if (s.conduction != "auto" && s.conduction != "on" && s.conduction != "off")
    throw InvalidArgument("conduction", "must be 'auto', 'on' or 'off', got '" + s.conduction + "'");
  if (s.velocity_scale_thermal != "consistent" && s.velocity_scale_thermal != "none")
    throw InvalidArgument("velocity_scale_thermal",
                          "must be 'consistent' or 'none', got '" + s.velocity_scale_thermal + "'");
  if (s.tool_thermal != "sink" && s.tool_thermal != "carbide" && s.tool_thermal != "insulated" &&
      s.tool_thermal != "custom")
    throw InvalidArgument("tool_thermal",
                          "must be 'sink', 'carbide', 'insulated' or 'custom', got '" + s.tool_thermal + "'");
  {  // the tool's own properties: all three with "custom", none otherwise (nothing typed is ignored)
    struct Property {
      const char* field;
      double value, max;
    };
    const Property props[] = {{"tool_conductivity_w_per_m_k", s.tool_conductivity_w_per_m_k, 1e4},
                              {"tool_density_kg_m3", s.tool_density_kg_m3, 1e5},
                              {"tool_cp_j_per_kg_k", s.tool_cp_j_per_kg_k, 1e5}};
    for (const auto& [field, value, max] : props) {
      if (s.tool_thermal == "custom")
        require_in_left_open_range(field, value, 0, max);
      else if (value != 0)
        throw InvalidArgument(
            field, "is a property of the tool_thermal 'custom' tool: give that mode too, or drop it");
    }
  }
  if (s.tool_thermal != "sink" && s.contact != "particles")
    throw InvalidArgument("tool_thermal",
                          "needs --contact particles (the penalty contact's tool has no "
                          "particles to conduct heat into)");
  if (s.tool_thermal != "sink" && s.conduction == "off")
    throw InvalidArgument("tool_thermal", "'" + s.tool_thermal +
                                              "' is the tool's boundary for conducted heat: it "
                                              "contradicts conduction 'off' (give 'auto' or 'on')");
  if (s.conduction == "off" && s.solver.heat_conduction)
    throw InvalidArgument("conduction", "'off' contradicts solver.heat_conduction = true");
  validate(tool_geometry(s));
  validate(s.solver);
  // A scene beyond a few million particles is a typo, not a run.
  const double dx_m = s.feed_um * 1e-6 / s.particles_per_feed;
  const double len_m = s.cut_length_mm > 0 ? s.cut_length_mm * 1e-3 : 13 * s.feed_um * 1e-6;
  if (len_m * 4 * s.feed_um * 1e-6 / (dx_m * dx_m) > 5e6)
    throw InvalidArgument("particles_per_feed", "scene would exceed 5 million particles; lower the resolution "
                                                "or the cut length");
  // A cut that cannot finish in its step budget is refused now, not after hours of silence. The
  // message names the fields that set the count (a tiny speed had read as a budget too small).
  if (const double need = minimum_steps(s); !(need <= double(s.max_steps))) {  // NaN too
    char msg[600];
    std::snprintf(
        msg, sizeof msg,
        "the cut needs at least %.3g steps at speed_m_per_s %.3g (%.3g mm of tool travel at %.3g m/s "
        "simulated with velocity_scale %.3g, dt <= %.3g ns), over the max_steps budget of %ld: raise "
        "speed_m_per_s, velocity_scale or mass_scale, shorten the cut (cut_length_mm), or raise "
        "max_steps (an integer up to 1e12)",
        need, s.speed_m_per_s, plan_scene(scene_options(s), tool_profile(s)).tool_travel_m * 1e3,
        s.speed_m_per_s * s.velocity_scale, s.velocity_scale, largest_dt_s(s) * 1e9, s.max_steps);
    throw InvalidArgument("max_steps", msg);
  }
}

double minimum_steps(const OrthogonalSpec& s) {
  const double dt = largest_dt_s(s);
  if (!(dt > 0)) return 0;
  return std::ceil(plan_scene(scene_options(s), tool_profile(s)).tool_travel_m / (s.speed_m_per_s * s.velocity_scale) / dt);
}

double simulated_conductivity_w_per_m_k(const OrthogonalSpec& s) {
  const double k = resolve_material(s).conductivity_w_per_m_k;
  return s.velocity_scale_thermal == "consistent" ? k * s.velocity_scale : k;
}

double simulated_av_heating_fraction(const OrthogonalSpec& s) {
  const double speed = s.velocity_scale_thermal == "consistent" ? 1.0 / s.velocity_scale : 1.0;
  return speed / std::sqrt(s.mass_scale);
}

double real_peclet_number(const OrthogonalSpec& s) {
  const Material m = resolve_material(s);
  if (!(m.conductivity_w_per_m_k > 0)) return std::numeric_limits<double>::infinity();
  return s.speed_m_per_s * s.feed_um * 1e-6 * m.density_kg_m3 * m.cp_j_per_kg_k / m.conductivity_w_per_m_k;
}

double simulated_peclet_number(const OrthogonalSpec& s) {
  const Material m = resolve_material(s);
  const double k = simulated_conductivity_w_per_m_k(s);
  if (!(k > 0)) return std::numeric_limits<double>::infinity();
  const double rho_cp = m.density_kg_m3 * m.cp_j_per_kg_k;  // mass scaling keeps rho c_p (simulated_material)
  return s.speed_m_per_s * s.velocity_scale * s.feed_um * 1e-6 * rho_cp / k;
}

bool conduction_enabled(const OrthogonalSpec& s) {
  if (s.conduction == "on" || s.solver.heat_conduction) return true;
  if (s.conduction == "off") return false;
  return real_peclet_number(s) < kConductionPecletThreshold;
}

Material resolve_material(const OrthogonalSpec& s) {
  Material m = s.custom_material ? *s.custom_material : find_material(s.material_name);
  if (s.eos == "linear") m.eos = EosKind::kLinear;
  if (s.eos == "mie_gruneisen") m.eos = EosKind::kMieGruneisen;
  return m;
}

ToolGeometry tool_geometry(const OrthogonalSpec& s) {
  return {s.rake_deg, s.clearance_deg, s.edge_radius_um * 1e-6, s.wear_land_um * 1e-6, s.wear_angle_deg};
}

ToolProfile tool_profile(const OrthogonalSpec& s) {
  return ToolProfile(tool_geometry(s), std::max(1e-3, 40 * s.feed_um * 1e-6));
}

Material simulated_material(const OrthogonalSpec& s) {
  Material m = resolve_material(s);
  // Mass scaling: heavier particles, a larger stable dt (sqrt(M)). The specific heat falls by as
  // much, so rho c_p, the heat of a unit of plastic work and the diffusivity are the real ones:
  // with the material's own c_p a x16 run heated 16 times too little, and read Fc +53-82 % high
  // (AA7075-T6, ppf 9; core/study/README.md, "Session 24").
  m.density_kg_m3 *= s.mass_scale;
  m.cp_j_per_kg_k /= s.mass_scale;
  m.conductivity_w_per_m_k = simulated_conductivity_w_per_m_k(s);  // thermally consistent velocity scaling
  return m;
}

SolverOptions simulated_solver_options(const OrthogonalSpec& s) {
  SolverOptions o = s.solver;
  if (s.threads > 0) o.threads = s.threads;
  o.heat_conduction = conduction_enabled(s);
  o.av_heating_fraction = simulated_av_heating_fraction(s);
  // The tool's own k and rho c_p relative to the real material's: velocity and mass scaling change
  // both bodies alike (simulated_material), so the ratios are the real ones.
  const Material m = resolve_material(s);
  if (!(m.conductivity_w_per_m_k > 0)) return o;  // nothing conducts: the tool's ratios are moot
  if (const auto tool = warming_tool(s)) {
    o.tool_conductivity_ratio = tool->conductivity_w_per_m_k / m.conductivity_w_per_m_k;
    o.tool_heat_capacity_ratio =
        tool->density_kg_m3 * tool->cp_j_per_kg_k / (m.density_kg_m3 * m.cp_j_per_kg_k);
  } else if (s.tool_thermal == "insulated") {
    o.tool_conductivity_ratio = 0;
  }
  return o;
}

OrthogonalSpec seed_table3_spec() {
  OrthogonalSpec s;
  s.material_name = "AA7075-T6";
  s.rake_deg = 0;
  s.clearance_deg = 7;
  s.edge_radius_um = 20;
  s.speed_m_per_s = 10;
  s.feed_um = 50;
  return s;
}

std::optional<ToolThermalProperties> warming_tool(const OrthogonalSpec& s) {
  if (s.tool_thermal == "carbide")
    return ToolThermalProperties{kCarbideConductivityWPerMK, kCarbideDensityKgM3, kCarbideCpJPerKgK};
  if (s.tool_thermal == "custom")
    return ToolThermalProperties{s.tool_conductivity_w_per_m_k, s.tool_density_kg_m3, s.tool_cp_j_per_kg_k};
  return std::nullopt;
}

int tool_thermal_layers(const OrthogonalSpec& s) {
  constexpr int kKernelLayers = 3;
  if (!warming_tool(s) || !conduction_enabled(s)) return kKernelLayers;
  const Material m = simulated_material(s);
  const SolverOptions o = simulated_solver_options(s);
  const double alpha_m2_per_s = m.conductivity_w_per_m_k * o.tool_conductivity_ratio /
                                (m.density_kg_m3 * m.cp_j_per_kg_k * o.tool_heat_capacity_ratio);
  const SceneLayout layout = plan_scene(workpiece_scene_options(s), tool_profile(s));
  const double t_cut_s = layout.tool_travel_m / (s.speed_m_per_s * s.velocity_scale);
  const double layers = std::ceil(2 * std::sqrt(alpha_m2_per_s * t_cut_s) / layout.dx_m);
  if (!(layers >= kKernelLayers)) return kKernelLayers;  // NaN too: a spec not yet validated
  return int(std::min(layers, double(kMaxToolThermalLayers)));
}

SceneOptions scene_options(const OrthogonalSpec& s) {
  SceneOptions o = workpiece_scene_options(s);
  o.tool_layers = tool_thermal_layers(s);
  return o;
}

std::shared_ptr<PenaltyContact> analytic_contact(const OrthogonalSpec& spec, const ToolProfile& tool,
                                                 const SceneLayout& layout, double tool_speed_m_per_s,
                                                 double youngs_pa) {
  PenaltyOptions po;
  if (spec.contact == "particles") {
    if (!(spec.tool_backstop_dx > 0)) return nullptr;
    po.standoff_fraction = -spec.tool_backstop_dx;
  } else {
    po.friction = spec.friction;
  }
  return std::make_shared<PenaltyContact>(tool, layout, tool_speed_m_per_s, youngs_pa, po);
}

std::shared_ptr<PenetrationStop> penetration_stop(const OrthogonalSpec& spec, const ToolProfile& tool,
                                                  const SceneLayout& layout, double tool_speed_m_per_s) {
  if (spec.contact != "particles" || !(spec.penetration_stop_dx > 0)) return nullptr;
  return std::make_shared<PenetrationStop>(tool, spec.penetration_stop_dx * layout.dx_m,
                                           Eigen::Vector2d(-tool_speed_m_per_s, 0));
}

std::optional<double> wall_friction_in_effect(const OrthogonalSpec& spec) {
  if (spec.sticking_wall || spec.contact != "particles") return std::nullopt;
  if (spec.wall_friction) return spec.wall_friction;
  if (!spec.solver.tool_stress_from_material || spec.solver.second_order_gradient) return std::nullopt;
  return kDefaultWallFriction;
}

std::vector<Eigen::Vector2d> wall_friction_normals(const OrthogonalSpec& spec, const ToolProfile& tool,
                                                   const ParticleSet& ps, const Eigen::Vector2d& origin) {
  std::vector<Eigen::Vector2d> normals;
  if (!wall_friction_in_effect(spec)) return normals;
  const bool all = spec.wall_friction_faces != "flank";
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (ps.kind[i] != static_cast<std::uint8_t>(ParticleKind::kTool)) continue;
    const auto id = std::size_t(ps.id[i]);
    if (normals.size() <= id) normals.resize(id + 1, Eigen::Vector2d::Zero());
    const ToolDistance d = tool.query(Eigen::Vector2d(ps.x_m[i] - origin.x(), ps.y_m[i] - origin.y()));
    const ToolFace face = tool.face_of_normal(d.normal);
    if (all || face == ToolFace::kWearLand || face == ToolFace::kClearanceFace) normals[id] = d.normal;
  }
  return normals;
}

std::vector<double> wall_friction_coefficients(const OrthogonalSpec& spec, const ToolProfile& tool,
                                               const ParticleSet& ps, const Eigen::Vector2d& origin) {
  std::vector<double> mu_of_id;
  const auto mu = wall_friction_in_effect(spec);
  const bool release_everywhere = spec.wall_friction_faces == "release";
  if (!mu || (spec.wall_friction_faces != "no_adhesion" && !release_everywhere)) return mu_of_id;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (ps.kind[i] != static_cast<std::uint8_t>(ParticleKind::kTool)) continue;
    const auto id = std::size_t(ps.id[i]);
    if (mu_of_id.size() <= id) mu_of_id.resize(id + 1, *mu);
    const ToolFace face = tool.face_of(Eigen::Vector2d(ps.x_m[i] - origin.x(), ps.y_m[i] - origin.y()));
    const bool flank = face == ToolFace::kWearLand || face == ToolFace::kClearanceFace;
    mu_of_id[id] = flank && !release_everywhere ? *mu : kStickWherePressedWallFriction;
  }
  return mu_of_id;
}

std::string canonical_json(const OrthogonalSpec& s) {
  nlohmann::json j;
  j["material_name"] = s.material_name;
  // The resolved law, so a changed library entry changes the key.
  try {
    j["material"] = material_json(resolve_material(s));
  } catch (const NotFound&) {
    j["material"] = nullptr;
  }
  j["feed_um"] = s.feed_um;
  j["rake_deg"] = s.rake_deg;
  j["clearance_deg"] = s.clearance_deg;
  j["edge_radius_um"] = s.edge_radius_um;
  j["wear_land_um"] = s.wear_land_um;
  j["wear_angle_deg"] = s.wear_angle_deg;
  j["speed_m_per_s"] = s.speed_m_per_s;
  j["velocity_scale"] = s.velocity_scale;
  j["mass_scale"] = s.mass_scale;
  // Only for a scaled mass: its runs heat as the real material since session 24, so they do not
  // share a key with the runs cached before, and an unscaled spec keeps its key.
  if (s.mass_scale != 1) j["mass_scale_thermal"] = "rho_cp_kept";
  j["particles_per_feed"] = s.particles_per_feed;
  j["cut_length_mm"] = s.cut_length_mm;
  // Only when set: a spec on the automatic workpiece keeps the key (and cached results) it had.
  if (s.workpiece_margin_um > 0) j["workpiece_margin_um"] = s.workpiece_margin_um;
  if (s.workpiece_depth_um > 0) j["workpiece_depth_um"] = s.workpiece_depth_um;
  if (s.tool_backstop_dx > 0) j["tool_backstop_dx"] = s.tool_backstop_dx;
  if (s.penetration_stop_dx > 0) j["penetration_stop_dx"] = s.penetration_stop_dx;
  // The wall in effect: a sticking wall keeps the key it had before the bound became the default,
  // and the default bound shares one with the same mu given explicitly.
  if (const auto mu = wall_friction_in_effect(s)) {
    j["wall_friction"] = *mu;
    j["wall_friction_faces"] = s.wall_friction_faces;
  }
  j["contact"] = s.contact;
  j["friction"] = s.friction;
  j["realisation_seed"] = s.realisation_seed;
  j["solver"] = solver_json(s.solver);
  j["steady_stop_tol"] = s.steady_stop_tol;
  j["active_zone_feeds"] = s.active_zone_feeds;
  j["conduction"] = s.conduction;
  j["velocity_scale_thermal"] = s.velocity_scale_thermal;
  if (s.tool_thermal != "sink") j["tool_thermal"] = s.tool_thermal;  // only when set: the key stays
  if (s.tool_thermal == "custom")
    j["tool"] = {{"conductivity_w_per_m_k", s.tool_conductivity_w_per_m_k},
                 {"density_kg_m3", s.tool_density_kg_m3},
                 {"cp_j_per_kg_k", s.tool_cp_j_per_kg_k}};
  j["solver_version"] = kSolverVersion;
  j["sphcut_version"] = kVersion;
  return j.dump();  // nlohmann::json objects keep keys sorted
}

}  // namespace sphcut::sph
