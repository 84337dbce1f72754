#pragma once
// Run time against error of the orthogonal SPH test: the same spec at several resolutions
// (particles per feed), each level's forces and chip thickness, their error against the finest
// level and against the Richardson extrapolation, and the cheapest level within a tolerance.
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
  long particles = 0, steps = 0;
  double wall_s = 0;
  double fc_n_per_mm = 0, ft_n_per_mm = 0, chip_thickness_um = 0, energy_imbalance = 0;
  bool steady_found = false;
  /// Relative errors against the finest successful level (0 for the finest itself).
  double fc_err_finest = 0, ft_err_finest = 0, hc_err_finest = 0;
  /// Relative errors against the Richardson extrapolation (or the finest when not valid).
  double fc_err_est = 0, ft_err_est = 0, hc_err_est = 0;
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
/// chip thickness are all <= tolerance; -1 when none. Uses the Richardson estimates; where one
/// is missing (< 3 levels) or not valid (non-monotone), the errors against the finest are used
/// and the finest level itself never qualifies.
int cheapest_within_tolerance(const ConvergenceTable& table, double tolerance);

/// Runs `base` at each particles_per_feed (each in [2, 40], InvalidArgument "particles_per_feed"
/// otherwise) and analyses the sweep. A failing level is recorded, not thrown. `on_level` (may
/// be empty) is called after each level with its row.
ConvergenceTable run_convergence(const sph::OrthogonalSpec& base, const std::vector<double>& particles_per_feed,
                                 double tolerance = 0.05, const OrthogonalRunner& runner = {},
                                 const std::function<void(const ConvergenceRow&)>& on_level = {});

/// Plain-text table of the sweep, Richardson lines and the recommendation.
std::string convergence_table_text(const ConvergenceTable& table);
/// JSON of the same (rows, estimates, recommended particles_per_feed or null).
std::string convergence_table_json(const ConvergenceTable& table);
/// PNG of estimated relative error (%) against wall time, log axes, one series per quantity.
void write_convergence_png(const std::string& path, const ConvergenceTable& table);

}  // namespace sphcut::study
