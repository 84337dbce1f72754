#pragma once
// Run time against error of the orthogonal SPH test: the same spec at several resolutions
// (particles per feed), each level's forces and chip thickness, their error against the finest
// level and against the Richardson extrapolation, and the cheapest level within a tolerance.
// The chip is chaotic (a 3 % time-step change moves one run's Ft by 11-24 %), so a level can be
// an ensemble of realisations: its mean then carries a standard error, and a level is only
// recommended when its error stays within the tolerance with that noise added (two standard
// errors of the difference to the finest level).
#include <functional>
#include <string>
#include <vector>

#include "core/sph/cutting/orthogonal_run.hpp"
#include "core/study/richardson.hpp"

namespace sphcut::study {

/// Runs one spec; the default is sph::run_orthogonal. Tests inject a fake.
using OrthogonalRunner = std::function<sph::OrthogonalResult(const sph::OrthogonalSpec&)>;

/// One resolution of the sweep.
struct ConvergenceRow {
  double particles_per_feed = 0, dx_um = 0;
  bool ok = false;          ///< false: the run threw (error holds the message)
  std::string error;
  long particles = 0, steps = 0;     ///< of one run (steps: the mean over the realisations)
  double wall_s = 0;                 ///< summed over the level's realisations: its cost
  int realisations = 1;
  /// Means over the realisations (one run: its values).
  double fc_n_per_mm = 0, ft_n_per_mm = 0, chip_thickness_um = 0, energy_imbalance = 0;
  /// The clearance face's share of Fc (mean over the realisations): where the particle contact's
  /// resolution error sits (core/sph/cutting/README.md, sessions 14-15).
  double fc_clearance_face_n_per_mm = 0;
  /// Standard errors of those means across realisations; 0 with one realisation (no estimate).
  double fc_se_n_per_mm = 0, ft_se_n_per_mm = 0, hc_se_um = 0;
  bool steady_found = false;         ///< every realisation found a steady window
  /// Relative errors against the finest successful level (0 for the finest itself).
  double fc_err_finest = 0, ft_err_finest = 0, hc_err_finest = 0;
  /// Relative errors against the Richardson extrapolation (or the finest when not valid).
  double fc_err_est = 0, ft_err_est = 0, hc_err_est = 0;
  /// Relative standard error of the difference to the finest level (sqrt(se^2 + se_finest^2) /
  /// |finest|): the noise of the error columns, 0 without realisations. The Richardson
  /// extrapolation of noisy means is at least this noisy, so the recommendation adds 2x this.
  double fc_err_noise = 0, ft_err_noise = 0, hc_err_noise = 0;
};

/// The analysed sweep: rows in input order, the three Richardson estimates (Fc, Ft, hc) and the
/// recommended row (cheapest with all three estimated errors <= tolerance; -1 = none).
struct ConvergenceTable {
  std::vector<ConvergenceRow> rows;
  RichardsonEstimate fc, ft, hc;
  bool richardson_available = false;  ///< >= 3 successful levels
  double tolerance = 0.05;
  int recommended = -1;
};

/// Fills the error columns and estimates of rows whose run fields (ok, dx_um, wall_s, fc, ft,
/// hc) are set. Rows that failed are left out of the analysis. tolerance in (0, 1).
ConvergenceTable analyse_convergence(std::vector<ConvergenceRow> rows, double tolerance = 0.05);

/// Index of the cheapest (least wall time) successful row whose estimated errors on Fc, Ft and
/// chip thickness, each plus twice its noise, are all <= tolerance; -1 when none. Uses the Richardson estimates; where one
/// is missing (< 3 levels) or not valid (non-monotone), the errors against the finest are used
/// and the finest level itself never qualifies.
int cheapest_within_tolerance(const ConvergenceTable& table, double tolerance);

/// Realisations per level and how many runs go at once.
struct ConvergenceEnsemble {
  int realisations = 1;  ///< [1, 1000]; seeds base.realisation_seed + 0..N-1
  int threads = 0;       ///< with realisations >= 2: runs at once, one OpenMP thread each; 0 = core count
};

/// Runs `base` at each particles_per_feed (each in [2, 40], InvalidArgument "particles_per_feed"
/// otherwise) and analyses the sweep. A failing level is recorded, not thrown. `on_level` (may
/// be empty) is called after each level with its row (with realisations: when its last one ends,
/// serialised). One realisation runs the levels in turn with base.threads OpenMP threads; more
/// run every (level, realisation) concurrently (InvalidArgument "realisations", "threads").
ConvergenceTable run_convergence(const sph::OrthogonalSpec& base, const std::vector<double>& particles_per_feed,
                                 double tolerance = 0.05, const OrthogonalRunner& runner = {},
                                 const std::function<void(const ConvergenceRow&)>& on_level = {},
                                 const ConvergenceEnsemble& ensemble = {});

/// Plain-text table of the sweep, Richardson lines and the recommendation.
std::string convergence_table_text(const ConvergenceTable& table);
/// JSON of the same (rows, estimates, recommended particles_per_feed or null).
std::string convergence_table_json(const ConvergenceTable& table);
/// PNG of estimated relative error (%) against wall time, log axes, one series per quantity.
void write_convergence_png(const std::string& path, const ConvergenceTable& table);

}  // namespace sphcut::study
