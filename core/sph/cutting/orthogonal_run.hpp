#pragma once
// One virtual orthogonal cutting test: build the scene, run the SPH solver with the tool moving
// at the (scaled) cutting speed, and measure forces, chip and energy. The public entry point of
// the cutting scene for the CLI and the server.
#include <atomic>
#include <functional>
#include <string>

#include "core/sph/cutting/orthogonal_spec.hpp"
#include "core/sph/cutting/rake_layer.hpp"
#include "core/sph/cutting/tool_face_forces.hpp"
#include "core/sph/solver_options.hpp"

namespace sphcut::sph {

/// How a run reports and where it writes. All members optional.
struct RunControl {
  std::function<void(double fraction, const std::string& note)> on_progress;  ///< fraction in [0, 1]
  const std::atomic<bool>* cancel = nullptr;  ///< checked every few steps; set -> throws Cancelled
  std::string out_h5_path;                    ///< HDF5 run file (+ .xmf sidecar); empty = none
  std::string png_path;                       ///< PNG of the chip coloured by png_field; empty = none
  // Extensions:
  std::string restart_h5_path;   ///< continue from the last snapshot of this run file (same spec)
  int snapshots = 20;            ///< snapshots written over the run (plus the last), [1, 1000]
  std::string png_field = "von_mises";  ///< "von_mises", "eps_p" or "temperature"
};

/// Cutting force Fc = force on the tool opposing its motion (the tool moves along -x, so +x);
/// thrust Ft = force on the tool normal to the machined surface, away from it (+y). Per mm width.
struct OrthogonalResult {
  double fc_n_per_mm = 0, fc_stderr_n_per_mm = 0;  ///< steady mean and batch-means standard error
  double ft_n_per_mm = 0, ft_stderr_n_per_mm = 0;
  double chip_thickness_um = 0, chip_ratio = 0;    ///< mean hc over the steady window and h / hc (0: no chip)
  std::string chip_type;                           ///< "continuous" | "segmented" | "none"
  double segment_pitch_um = 0;                     ///< segmented chips only
  double steady_window_start_us = 0, steady_window_end_us = 0;  ///< simulated time
  double energy_imbalance = 0;                     ///< solver energy ledger, relative
  EnergyLedger energy;                             ///< the ledger itself at the end of the run (J/m)
  long particles = 0, steps = 0;
  double wall_s = 0, particle_steps_per_s = 0;
  std::string settings_json;                       ///< canonical spec plus derived scene/solver values
  // Extensions:
  bool steady_found = false;                       ///< false: no window passed the drift test
  double chip_peak_um = 0, chip_valley_um = 0;
  /// Chip type evidence, from the final chip: thickness (peak - valley) / peak, whether the
  /// thickness alone oscillates, whether the slices' strain recurs, and the shear-band strain
  /// contrast (slices' plastic strain, 90th / 10th percentile; segmented needs the contrast and
  /// one of the two oscillations).
  double segmentation_degree = 0;
  bool thickness_segmented = false;
  bool bands_periodic = false;
  double shear_band_strain_contrast = 0;
  /// The final chip per arc-length slice from its root: position, thickness, median plastic strain.
  std::vector<double> chip_profile_s_um, chip_profile_thickness_um, chip_profile_eps_p;
  std::size_t chip_particles = 0;
  std::size_t retired_particles = 0;               ///< runaway particles parked (StrayParticleGuard)
  long penetration_stops = 0;                      ///< particle-steps the penetration floor put back on itself
  /// With OrthogonalSpec::wall_friction: the tool particles it bounds; per step on average how
  /// many of them it scaled (slipping: traction cut to mu p, or let go), and how many of those let
  /// go (the wall would have pulled). API: OrthogonalResult.wall_friction.
  std::size_t wall_bounded_particles = 0;
  double wall_slipping_per_step = 0, wall_released_per_step = 0;
  double max_temperature_k = 0;                    ///< hottest workpiece particle at the end of the run
  /// The hottest tool particle at the end (the reference temperature unless OrthogonalSpec::tool_thermal
  /// warms the tool), and the heat the tool holds then over the tool's work on the material (0 unless
  /// it warms): the share of the cut's energy that went into the tool.
  double tool_max_temperature_k = 0, tool_heat_fraction = 0;
  double molten_fraction = 0;                      ///< share of workpiece particles at or above the JC
                                                   ///< melting temperature at the end (zero strength:
                                                   ///< a cut that melts its contact layer is suspect)
  /// Chip ratio h/hc from the chip speed up the rake face (mass conservation, measure_chip_flow),
  /// and the chip thickness across the same band, both averaged over the steady force window.
  double chip_flow_ratio = 0, chip_band_thickness_um = 0;
  std::vector<double> time_us, fc_series_n_per_mm, ft_series_n_per_mm;  ///< force histories
  /// The steady Fc and Ft split by tool face (rake face, cutting edge, wear land when worn,
  /// clearance face), over the same window; they sum to fc/ft_n_per_mm. Empty after a restart
  /// from a file written without the split.
  std::vector<ToolFaceForce> tool_faces;
  /// The material along the rake face by distance from it (the secondary shear zone), averaged
  /// over the states sampled with the chip thickness in the steady window and the final state.
  RakeLayerProfile rake_layer;
  // Scene economy, as applied (also in settings_json "economy"):
  double chip_thickness_final_um = 0;  ///< hc of the last state alone
  /// Linear trend of the chip thickness samples across the steady window (and the last state),
  /// relative to their mean (relative_trend): a chip that keeps thickening while the forces
  /// settle reads > 0.05 (the table warns).
  double chip_thickness_drift = 0;
  std::size_t chip_thickness_samples = 0;  ///< chip states averaged into chip_thickness_um
  /// The chip cut in the last kRecentChipFeeds feeds of travel (ChipMeasurement::recent_thickness_m),
  /// averaged over the same states, and its drift: the chip now forming, without the thin tip the
  /// whole chip's mean carries (0 when never measured).
  double recent_chip_thickness_um = 0;
  double recent_chip_thickness_drift = 0;
  bool stopped_early = false;        ///< steady-stop ended the run before the full cut length
  double cut_length_run_mm = 0;      ///< tool travel in the material when the run ended
  double frozen_fraction = 0;        ///< share of particle-steps held by the active zone, [0, 1)
  bool conduction_on = false;        ///< heat conduction computed (resolved "auto")
  double peclet_number = 0;          ///< simulated thermal Péclet number v_sim h / alpha_sim
  double real_peclet_number = 0;     ///< thermal Péclet number of the real (unscaled) cut
  double conductivity_w_per_m_k = 0; ///< conductivity the solver used (scaled when "consistent")
  /// Edge radius over the particle spacing, and the edge radius the material meets. Tool
  /// particles sit half a spacing and more inside the surface, and the material keeps half a
  /// spacing from them, so a particle tool's edge is rounded to at least dx/2: max(r, dx/2) with
  /// particle contact, r with the penalty tool. Where it exceeds r the new tool ploughs like a
  /// blunter one (Ti6Al4V §3.2: no wear effect at dx = 6 r, Ft +38 % at 3 r;
  /// core/sph/cutting/README.md, session 17).
  double edge_radius_over_dx = 0, effective_edge_radius_um = 0;
  bool edge_blunted = false;  ///< effective_edge_radius_um > the edge radius (r < dx/2, particle contact)
};

/// Throws InvalidArgument naming snapshots, png_field or restart (a file that cannot be read as a
/// run file); run_orthogonal checks it first, a caller may before it shows progress.
void validate(const RunControl& control);

/// Runs one test. Throws InvalidArgument (bad spec), NotFound (material), Cancelled,
/// NumericalFailure (blow-up), FailedPrecondition (restart file of another spec),
/// std::runtime_error (I/O).
OrthogonalResult run_orthogonal(const OrthogonalSpec& spec, const RunControl& control = {});

}  // namespace sphcut::sph
