#pragma once
// The CLI flags that describe an orthogonal cut (material, edge, speed, resolution, heat, scene
// economy and the SPH numerics of --solver), shared by `jobs submit` and `characterize`, and
// their translation into proto specs. Same flag names and meanings as `sphcut orthogonal run`.
#include <CLI/CLI.hpp>
#include <optional>
#include <string>
#include <vector>

#include "client/commands/solver_flag.hpp"
#include "core/common/error.hpp"
#include "sphcut/v1/jobs.pb.h"

namespace sphcut::cli {

struct CutFlags {
  std::string material = "AA7075-T6";
  double rake_deg = 0, clearance_deg = 7, edge_radius_um = 20, wear_land_um = 0, wear_angle_deg = 0;
  double speed_m_per_s = 10;
  double particles_per_feed = 0, cut_length_mm = 0, velocity_scale = 0, mass_scale = 0;
  double workpiece_margin_um = 0, workpiece_depth_um = 0, tool_backstop_dx = 0, penetration_stop_dx = 0;
  std::string contact, kernel, eos;
  double friction = 0;
  std::optional<double> wall_friction;             // unset = the server's default (0.5 on the flank)
  bool sticking_wall = false;                      // --wall-friction sticking
  std::string wall_friction_faces;                 // "" = flank
  std::string velocity_scale_thermal, conduction;  // "" = the server's default (consistent, auto)
  std::string tool_thermal;                        // "" = the server's default (sink)
  double tool_conductivity_w_per_m_k = 0, tool_density_kg_m3 = 0, tool_cp_j_per_kg_k = 0;  // "custom"
  double steady_stop_tol = 0, active_zone_feeds = 0;
  int threads = 0;                                 // 0 = the service's per-job budget
  std::optional<long> max_steps;                   // unset = the core default (kDefaultMaxSteps)
  std::string solver;                              // --solver key=value,... (orthogonal run's keys)
};

/// Adds --material, --rake-deg, --clearance-deg, --edge-radius-um, --wear-land-um,
/// --wear-angle-deg, --speed-m-per-s, --particles-per-feed, --cut-length-mm,
/// --velocity-scale, --mass-scale, --contact, --eos, --friction, --wall-friction, --wall-friction-faces,
/// --kernel, --velocity-scale-thermal, --conduction, --tool-thermal (and the custom tool's
/// --tool-conductivity-w-per-m-k, --tool-density-kg-m3, --tool-cp-j-per-kg-k), --steady-stop-tol,
/// --active-zone-feeds,
/// --threads, --max-steps, --solver.
void add_cut_flags(CLI::App* cmd, CutFlags& flags);

/// The flag a service's field name stands for among these flags ("solver.max_steps" ->
/// "--max-steps", "edge.rake_deg" -> "--rake-deg", "solver.cfl" -> "--solver cfl",
/// "material_name" -> "--material"); other names unchanged. With `feeds_list` (characterize) a
/// feed's field is the --feeds-um list.
std::string cut_flag_for_api_field(const std::string& field, bool feeds_list = false);

/// Runs `call` (a service request built from these flags) and rethrows its InvalidArgument with
/// the field named as the flag the user typed.
template <class Call>
void with_cut_flag_names(Call&& call, bool feeds_list = false) {
  try {
    call();
  } catch (const InvalidArgument& e) {
    throw InvalidArgument(cut_flag_for_api_field(e.field(), feeds_list), run_fields_to_flags(e.message()));
  }
}

/// The orthogonal run at `feed_um` these flags describe. Throws InvalidArgument("--solver") for
/// an unknown --solver key; ranges are checked by the service.
v1::OrthogonalSpec to_orthogonal_spec(const CutFlags& flags, double feed_um);

/// The characterisation over `feeds_um` these flags describe.
v1::CharacterizeSpec to_characterize_spec(const CutFlags& flags, const std::vector<double>& feeds_um);

}  // namespace sphcut::cli
