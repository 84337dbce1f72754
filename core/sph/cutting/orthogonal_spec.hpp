#pragma once
// What defines one orthogonal cutting run: material, tool geometry, cutting conditions, scene
// resolution, contact model and solver options. Plain data; validate() checks every field and
// canonical_json() gives the stable text the coefficient cache hashes.
#include <optional>
#include <string>

#include "core/sph/cutting/tool_profile.hpp"
#include "core/sph/material.hpp"
#include "core/sph/solver_options.hpp"

namespace sphcut::sph {

struct OrthogonalSpec {
  std::string material_name;               ///< library name (material_library()), or empty with custom_material
  std::optional<Material> custom_material; ///< a user law; exactly one of name / custom
  double feed_um = 0;                      ///< uncut chip thickness h, [1, 5000]
  double rake_deg = 0;                     ///< rake angle, (-45, 45)
  double clearance_deg = 7;                ///< clearance angle, (0, 45)
  double edge_radius_um = 0;               ///< cutting-edge radius, [0, 1000]
  double wear_land_um = 0;                 ///< flank wear land VB, [0, 2000] (0 = new tool)
  double wear_angle_deg = 0;               ///< wear-land angle to the cutting direction, [-10, clearance)
  double speed_m_per_s = 0;                ///< physical cutting speed, (0, 1000]
  double velocity_scale = 1;               ///< simulated speed = speed x this (seed: 10), [1, 100]
  double mass_scale = 1;                   ///< density x this, larger dt (reported), [1, 1e4]
  double particles_per_feed = 6;           ///< resolution: dx = feed / this, [2, 40]
  double cut_length_mm = 0;                ///< tool travel, [0, 50]; 0 = auto (10 feeds, >= 40 dx)
  std::string contact = "particles";       ///< "particles" (kTool particles, the seed's) | "penalty"
  double friction = 0;                     ///< Coulomb mu for "penalty", [0, 2]
  int threads = 0;                         ///< OpenMP threads, [0, 256]; 0 = default
  SolverOptions solver;                    ///< numerical options
  // Scene economy ("skip what a scene doesn't need"); each is reported in the run's settings.
  double steady_stop_tol = 0;              ///< stop once Fc and Ft are steady to this relative tolerance,
                                           ///< [0, 0.5]; 0 = always run the full cut length
  double active_zone_feeds = 0;            ///< update only particles within this many feeds of the tool
                                           ///< (ahead, behind, below; the chip always), [0, 100]; 0 = all.
                                           ///< Off by default: at 5 feeds (1.5x) Fc, Ft stay within 2-3 %
                                           ///< but hc moves ~10 % (core/study/README.md)
  std::string conduction = "auto";         ///< "auto" (on when the simulated Péclet number is below
                                           ///< kConductionPecletThreshold, or solver.heat_conduction) | "on" | "off"
};

/// Conduction is computed in "auto" mode when v_sim h rho_sim cp / k is below this: at higher
/// Péclet numbers heat is carried out of the shear zone by the material faster than it diffuses.
inline constexpr double kConductionPecletThreshold = 100;

/// Thermal Péclet number of the simulated cut, v_sim h / alpha with the simulated (velocity- and
/// mass-scaled) speed and density: what decides whether conduction changes the run's answer.
double simulated_peclet_number(const OrthogonalSpec& spec);

/// Whether the run computes heat conduction (resolves "auto" by the Péclet number).
bool conduction_enabled(const OrthogonalSpec& spec);

/// Throws InvalidArgument naming the field with CLI-like names ("feed_um", "contact", ...).
void validate(const OrthogonalSpec& spec);

/// The material the spec means (the custom one, or the library entry; NotFound otherwise).
Material resolve_material(const OrthogonalSpec& spec);

/// Tool geometry of the spec in SI units.
ToolGeometry tool_geometry(const OrthogonalSpec& spec);

/// Stable JSON of every field that determines the answer (sorted keys, resolved material law,
/// all solver options, solver version): the cache-key input. `threads` is left out (it does not
/// change the physics).
std::string canonical_json(const OrthogonalSpec& spec);

}  // namespace sphcut::sph
