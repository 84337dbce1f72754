// The flags of the tool and its contact that every in-process cutting command shares (orthogonal
// run, the studies, and the service's cut flags): the wall's friction, the EOS and penetration
// floor, and a custom tool's thermal properties. Declared in solver_flag.hpp.
#include <CLI/CLI.hpp>
#include <optional>
#include <string>

#include "client/commands/solver_flag.hpp"
#include "core/common/decimal_number.hpp"
#include "core/common/error.hpp"

namespace sphcut::cli {

void add_eos_and_penetration_flags(CLI::App* cmd, sph::OrthogonalSpec& s) {
  cmd->add_option(
      "--eos", s.eos,
      "equation of state: linear | mie_gruneisen (the library entry's Hugoniot constants); default: "
      "the material's own (linear)");
  cmd->add_option(
         "--penetration-stop-dx", s.penetration_stop_dx,
         "particle contact: a particle deeper than this many dx inside the tool cannot move further in (its "
         "inward velocity is removed, an inelastic impact), [0, 1] (0 = off)")
      ->capture_default_str();
}

void apply_wall_friction_word(const std::string& word, std::optional<double>& mu, bool& sticking) {
  if (word == "sticking") {
    sticking = true, mu.reset();
    return;
  }
  const auto v = parse_decimal(word);
  if (!v)
    throw InvalidArgument("--wall-friction",
                          "must be a Coulomb coefficient in [0, 2] or 'sticking', got '" + word + "'");
  mu = *v, sticking = false;
}

void add_wall_friction_flags(CLI::App* cmd, sph::OrthogonalSpec& s) {
  cmd->add_option_function<std::string>(
      "--wall-friction",
      [&s](const std::string& word) { apply_wall_friction_word(word, s.wall_friction, s.sticking_wall); },
      kWallFrictionHelp);
  cmd->add_option("--wall-friction-faces", s.wall_friction_faces, kWallFrictionFacesHelp)
      ->capture_default_str();
}

void add_tool_property_flags(CLI::App* cmd, double& conductivity_w_per_m_k, double& density_kg_m3,
                             double& cp_j_per_kg_k) {
  cmd->add_option("--tool-conductivity-w-per-m-k", conductivity_w_per_m_k,
                  "--tool-thermal custom: the tool's conductivity, W/m K, (0, 1e4]");
  cmd->add_option("--tool-density-kg-m3", density_kg_m3,
                  "--tool-thermal custom: the tool's density, kg/m3, (0, 1e5]");
  cmd->add_option("--tool-cp-j-per-kg-k", cp_j_per_kg_k,
                  "--tool-thermal custom: the tool's specific heat, J/kg K, (0, 1e5]");
}

}  // namespace sphcut::cli
