// Compiled into the sphcut executable (not client/remote): --solver is read by the parser of
// `sphcut orthogonal run` (solver_flag.hpp), which lives with that command.
#ifdef SPHCUT_HAVE_REMOTE
#include "client/commands/cut_flags.hpp"

#include "client/commands/solver_flag.hpp"
#include "client/flag_name.hpp"
#include "server/cutting_convert.hpp"

namespace sphcut::cli {
namespace {

void fill_edge(const CutFlags& f, v1::CuttingEdge* e) {
  e->set_rake_deg(f.rake_deg);
  // The API reads a clearance of 0 as its default (7 deg); typed, it is out of range, as in-process.
  require_in_open_range("--clearance-deg", f.clearance_deg, 0, 45);
  e->set_clearance_deg(f.clearance_deg);
  e->set_edge_radius_um(f.edge_radius_um);
  e->set_wear_land_um(f.wear_land_um);
  e->set_wear_angle_deg(f.wear_angle_deg);
}

// The API reads a speed of 0 as its default (10 m/s); typed on the command line it is an error.
double typed_speed_m_per_s(const CutFlags& f) {
  require_in_left_open_range("--speed-m-per-s", f.speed_m_per_s, 0, 1000);
  return f.speed_m_per_s;
}

void fill_solver(const CutFlags& f, v1::SolverSettings* s) {
  s->set_particles_per_feed(f.particles_per_feed);
  s->set_cut_length_mm(f.cut_length_mm);
  s->set_workpiece_margin_um(f.workpiece_margin_um);
  s->set_workpiece_depth_um(f.workpiece_depth_um);
  s->set_velocity_scale(f.velocity_scale);
  s->set_mass_scale(f.mass_scale);
  s->set_contact(f.contact);
  s->set_eos(f.eos);
  s->set_friction(f.friction);
  s->set_tool_backstop_dx(f.tool_backstop_dx);
  s->set_penetration_stop_dx(f.penetration_stop_dx);
  if (f.wall_friction) s->set_wall_friction(*f.wall_friction);
  s->set_sticking_wall(f.sticking_wall);
  s->set_wall_friction_faces(f.wall_friction_faces);
  s->set_kernel(f.kernel);
  s->set_velocity_scale_thermal(f.velocity_scale_thermal);
  s->set_conduction(f.conduction);
  s->set_tool_thermal(f.tool_thermal);
  s->set_tool_conductivity_w_per_m_k(f.tool_conductivity_w_per_m_k);
  s->set_tool_density_kg_m3(f.tool_density_kg_m3);
  s->set_tool_cp_j_per_kg_k(f.tool_cp_j_per_kg_k);
  s->set_steady_stop_tol(f.steady_stop_tol);
  s->set_active_zone_feeds(f.active_zone_feeds);
  s->set_threads(f.threads);
  if (f.max_steps) s->set_max_steps(*f.max_steps);  // >= 1 (add_max_steps_flag): the API's 0 is its default
  // --solver keys as the in-process run reads them, sent only where they leave the defaults; they
  // override the flags above as in `orthogonal run` (heat_conduction=0/1 sets conduction off/on).
  if (f.solver.empty()) return;
  // A --solver key may not undo a flag typed for the same option (the key had won, unsaid).
  const auto keys = solver_flag_keys(f.solver);
  const sph::OrthogonalSpec from_keys = apply_solver_flag(sph::OrthogonalSpec{}, f.solver);
  const bool wendland = from_keys.solver.kernel == sph::KernelKind::kWendlandC2;
  if (keys.count("kernel_wendland") && (f.kernel == "cubic" || f.kernel == "wendland") &&
      wendland != (f.kernel == "wendland"))
    throw InvalidArgument("--solver kernel_wendland", "contradicts --kernel " + f.kernel);
  if (keys.count("heat_conduction") && !f.conduction.empty() && from_keys.conduction != f.conduction)
    throw InvalidArgument("--solver heat_conduction", "contradicts --conduction " + f.conduction);
  s->MergeFrom(server::to_proto_solver_settings(from_keys));
}

}  // namespace

void add_cut_flags(CLI::App* cmd, CutFlags& f) {
  cmd->add_option("--material", f.material, "library material (sphcut materials)")->capture_default_str();
  cmd->add_option("--rake-deg", f.rake_deg, "rake angle, deg")->capture_default_str();
  cmd->add_option("--clearance-deg", f.clearance_deg, "clearance angle, deg")->capture_default_str();
  cmd->add_option("--edge-radius-um", f.edge_radius_um, "cutting-edge radius, um")->capture_default_str();
  cmd->add_option("--wear-land-um", f.wear_land_um, "flank wear land VB, um (0 = new tool)");
  cmd->add_option("--wear-angle-deg", f.wear_angle_deg, "angle of the worn flank, deg");
  cmd->add_option("--speed-m-per-s", f.speed_m_per_s, "cutting speed, m/s")->capture_default_str();
  cmd->add_option("--particles-per-feed", f.particles_per_feed, "SPH resolution across the feed (0 = solver default)");
  cmd->add_option("--cut-length-mm", f.cut_length_mm, "tool travel simulated, mm (0 = auto)");
  cmd->add_option("--workpiece-margin-um", f.workpiece_margin_um,
                  "material left ahead of the tool at the end of the cut, um (0 = auto: 3 feeds, >= 15 dx)");
  cmd->add_option("--workpiece-depth-um", f.workpiece_depth_um,
                  "material under the machined surface, um (0 = auto: 2 feeds, >= 3 edge radii, >= 10 dx)");
  cmd->add_option("--velocity-scale", f.velocity_scale, "velocity scaling of the seed (0 = 1)");
  cmd->add_option("--mass-scale", f.mass_scale,
                  "mass scaling M: density x M, specific heat / M (rho c_p and the heat of the plastic work "
                  "kept), AV heat / sqrt(M); dt x sqrt(M), [1, 10000] (0 = 1)");
  cmd->add_option("--contact", f.contact, "particles | penalty");
  cmd->add_option("--eos", f.eos,
                  "equation of state: linear | mie_gruneisen (the library entry's Hugoniot constants); default: "
                  "the material's own (linear)");
  cmd->add_option("--friction", f.friction, "Coulomb friction, penalty contact only");
  cmd->add_option("--tool-backstop-dx", f.tool_backstop_dx,
                  "particle contact: push out particles deeper than this many dx inside the tool (0 = off)");
  cmd->add_option("--penetration-stop-dx", f.penetration_stop_dx,
                  "particle contact: particles deeper than this many dx inside the tool cannot move further in "
                  "(0 = off)");
  cmd->add_option_function<std::string>(
      "--wall-friction",
      [&f](const std::string& word) { apply_wall_friction_word(word, f.wall_friction, f.sticking_wall); },
      kWallFrictionHelp);
  cmd->add_option("--wall-friction-faces", f.wall_friction_faces, kWallFrictionFacesHelp);
  cmd->add_option("--kernel", f.kernel, "cubic | wendland");
  cmd->add_option("--velocity-scale-thermal", f.velocity_scale_thermal,
                  "consistent (conductivity x velocity scale: the real Peclet number; AV heat / velocity scale; "
                  "default) | none");
  cmd->add_option("--conduction", f.conduction, "auto (by the real Peclet number; default) | on | off");
  cmd->add_option("--tool-thermal", f.tool_thermal, kToolThermalHelp);
  add_tool_property_flags(cmd, f.tool_conductivity_w_per_m_k, f.tool_density_kg_m3, f.tool_cp_j_per_kg_k);
  cmd->add_option("--steady-stop-tol", f.steady_stop_tol,
                  "stop once Fc, Ft are steady to this relative tolerance (0 = full cut length)");
  cmd->add_option("--active-zone-feeds", f.active_zone_feeds,
                  "update only particles within this many feeds of the tool (0 = all)");
  cmd->add_option("--threads", f.threads,
                  "OpenMP threads per run, [0, 256] (0 = the service's --threads-per-job, "
                  "which also caps it)");
  add_max_steps_flag(cmd, [&f](long n) { f.max_steps = n; });
  cmd->add_option("--solver", f.solver, "as in `sphcut orthogonal run`: " + solver_flag_help());
}

std::string cut_flag_for_api_field(const std::string& field, bool feeds_list) {
  // The SolverSettings fields that are flags of their own; the rest are --solver keys.
  // clang-format off
  static const char* const kFlagFields[] = {
      "particles_per_feed", "cut_length_mm", "workpiece_margin_um", "workpiece_depth_um", "velocity_scale",
      "mass_scale", "contact", "eos", "friction", "tool_backstop_dx", "penetration_stop_dx", "wall_friction",
      "wall_friction_faces", "kernel", "velocity_scale_thermal", "conduction", "tool_thermal",
      "tool_conductivity_w_per_m_k", "tool_density_kg_m3", "tool_cp_j_per_kg_k", "steady_stop_tol",
      "active_zone_feeds", "threads", "max_steps"};
  // clang-format on
  if (field == "material_name") return "--material";
  if (field == "request_id") return "--request-id";
  if (field == "realisations") return "--realisations";
  if (field.rfind("edge.", 0) == 0) return dashed_flag(field.substr(5));
  if (field.rfind("solver.", 0) == 0) {
    const std::string key = field.substr(7);
    if (key == "sticking_wall") return "--wall-friction";  // its word 'sticking'
    for (const char* f : kFlagFields)
      if (key == f) return dashed_flag(key);
    return "--solver " + key;
  }
  if (feeds_list && (field == "feed_um" || field == "feeds_um")) return "--feeds-um";
  if (field == "feed_um" || field == "feeds_um" || field == "speed_m_per_s") return dashed_flag(field);
  return field;
}

v1::OrthogonalSpec to_orthogonal_spec(const CutFlags& f, double feed_um) {
  v1::OrthogonalSpec spec;
  spec.set_material_name(f.material);
  fill_edge(f, spec.mutable_edge());
  spec.set_feed_um(feed_um);
  spec.set_speed_m_per_s(typed_speed_m_per_s(f));
  fill_solver(f, spec.mutable_solver());
  return spec;
}

v1::CharacterizeSpec to_characterize_spec(const CutFlags& f, const std::vector<double>& feeds_um) {
  v1::CharacterizeSpec spec;
  spec.set_material_name(f.material);
  fill_edge(f, spec.mutable_edge());
  for (double feed : feeds_um) spec.add_feeds_um(feed);
  spec.set_speed_m_per_s(typed_speed_m_per_s(f));
  fill_solver(f, spec.mutable_solver());
  return spec;
}

}  // namespace sphcut::cli
#endif  // SPHCUT_HAVE_REMOTE
