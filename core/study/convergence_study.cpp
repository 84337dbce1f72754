#include "core/study/convergence_study.hpp"

#include <cmath>

#include "core/common/error.hpp"

namespace sphcut::study {

ConvergenceTable analyse_convergence(std::vector<ConvergenceRow> rows, double tolerance) {
  require_in_open_range("tolerance", tolerance, 0.0, 1.0);
  ConvergenceTable t;
  t.tolerance = tolerance;
  std::vector<std::size_t> good;
  for (std::size_t i = 0; i < rows.size(); ++i)
    if (rows[i].ok) good.push_back(i);
  t.rows = std::move(rows);
  if (good.empty()) return t;
  std::vector<Level> fc, ft, hc;
  for (auto i : good) {
    const auto& r = t.rows[i];
    fc.push_back({r.dx_um, r.fc_n_per_mm});
    ft.push_back({r.dx_um, r.ft_n_per_mm});
    hc.push_back({r.dx_um, r.chip_thickness_um});
  }
  const auto efc = error_against_finest(fc), eft = error_against_finest(ft), ehc = error_against_finest(hc);
  for (std::size_t k = 0; k < good.size(); ++k) {
    auto& r = t.rows[good[k]];
    r.fc_err_finest = r.fc_err_est = efc[k];
    r.ft_err_finest = r.ft_err_est = eft[k];
    r.hc_err_finest = r.hc_err_est = ehc[k];
  }
  if (good.size() >= 3) {
    t.richardson_available = true;
    t.fc = richardson(fc), t.ft = richardson(ft), t.hc = richardson(hc);
    for (std::size_t k = 0; k < good.size(); ++k) {
      auto& r = t.rows[good[k]];
      r.fc_err_est = t.fc.relative_error[k];
      r.ft_err_est = t.ft.relative_error[k];
      r.hc_err_est = t.hc.relative_error[k];
    }
  }
  t.recommended = cheapest_within_tolerance(t, tolerance);
  return t;
}

int cheapest_within_tolerance(const ConvergenceTable& table, double tolerance) {
  double finest = INFINITY;
  for (const auto& r : table.rows)
    if (r.ok) finest = std::min(finest, r.dx_um);
  int best = -1;
  for (std::size_t i = 0; i < table.rows.size(); ++i) {
    const auto& r = table.rows[i];
    if (!r.ok) continue;
    // Without a valid extrapolation of every quantity the finest level has no error estimate
    // of its own (its "error" against itself is zero by construction).
    const bool all_valid = table.richardson_available && table.fc.valid && table.ft.valid && table.hc.valid;
    if (!all_valid && r.dx_um == finest) continue;
    if (r.fc_err_est > tolerance || r.ft_err_est > tolerance || r.hc_err_est > tolerance) continue;
    if (best < 0 || r.wall_s < table.rows[best].wall_s) best = int(i);
  }
  return best;
}

ConvergenceTable run_convergence(const sph::OrthogonalSpec& base, const std::vector<double>& particles_per_feed,
                                 double tolerance, const OrthogonalRunner& runner,
                                 const std::function<void(const ConvergenceRow&)>& on_level) {
  if (particles_per_feed.empty()) throw InvalidArgument("particles_per_feed", "give at least one resolution");
  for (double p : particles_per_feed) require_in_range("particles_per_feed", p, 2.0, 40.0);
  require_in_open_range("tolerance", tolerance, 0.0, 1.0);
  sph::validate(base);
  const OrthogonalRunner run = runner ? runner : [](const sph::OrthogonalSpec& s) { return sph::run_orthogonal(s); };
  std::vector<ConvergenceRow> rows;
  for (double p : particles_per_feed) {
    sph::OrthogonalSpec s = base;
    s.particles_per_feed = p;
    ConvergenceRow row;
    row.particles_per_feed = p;
    row.dx_um = s.feed_um / p;
    try {
      const auto r = run(s);
      row.ok = std::isfinite(r.fc_n_per_mm) && std::isfinite(r.ft_n_per_mm) && std::isfinite(r.chip_thickness_um);
      if (!row.ok) row.error = "non-finite result";
      row.particles = r.particles, row.steps = r.steps, row.wall_s = r.wall_s;
      row.fc_n_per_mm = r.fc_n_per_mm, row.ft_n_per_mm = r.ft_n_per_mm;
      row.chip_thickness_um = r.chip_thickness_um, row.energy_imbalance = r.energy_imbalance;
      row.steady_found = r.steady_found;
    } catch (const std::exception& e) {
      row.ok = false;
      row.error = e.what();
    }
    if (on_level) on_level(row);
    rows.push_back(row);
  }
  return analyse_convergence(std::move(rows), tolerance);
}

}  // namespace sphcut::study
