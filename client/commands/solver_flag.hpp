#pragma once
// The `--solver key=value,...` flag of `sphcut orthogonal run`, shared by every command that
// describes an SPH run (jobs submit, characterize, orthogonal run --server): one parser, one
// key list, so a remote run reads the flag exactly as the in-process one does.
#include <functional>
#include <set>
#include <string>

#include "core/sph/cutting/orthogonal_spec.hpp"

namespace CLI {
class App;
}

namespace sphcut::cli {

/// `spec` with the keys of `solver_text` applied ("" leaves it unchanged). Throws
/// InvalidArgument naming --solver for an unknown key or a value that is not a number.
/// Defined in orthogonal.cpp, next to its key list.
sph::OrthogonalSpec apply_solver_flag(sph::OrthogonalSpec spec, const std::string& solver_text);

/// The keys `solver_text` gives (InvalidArgument naming --solver as apply_solver_flag for an
/// unknown one), so a command can tell a key from the flag that sets the same option.
std::set<std::string> solver_flag_keys(const std::string& solver_text);

/// `message` with the spec fields that every command describing a run has as flags of the same
/// name (speed_m_per_s, velocity_scale, mass_scale, cut_length_mm, max_steps) written as those
/// flags: the step-budget check names several of them. Defined in orthogonal.cpp.
std::string run_fields_to_flags(const std::string& message);

/// The --solver help text: its keys and what they do (the one list every command shows).
std::string solver_flag_help();

/// Adds `flag`, read as a number (so 2e3 can be typed) and refused by name unless an integer in
/// [lo, hi]; `set` receives it. Defined in orthogonal.cpp.
void add_whole_number_flag(CLI::App* cmd, const std::string& flag, double lo, double hi, const std::string& help,
                           std::function<void(long)> set);

/// Adds --max-steps (OrthogonalSpec::max_steps) to `cmd`: read as a number, so 2e7 can be typed,
/// and refused by name unless an integer in [1, 1e12]; `set` receives it. Defined in orthogonal.cpp.
void add_max_steps_flag(CLI::App* cmd, std::function<void(long)> set);

/// --wall-friction's help, the same on every command that has it.
inline constexpr const char* kWallFrictionHelp =
    "particle contact: the tool wall's friction, MU in [0, 2] (a Coulomb bound |tau| <= MU p on "
    "--wall-friction-faces; the wall lets go where it would pull) or 'sticking' (no bound: the material's "
    "shear stress on every face, whose flank drag goes as the spacing) (default: 0.5 on the flank)";

/// --wall-friction-faces' help, the same on every command that has it.
inline constexpr const char* kWallFrictionFacesHelp =
    "where --wall-friction acts: flank (wear land + clearance face; default) | all | no_adhesion (the flank, "
    "and the rake face and edge stick where pressed but let go where they would pull: mu 20) | release "
    "(every face so, the flank too)";

/// --tool-thermal's help, the same on every command that has it.
inline constexpr const char* kToolThermalHelp =
    "the tool's thermal boundary with conduction on (particle contact): sink (the tool keeps the reference "
    "temperature; default) | carbide (it warms, with WC-Co's conductivity and heat capacity) | insulated "
    "(no heat crosses the tool surface) | custom (it warms, with --tool-conductivity-w-per-m-k, "
    "--tool-density-kg-m3 and --tool-cp-j-per-kg-k)";

/// Adds --tool-conductivity-w-per-m-k, --tool-density-kg-m3 and --tool-cp-j-per-kg-k (the
/// "custom" tool's properties) writing to the given fields. Defined in tool_contact_flags.cpp.
void add_tool_property_flags(CLI::App* cmd, double& conductivity_w_per_m_k, double& density_kg_m3,
                             double& cp_j_per_kg_k);

/// --wall-friction's word: "sticking" (sets `sticking`, clears `mu`) or a decimal MU (its range is the
/// core's check). Anything else is refused naming --wall-friction. Defined in tool_contact_flags.cpp.
void apply_wall_friction_word(const std::string& word, std::optional<double>& mu, bool& sticking);

/// Adds --wall-friction MU|sticking (spec.wall_friction, spec.sticking_wall; unset: 0.5 on the flank) and
/// --wall-friction-faces to a command that runs in process (orthogonal run, the studies).
/// Defined in tool_contact_flags.cpp.
void add_wall_friction_flags(CLI::App* cmd, sph::OrthogonalSpec& spec);

/// Adds --eos (spec.eos) and --penetration-stop-dx (spec.penetration_stop_dx) to the same commands.
/// Defined in tool_contact_flags.cpp.
void add_eos_and_penetration_flags(CLI::App* cmd, sph::OrthogonalSpec& spec);

}  // namespace sphcut::cli
