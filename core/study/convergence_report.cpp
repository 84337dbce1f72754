// Text, JSON and PNG views of a convergence table (declared in convergence_study.hpp).
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>

#include "core/io/json_number.hpp"
#include "core/io/plot.hpp"
#include "core/study/convergence_study.hpp"

namespace sphcut::study {
namespace {

std::string estimate_line(const char* name, const RichardsonEstimate& e, const char* unit) {
  char buf[256];
  if (e.valid)
    std::snprintf(buf, sizeof buf, "  %-4s observed order %.2f, extrapolated %.4g %s\n", name, e.observed_order,
                  e.extrapolated, unit);
  else
    std::snprintf(buf, sizeof buf, "  %-4s %s\n", name, e.note.c_str());
  return buf;
}

nlohmann::json estimate_json(const RichardsonEstimate& e) {
  nlohmann::json j{{"valid", e.valid}, {"note", e.note}, {"extrapolated", e.extrapolated}};
  j["observed_order"] = io::finite_or_null(e.observed_order);
  return j;
}

}  // namespace

std::string convergence_table_text(const ConvergenceTable& t) {
  std::string out;
  char buf[640];
  bool ensemble = false;
  for (const auto& r : t.rows) ensemble = ensemble || r.realisations > 1;
  std::snprintf(buf, sizeof buf, "%5s %7s %8s %8s %8s %9s %9s %9s %9s | %7s %7s %7s | %7s %7s %7s\n", "ppf",
                "dx_um", "particles", "steps", ensemble ? "cost_s" : "wall_s", "Fc_N/mm", "Ft_N/mm", "hc_um",
                "Fc_flank", "eFc_fin", "eFt_fin", "ehc_fin", "eFc_est", "eFt_est", "ehc_est");
  out += buf;
  for (const auto& r : t.rows) {
    if (!r.ok) {
      std::snprintf(buf, sizeof buf, "%5.1f %7.2f FAILED: %s\n", r.particles_per_feed, r.dx_um, r.error.c_str());
      out += buf;
      continue;
    }
    std::snprintf(buf, sizeof buf,
                  "%5.1f %7.2f %8ld %8ld %8.1f %9.2f %9.2f %9.2f %9.2f | %6.1f%% %6.1f%% %6.1f%% | %6.1f%% %6.1f%% "
                  "%6.1f%%%s\n",
                  r.particles_per_feed, r.dx_um, r.particles, r.steps, r.wall_s, r.fc_n_per_mm, r.ft_n_per_mm,
                  r.chip_thickness_um, r.fc_clearance_face_n_per_mm, 100 * r.fc_err_finest, 100 * r.ft_err_finest, 100 * r.hc_err_finest,
                  100 * r.fc_err_est, 100 * r.ft_err_est, 100 * r.hc_err_est, r.steady_found ? "" : "  (not steady)");
    out += buf;
    if (r.realisations > 1) {
      std::snprintf(buf, sizeof buf,
                    "      over %d realisations: standard error Fc %.2f Ft %.2f N/mm hc %.2f um; noise of the "
                    "errors %.1f%% %.1f%% %.1f%%\n",
                    r.realisations, r.fc_se_n_per_mm, r.ft_se_n_per_mm, r.hc_se_um, 100 * r.fc_err_noise,
                    100 * r.ft_err_noise, 100 * r.hc_err_noise);
      out += buf;
    }
  }
  if (t.richardson_available) {
    out += "Richardson (three finest levels):\n";
    out += estimate_line("Fc", t.fc, "N/mm");
    out += estimate_line("Ft", t.ft, "N/mm");
    out += estimate_line("hc", t.hc, "um");
  } else {
    out += "Richardson: fewer than 3 successful levels; errors are against the finest\n";
  }
  const char* with_noise = ensemble ? " (error + 2 x noise)" : "";
  if (t.recommended >= 0) {
    const auto& r = t.rows[t.recommended];
    std::snprintf(buf, sizeof buf, "cheapest within %.0f %%%s: particles_per_feed %.1f (%.1f s)\n",
                  100 * t.tolerance, with_noise, r.particles_per_feed, r.wall_s);
  } else {
    std::snprintf(buf, sizeof buf, "no level within %.0f %%%s on Fc, Ft and chip thickness\n", 100 * t.tolerance,
                  with_noise);
  }
  out += buf;
  return out;
}

std::string convergence_table_json(const ConvergenceTable& t) {
  nlohmann::json rows = nlohmann::json::array();
  for (const auto& r : t.rows)
    rows.push_back({{"particles_per_feed", r.particles_per_feed},
                    {"dx_um", r.dx_um},
                    {"ok", r.ok},
                    {"error", r.error},
                    {"particles", r.particles},
                    {"steps", r.steps},
                    {"wall_s", r.wall_s},
                    {"realisations", r.realisations},
                    {"fc_n_per_mm", r.fc_n_per_mm},
                    {"ft_n_per_mm", r.ft_n_per_mm},
                    {"chip_thickness_um", r.chip_thickness_um},
                    {"energy_imbalance", r.energy_imbalance},
                    {"fc_clearance_face_n_per_mm", r.fc_clearance_face_n_per_mm},
                    {"steady_found", r.steady_found},
                    {"error_vs_finest", {{"fc", r.fc_err_finest}, {"ft", r.ft_err_finest}, {"hc", r.hc_err_finest}}},
                    {"error_estimated", {{"fc", r.fc_err_est}, {"ft", r.ft_err_est}, {"hc", r.hc_err_est}}},
                    {"standard_error", {{"fc_n_per_mm", r.fc_se_n_per_mm}, {"ft_n_per_mm", r.ft_se_n_per_mm},
                                        {"hc_um", r.hc_se_um}}},
                    {"error_noise", {{"fc", r.fc_err_noise}, {"ft", r.ft_err_noise}, {"hc", r.hc_err_noise}}}});
  nlohmann::json j{{"rows", rows}, {"tolerance", t.tolerance}, {"richardson_available", t.richardson_available}};
  if (t.richardson_available)
    j["richardson"] = {{"fc", estimate_json(t.fc)}, {"ft", estimate_json(t.ft)}, {"hc", estimate_json(t.hc)}};
  j["recommended_particles_per_feed"] =
      t.recommended >= 0 ? nlohmann::json(t.rows[t.recommended].particles_per_feed) : nlohmann::json();
  return j.dump(2);
}

void write_convergence_png(const std::string& path, const ConvergenceTable& t) {
  io::PlotSeries fc{"Fc", {}, {}}, ft{"Ft", {}, {}}, hc{"chip thickness", {}, {}};
  for (const auto& r : t.rows) {
    if (!r.ok) continue;
    // A zero error (the finest level against itself) has no place on a log axis: NaN breaks the
    // line there instead of drawing a made-up floor.
    auto pct = [](double e) { return e > 0 ? 100 * e : NAN; };
    // The bound the recommendation uses: the error plus twice its noise (= the error for single runs).
    fc.x.push_back(r.wall_s), fc.y.push_back(pct(r.fc_err_est + 2 * r.fc_err_noise));
    ft.x.push_back(r.wall_s), ft.y.push_back(pct(r.ft_err_est + 2 * r.ft_err_noise));
    hc.x.push_back(r.wall_s), hc.y.push_back(pct(r.hc_err_est + 2 * r.hc_err_noise));
  }
  io::PlotSeries tol{"tolerance", {}, {}, io::PlotSeries::Style::kDashed};
  if (!fc.x.empty()) {
    double lo = INFINITY, hi = 0;
    for (double x : fc.x) lo = std::min(lo, x), hi = std::max(hi, x);
    tol.x = {lo, hi};
    tol.y = {100 * t.tolerance, 100 * t.tolerance};
  }
  io::LinePlotOptions o;
  // Per quantity the estimate falls back to the finest level where Richardson is not valid.
  const int valid = t.richardson_available ? int(t.fc.valid) + int(t.ft.valid) + int(t.hc.valid) : 0;
  bool ensemble = false;
  for (const auto& r : t.rows) ensemble = ensemble || r.realisations > 1;
  o.title = std::string(valid == 3 ? "error vs Richardson estimate"
                                   : valid == 0 ? "error vs finest level" : "error vs Richardson or finest level") +
            (ensemble ? " (+ 2 x noise)" : "");
  o.x_label = "run time (s, summed over realisations)";
  o.y_label = "relative error (%)";
  o.log_x = o.log_y = true;
  o.markers = true;
  io::write_line_plot_png(path, {fc, ft, hc, tol}, o);
}

}  // namespace sphcut::study
