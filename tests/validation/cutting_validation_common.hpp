#pragma once
// Shared helpers of the cutting validation runs: a spec builder and a one-line report.
#include <cstdio>
#include <string>

#include "core/sph/cutting/orthogonal_run.hpp"

namespace sphcut::validation {

/// Resolution of the validation runs (particles per feed); SPHCUT_VALIDATION_PPF overrides it.
inline double validation_particles_per_feed(double fallback = 5.0) {
  const char* env = std::getenv("SPHCUT_VALIDATION_PPF");
  return env ? std::atof(env) : fallback;
}

/// Solver options of the validation runs: the defaults, except that artificial-viscosity
/// dissipation does not heat the material. With it on, the workpiece particles rubbing on the
/// tool particles at the flank reached 3800 K (4x the Al6061 melting point) in the Al6061 run:
/// numerical heat at the rigid contact, not physics. Plastic work still heats (Taylor-Quinney).
inline sph::SolverOptions validation_solver_options() {
  sph::SolverOptions o;
  o.av_heating = false;
  return o;
}

/// Velocity scale of the AA7075 validation (SPHCUT_VALIDATION_VELOCITY_SCALE overrides it): 1, the
/// real 10 m/s. The seed runs x10; at x10 our Ft is ~15 % below the x1 run at 50 and 250 um
/// even with the thermally consistent scaling (core/study/README.md), so x10 is a different
/// experiment, not a cheaper copy of the real one.
inline double validation_velocity_scale() {
  const char* env = std::getenv("SPHCUT_VALIDATION_VELOCITY_SCALE");
  return env ? std::atof(env) : 1.0;
}

inline int validation_threads() {
  const char* env = std::getenv("SPHCUT_VALIDATION_THREADS");
  return env ? std::atoi(env) : 2;
}

inline void report(const std::string& label, const sph::OrthogonalResult& r) {
  std::printf(
      "[cutting] %-28s Fc %7.1f +- %5.1f  Ft %7.1f +- %5.1f N/mm  hc %6.1f um (pk %6.1f vl %6.1f) "
      "r %.3f (flow %.3f, band %.1f um)  %s pitch %.1f um (degree %.2f%s, band contrast %.2f)  steady %s "
      "[%.1f, %.1f] us  imbalance %.3f  %ld particles %ld steps "
      "%.0f s  %.3g p-steps/s  retired %zu\n",
      label.c_str(), r.fc_n_per_mm, r.fc_stderr_n_per_mm, r.ft_n_per_mm, r.ft_stderr_n_per_mm,
      r.chip_thickness_um, r.chip_peak_um, r.chip_valley_um, r.chip_ratio, r.chip_flow_ratio,
      r.chip_band_thickness_um, r.chip_type.c_str(), r.segment_pitch_um, r.segmentation_degree,
      r.thickness_segmented ? " periodic" : "", r.shear_band_strain_contrast, r.steady_found ? "yes" : "NO",
      r.steady_window_start_us, r.steady_window_end_us, r.energy_imbalance, r.particles, r.steps, r.wall_s,
      r.particle_steps_per_s, r.retired_particles);
  std::fflush(stdout);
}

}  // namespace sphcut::validation
