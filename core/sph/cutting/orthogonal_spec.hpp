#pragma once
// What defines one orthogonal cutting run: material, tool geometry, cutting conditions, scene
// resolution, contact model and solver options. Plain data; validate() checks every field and
// canonical_json() gives the stable text the coefficient cache hashes.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/sph/cutting/tool_profile.hpp"
#include "core/sph/cutting/workpiece_scene.hpp"
#include "core/sph/material.hpp"
#include "core/sph/particles.hpp"
#include "core/sph/solver_options.hpp"

namespace sphcut::sph {

/// Default OrthogonalSpec::max_steps: about 20x the longest run measured (Ti6Al4V at a real 1 m/s,
/// 8.2e5 steps), some hours of a few thousand particles on one core.
inline constexpr long kDefaultMaxSteps = 20'000'000;

struct OrthogonalSpec {
  std::string material_name;               ///< library name (material_library()), or empty with custom_material
  std::optional<Material> custom_material; ///< a user law; exactly one of name / custom
  std::string eos;                         ///< "" = the material's own (the library's: linear) | "linear" |
                                           ///< "mie_gruneisen" (the library entry's Hugoniot s and gamma0;
                                           ///< refused for a custom law, which carries none)
  double feed_um = 0;                      ///< uncut chip thickness h, [1, 5000]
  double rake_deg = 0;                     ///< rake angle, (-45, 45)
  double clearance_deg = 7;                ///< clearance angle, (0, 45)
  double edge_radius_um = 0;               ///< cutting-edge radius, [0, 1000]
  double wear_land_um = 0;                 ///< flank wear land VB, [0, 2000] (0 = new tool)
  double wear_angle_deg = 0;               ///< wear-land angle to the cutting direction, [-10, clearance)
  double speed_m_per_s = 0;                ///< physical cutting speed, (0, 1000]
  double velocity_scale = 1;               ///< simulated speed = speed x this (seed: 10), [1, 100]
  double mass_scale = 1;                   ///< density x this, c_p / this (rho c_p kept), dt x sqrt, [1, 1e4]
  double particles_per_feed = 6;           ///< resolution: dx = feed / this, [2, 40]
  double cut_length_mm = 0;                ///< tool travel, [0, 50]; 0 = auto (10 feeds, >= 40 dx)
  double workpiece_margin_um = 0;          ///< material left ahead of the tool at the end of the cut,
                                           ///< [0, 50000]; 0 = auto (max(3 feeds, 15 dx))
  double workpiece_depth_um = 0;           ///< material under the machined surface above the fixed base,
                                           ///< [0, 50000]; 0 = auto (max(2 feeds, 3 edge radii, 10 dx))
  std::string contact = "particles";       ///< "particles" (kTool particles, the seed's) | "penalty"
  double friction = 0;                     ///< Coulomb mu for "penalty", [0, 2]
  double tool_backstop_dx = 0;             ///< "particles" only: a penalty spring (the "penalty" contact's)
                                           ///< pushes out workpiece particles deeper than this many dx inside
                                           ///< the analytic tool surface, [0, 1]; 0 = off. Particles do slip
                                           ///< into the tool's particle wall at the edge (0.7-1.06 dx at x1)
  double penetration_stop_dx = 0;          ///< "particles" only: a workpiece particle deeper than this many dx
                                           ///< inside the analytic tool surface cannot move further in (its
                                           ///< inward velocity relative to the tool is removed, an inelastic
                                           ///< impact booked in the ledger; penetration_stop.hpp), [0, 1]; 0 = off
  /// "particles" only: a Coulomb bound mu on the tool particles' wall traction (|tau| <= mu p, and
  /// the wall lets go where it would pull; tool_wall_friction.hpp), [0, 2]; unset = the default,
  /// kDefaultWallFriction on the flank (wall_friction_in_effect). Needs solver.tool_stress_from_material.
  std::optional<double> wall_friction;
  /// "particles" only: the wall sticks on every face, unbounded (the default of sessions 12-22: its
  /// flank drags a particle layer whose force goes as dx; core/sph/cutting/README.md, session 23).
  bool sticking_wall = false;
  /// Where the bound acts: "flank" (wear land + clearance face) | "all" | "no_adhesion" (the flank
  /// as "flank"; the rake face and edge stick where pressed but let go where they would pull, with
  /// kStickWherePressedWallFriction: the default wall holds the chip there in tension, so its
  /// contact grows with the cut; session 26) | "release" (every face so, the flank too).
  std::string wall_friction_faces = "flank";
  int threads = 0;                         ///< OpenMP threads, [0, 256]; 0 = default
  /// Step budget, [1, 1e12]: validate() refuses a cut whose minimum_steps() exceed it (a slow speed
  /// or a long cut at fine spacing can need days of steps), and the run stops with an error past it
  /// (the time step can shrink below the estimate), its last state saved for --restart. A budget,
  /// not physics: not in canonical_json (as threads), so a restart may raise it.
  long max_steps = kDefaultMaxSteps;
  int realisation_seed = 0;                ///< ensemble member: seeded ~1e-6 dx jitter of the initial
                                           ///< lattice (realisation.hpp), [0, 2^31 - 1]; 0 = unperturbed
  SolverOptions solver;                    ///< numerical options
  // Scene economy ("skip what a scene doesn't need"); each is reported in the run's settings.
  double steady_stop_tol = 0;              ///< stop once Fc and Ft are steady to this relative tolerance,
                                           ///< [0, 0.5]; 0 = always run the full cut length
  double active_zone_feeds = 0;            ///< update only particles within this many feeds of the tool
                                           ///< (ahead, behind, below; the chip always), [0, 100]; 0 = all.
                                           ///< Off by default: at 5 feeds (1.5x) Fc, Ft stay within 2-3 %
                                           ///< but hc moves ~10 % (core/study/README.md)
  std::string conduction = "auto";         ///< "auto" (on when the real Péclet number is below
                                           ///< kConductionPecletThreshold, or solver.heat_conduction) | "on" | "off"
  /// What velocity scaling does to heat. "consistent": the conductivity is multiplied by
  /// velocity_scale, so the K-times faster (K-times shorter) run diffuses heat as far per unit of
  /// cut as the real one (same Péclet number, same temperature field), and only 1/K of the
  /// artificial viscosity's dissipation heats the material (its heat per unit of cut grows with the
  /// simulated speed; the plastic work's does not). "none": the material's own conductivity and the
  /// full AV heat, so a scaled run is a K-times more adiabatic, AV-hotter experiment. "consistent" shrinks
  /// the explicit conduction step limit (0.1 h^2 / alpha) by K: binding only for very conductive
  /// metals at large K (copper x100 at 8 um spacing is about the acoustic step).
  std::string velocity_scale_thermal = "consistent";
  /// The tool's thermal boundary when conduction is on (particle contact). "sink": the tool
  /// particles keep the reference temperature, an infinite heat sink (the default up to session
  /// 27). "carbide": they warm by the heat conducted into them, with WC-Co's conductivity and heat
  /// capacity (kCarbide*), in as many layers as the heat reaches over the cut (tool_thermal_layers).
  /// "insulated": no heat crosses the tool surface. "custom": as "carbide", with the tool's own
  /// properties below (all three required, refused with any other mode).
  std::string tool_thermal = "sink";
  double tool_conductivity_w_per_m_k = 0;  ///< "custom": (0, 1e4]
  double tool_density_kg_m3 = 0;           ///< "custom": (0, 1e5]
  double tool_cp_j_per_kg_k = 0;           ///< "custom": (0, 1e5]
};

/// The thermal properties of a tool that warms: WC-Co for "carbide", the spec's for "custom".
struct ToolThermalProperties {
  double conductivity_w_per_m_k, density_kg_m3, cp_j_per_kg_k;
};
/// The spec's warming tool, or none ("sink", "insulated").
std::optional<ToolThermalProperties> warming_tool(const OrthogonalSpec& spec);

/// The seed's Table 3 cut: AA7075-T6, rake 0, clearance 7 deg, edge radius 20 um, 10 m/s, at 50 um.
OrthogonalSpec seed_table3_spec();

/// WC-6Co cemented carbide, the usual tool for aluminium (handbook values: k 80-110 W/m K,
/// rho 14.8-15.0 g/cm3, c_p 200-240 J/kg K): "carbide" of OrthogonalSpec::tool_thermal.
inline constexpr double kCarbideConductivityWPerMK = 85;
inline constexpr double kCarbideDensityKgM3 = 14900;
inline constexpr double kCarbideCpJPerKgK = 220;

/// Layers of tool particles the run builds: 3 (the kernel's reach), or, for a tool that warms
/// (warming_tool, with conduction), enough to hold twice the distance its heat diffuses over the cut,
/// 2 sqrt(alpha_tool t_cut), up to kMaxToolThermalLayers.
int tool_thermal_layers(const OrthogonalSpec& spec);
inline constexpr int kMaxToolThermalLayers = 40;

/// The flank's Coulomb coefficient when none is given. On the flank the sticking wall carries a
/// one-spacing layer of material along with the tool, whose drag is a first-order resolution error
/// (core/sph/cutting/README.md, sessions 14-17); bounded, the forces at 9 particles per feed are
/// the sticking wall's dx -> 0 limit (session 23). 0.5: carbide on aluminium and titanium, 0.3-0.6.
inline constexpr double kDefaultWallFriction = 0.5;

/// The Coulomb coefficient of the faces that stick where pressed ("no_adhesion"'s rake face and
/// edge, every face of "release"). Finite so that the traction goes to zero with the pressure: an
/// infinite one jumps from full stick to full release as the pressure changes sign, and such
/// particles chatter (AA7075 50 um at ppf 9: ledger 7.0 % open, 898 K; a coefficient of 1000:
/// 7.6 %; 100 and 20: 1.0 %, the forces within the runs' scatter; core/sph/cutting/README.md,
/// session 27). At 20 a pressed particle slips only where its pressure is under a twentieth of
/// its shear (~20 MPa against the contact's 330-470 MPa).
inline constexpr double kStickWherePressedWallFriction = 20;

/// The wall's Coulomb coefficient the run uses: wall_friction when given; else, for the particle
/// contact whose wall borrows the material's stress as pair terms, kDefaultWallFriction; none for
/// the sticking wall, the penalty contact, a wall without borrowed stress and the second-order
/// gradient (whose forces are not pair terms).
std::optional<double> wall_friction_in_effect(const OrthogonalSpec& spec);

/// Conduction is computed in "auto" mode when the real v h rho cp / k is below this: at higher
/// Péclet numbers heat is carried out of the shear zone by the material faster than it diffuses.
inline constexpr double kConductionPecletThreshold = 100;

/// Conductivity the solver uses (W/m K): the material's, times velocity_scale when
/// velocity_scale_thermal is "consistent".
double simulated_conductivity_w_per_m_k(const OrthogonalSpec& spec);

/// Share of the artificial-viscosity dissipation that heats the material: 1 / velocity_scale when
/// velocity_scale_thermal is "consistent" (else 1), times 1 / sqrt(mass_scale). The AV's heat per
/// unit volume of cut material grows with the simulated speed and with rho_sim c0_sim = sqrt(M) rho
/// c0 (its stress goes as rho c0 h |grad v|), the plastic work's does not: at x10 the full AV heat
/// melts the tool-contact layer (core/sph/cutting/README.md, session 13), and at mass_scale 16 it
/// made the hottest particle 3.5 times as hot (core/study/README.md, session 24).
double simulated_av_heating_fraction(const OrthogonalSpec& spec);

/// Thermal Péclet number of the real cut, v h rho cp / k (unscaled speed, density, conductivity):
/// whether the real process conducts heat out of the shear zone while it cuts.
double real_peclet_number(const OrthogonalSpec& spec);

/// Thermal Péclet number of the simulated cut, v_sim h rho_sim cp_sim / k_sim: equals the real one
/// under "consistent" velocity scaling, whatever the mass scaling (which keeps rho c_p).
double simulated_peclet_number(const OrthogonalSpec& spec);

/// Whether the run computes heat conduction ("auto" resolved by the real Péclet number: a real
/// cut that conducts needs conduction modelled, whatever the scaling).
bool conduction_enabled(const OrthogonalSpec& spec);

/// Fewest steps the cut can take: the tool travel over the simulated speed, at the largest time
/// step the solver allows (CFL on the wave speed at rest, the conduction limit when conduction is
/// on, max_dt). Particle speeds and accelerations only shrink the step, so a run takes at least
/// this many (measured: 1.004x at 10 m/s, 1.02x at 100 m/s). 0 when the material does not resolve.
double minimum_steps(const OrthogonalSpec& spec);

/// Throws InvalidArgument naming the field with CLI-like names ("feed_um", "contact", ...).
void validate(const OrthogonalSpec& spec);

/// The material the spec means (the custom one, or the library entry; NotFound otherwise).
Material resolve_material(const OrthogonalSpec& spec);

/// Tool geometry of the spec in SI units.
ToolGeometry tool_geometry(const OrthogonalSpec& spec);

/// The tool of the spec, its profile built out to max(1 mm, 40 feeds).
ToolProfile tool_profile(const OrthogonalSpec& spec);

/// The material law the solver runs with: the resolved law, its density times mass_scale, its
/// specific heat divided by it (so rho c_p is the real one), and its conductivity the simulated one
/// (simulated_conductivity_w_per_m_k).
Material simulated_material(const OrthogonalSpec& spec);

/// The solver options the run uses: spec.solver with the spec's threads (when set), the conduction
/// switch (conduction_enabled) and the AV heat share (simulated_av_heating_fraction).
SolverOptions simulated_solver_options(const OrthogonalSpec& spec);

/// Workpiece sizing of the spec in SI units (zeros stay "auto" for plan_scene): the one scene of a
/// run and of a stability case.
SceneOptions scene_options(const OrthogonalSpec& spec);

class PenetrationStop;  // penetration_stop.hpp

/// The kinematic floor of `penetration_stop_dx` for tool particles, or null (off, or the penalty contact).
std::shared_ptr<PenetrationStop> penetration_stop(const OrthogonalSpec& spec, const ToolProfile& tool,
                                                  const SceneLayout& layout, double tool_speed_m_per_s);

class PenaltyContact;  // penalty_contact.hpp

/// The analytic contact the spec asks for, or null: the penalty contact of `contact = "penalty"`, or
/// with tool particles the backstop of `tool_backstop_dx` (standoff -tool_backstop_dx). One place
/// for `orthogonal run` and the stability cases.
std::shared_ptr<PenaltyContact> analytic_contact(const OrthogonalSpec& spec, const ToolProfile& tool,
                                                 const SceneLayout& layout, double tool_speed_m_per_s,
                                                 double youngs_pa);

/// The outward normal of each tool particle by id where the spec's wall friction acts (zero
/// elsewhere): the normal of its nearest surface point on the faces `wall_friction_faces` names.
/// Empty without wall friction. tool_origin_m: where the tool frame's origin sits in the scene.
std::vector<Eigen::Vector2d> wall_friction_normals(const OrthogonalSpec& spec, const ToolProfile& tool,
                                                   const ParticleSet& particles, const Eigen::Vector2d& tool_origin_m);

/// Per tool particle by id, the Coulomb coefficient where it differs from the spec's one face to
/// another ("no_adhesion": mu on the flank, +infinity, no Coulomb limit, on the rake face and edge);
/// empty otherwise (one coefficient for every bounded particle).
std::vector<double> wall_friction_coefficients(const OrthogonalSpec& spec, const ToolProfile& tool,
                                               const ParticleSet& particles,
                                               const Eigen::Vector2d& tool_origin_m);

/// Stable JSON of every field that determines the answer (sorted keys, resolved material law,
/// all solver options, solver version): the cache-key input. `threads` is left out (it does not
/// change the physics).
std::string canonical_json(const OrthogonalSpec& spec);

}  // namespace sphcut::sph
