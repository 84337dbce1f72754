#pragma once
// Shared helpers of the cutting validation runs: a spec builder and a one-line report.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "core/sph/cutting/orthogonal_run.hpp"
#include "core/study/ensemble_stat.hpp"
#include "core/study/run_pool.hpp"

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
/// (That was the sticking flank, before the bound of session 23. The AA7075 fit runs the shipped
/// options instead: without AV heat its thin cut's ledger opens to 25 %.)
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

/// The tool's thermal boundary of the validation runs (SPHCUT_VALIDATION_TOOL_THERMAL overrides it):
/// the shipped "sink", or "carbide" / "insulated" to validate those (core/sph/cutting/README.md,
/// "Session 28"). Applied to the particle-contact runs.
inline std::string validation_tool_thermal() {
  const char* env = std::getenv("SPHCUT_VALIDATION_TOOL_THERMAL");
  return env ? env : "sink";
}

inline int validation_threads() {
  const char* env = std::getenv("SPHCUT_VALIDATION_THREADS");
  return env ? std::atoi(env) : 2;
}

/// Realisations per validation case (SPHCUT_VALIDATION_REALISATIONS overrides it): the chip is
/// chaotic (one run's Ft moves 11-24 % under a 3 % time-step change, and whether one run's force
/// history passes the steady test is a coin flip in long cuts), so a validation asserts on the mean
/// over seeded realisations and its standard error, not on one run.
inline int validation_realisations(int fallback = 4) {
  const char* env = std::getenv("SPHCUT_VALIDATION_REALISATIONS");
  return env ? std::atoi(env) : fallback;
}

/// `base` with realisation seeds 0..n-1, run at once (validation_threads() runs, one OpenMP thread
/// each); results in seed order. Realisation 0 draws its chip into `png_path` (SPHCUT_BINARY_DIR/...)
/// when one is given.
inline std::vector<sph::OrthogonalResult> run_realisations(const sph::OrthogonalSpec& base, int n,
                                                           const std::string& png_path = "") {
  std::vector<sph::OrthogonalSpec> specs(std::size_t(std::max(n, 1)), base);
  for (std::size_t i = 0; i < specs.size(); ++i) {
    specs[i].realisation_seed = int(i);
    if (specs[i].contact == "particles") specs[i].tool_thermal = validation_tool_thermal();
  }
  const study::OrthogonalRunner runner = [png_path](const sph::OrthogonalSpec& spec) {
    sph::RunControl c;
    if (spec.realisation_seed == 0) c.png_path = png_path;
    return sph::run_orthogonal(spec, c);
  };
  std::vector<sph::OrthogonalResult> out;
  for (auto& run : study::run_concurrently(specs, validation_threads(), runner)) out.push_back(std::move(run.result));
  return out;
}

/// Ensemble statistics of one measurement over the realisations.
template <class Get>
study::EnsembleStat over(const std::vector<sph::OrthogonalResult>& runs, Get get) {
  std::vector<double> v;
  for (const auto& r : runs) v.push_back(get(r));
  return study::ensemble_stat(v);
}

inline int count_if_chip(const std::vector<sph::OrthogonalResult>& runs, const std::string& type) {
  int k = 0;
  for (const auto& r : runs) k += r.chip_type == type;
  return k;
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
      r.thickness_segmented ? " periodic" : r.bands_periodic ? " bands periodic" : "", r.shear_band_strain_contrast,
      r.steady_found ? "yes" : "NO",
      r.steady_window_start_us, r.steady_window_end_us, r.energy_imbalance, r.particles, r.steps, r.wall_s,
      r.particle_steps_per_s, r.retired_particles);
  std::fflush(stdout);
}

/// One line for an ensemble: mean +- standard error (and sd) of Fc, Ft, hc, and how many runs
/// found a steady window / which chip type.
inline void report_ensemble(const std::string& label, const std::vector<sph::OrthogonalResult>& runs) {
  const auto fc = over(runs, [](const auto& r) { return r.fc_n_per_mm; });
  const auto ft = over(runs, [](const auto& r) { return r.ft_n_per_mm; });
  const auto hc = over(runs, [](const auto& r) { return r.chip_thickness_um; });
  int steady = 0;
  for (const auto& r : runs) steady += r.steady_found;
  std::printf("[cutting] %-28s N=%d  Fc %7.1f +- %5.1f (sd %4.1f %%)  Ft %7.1f +- %5.1f (sd %4.1f %%) N/mm  "
              "hc %6.1f +- %4.1f um  steady %d/%d  continuous %d segmented %d\n",
              label.c_str(), fc.n, fc.mean, fc.stderr_, 100 * fc.sd / fc.mean, ft.mean, ft.stderr_,
              100 * ft.sd / ft.mean, hc.mean, hc.stderr_, steady, int(runs.size()), count_if_chip(runs, "continuous"),
              count_if_chip(runs, "segmented"));
  std::fflush(stdout);
}

}  // namespace sphcut::validation
