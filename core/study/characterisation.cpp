#include "core/study/characterisation.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <set>
#include <thread>

#include "core/common/error.hpp"
#include "core/io/json_number.hpp"
#include "core/sph/cutting/realisation.hpp"
#include "core/study/run_pool.hpp"

namespace sphcut::study {
namespace {
// Standard error as a percentage of the mean-force fit's value.
double pct(const EnsembleStat& s, double value) { return 100 * s.stderr_ / std::fabs(value); }

nlohmann::json stat_json(const EnsembleStat& s) {
  return {{"n", s.n},
          {"mean", s.mean},
          {"sd", io::finite_or_null(s.sd)},
          {"stderr", io::finite_or_null(s.stderr_)}};
}
}  // namespace

sph::OrthogonalSpec seed_characterisation_spec() { return sph::seed_table3_spec(); }

CharacterisationTiming time_characterisation(const sph::OrthogonalSpec& base, const std::vector<double>& feeds_um,
                                             const OrthogonalRunner& runner, const CharacterisationOptions& o) {
  for (double f : feeds_um) {  // every feed's run, before the first one starts
    sph::OrthogonalSpec s = base;
    s.feed_um = f;
    sph::validate(s);
  }
  if (const auto distinct = std::set<double>(feeds_um.begin(), feeds_um.end()).size(); distinct < 2)
    throw InvalidArgument("feeds_um", "needs at least two distinct feeds, got " + std::to_string(distinct));
  require_in_range("realisations", o.realisations, 1, 1000);
  require_in_range("threads", o.threads, 0, 256);
  if (o.fit_forces != "total" && o.fit_forces != "chip")
    throw InvalidArgument("fit_forces", "must be total or chip, got " + o.fit_forces);
  sph::require_ensemble_seeds("realisation_seed", base.realisation_seed, o.realisations);
  const auto t0 = std::chrono::steady_clock::now();
  const int n = o.realisations;
  CharacterisationTiming t;
  t.realisations = n;
  std::vector<sph::OrthogonalSpec> specs;
  for (double f : feeds_um)
    for (int r = 0; r < n; ++r) {
      auto s = base;
      s.feed_um = f;
      s.realisation_seed = base.realisation_seed + r;
      specs.push_back(s);
      t.runs.push_back({f, r, 0, {}});
    }
  const int hw = std::max(1, int(std::thread::hardware_concurrency()));
  t.threads = int(std::min<std::size_t>(specs.size(), std::size_t(o.threads > 0 ? o.threads : hw)));
  const auto done = run_concurrently(specs, o.threads, runner, [&](const PoolRunDone& d) {
    if (!o.on_run) return;
    auto r = t.runs[d.index];
    r.result = *d.result, r.cpu_s = d.cpu_s;
    o.on_run(r, d.done, d.total);
  });
  for (std::size_t i = 0; i < done.size(); ++i) {
    t.runs[i].result = done[i].result, t.runs[i].cpu_s = done[i].cpu_s;
    t.total_cpu_s += done[i].cpu_s;
    t.particle_steps += double(done[i].result.particles) * double(done[i].result.steps);
  }

  t.fit_forces = o.fit_forces;
  const bool chip = o.fit_forces == "chip";
  std::vector<RunForces> forces;
  for (const auto& r : t.runs) {  // feed-major, so a feed's realisations follow each other
    double flank_fc = 0, flank_ft = 0;
    if (chip) {
      if (r.result.tool_faces.empty())
        throw InvalidArgument("fit_forces", "chip needs the runs' force split by tool face (a run has none)");
      for (sph::ToolFace face : {sph::ToolFace::kClearanceFace, sph::ToolFace::kWearLand}) {
        const sph::ToolFaceForce f = sph::face_force(r.result.tool_faces, face);
        flank_fc += f.fc_n_per_mm, flank_ft += f.ft_n_per_mm;
      }
      if (r.realisation == 0) t.flank_fc_n_per_mm.push_back(0), t.flank_ft_n_per_mm.push_back(0);
      t.flank_fc_n_per_mm.back() += flank_fc / n, t.flank_ft_n_per_mm.back() += flank_ft / n;
    }
    forces.push_back({r.feed_um, r.result.fc_n_per_mm - flank_fc, r.result.ft_n_per_mm - flank_ft,
                      r.result.chip_thickness_um});
  }
  EnsembleFit e = fit_ensemble(forces, n, base.rake_deg);
  t.feeds = std::move(e.feeds);
  t.fit = e.fit;
  t.fit_note = std::move(e.fit_note);
  t.realisation_fits = std::move(e.realisation_fits);
  t.error = e.error;
  t.total_wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return t;
}

std::string characterisation_text(const CharacterisationTiming& t) {
  std::string out;
  char buf[320];
  // The clearance face's share of the forces (flank rubbing): where the resolution error sits.
  std::snprintf(buf, sizeof buf, "%8s %4s %9s %8s %8s %8s %9s %9s %9s %10s %10s\n", "feed_um", "real", "particles",
                "steps", "wall_s", "cpu_s", "Fc_N/mm", "Ft_N/mm", "hc_um", "Fc_flank", "Ft_flank");
  out += buf;
  for (const auto& r : t.runs) {
    const sph::ToolFaceForce flank = sph::face_force(r.result.tool_faces, sph::ToolFace::kClearanceFace);
    std::snprintf(buf, sizeof buf, "%8.1f %4d %9ld %8ld %8.1f %8.1f %9.2f %9.2f %9.2f %10.2f %10.2f\n", r.feed_um,
                  r.realisation, r.result.particles, r.result.steps, r.result.wall_s, r.cpu_s, r.result.fc_n_per_mm,
                  r.result.ft_n_per_mm, r.result.chip_thickness_um, flank.fc_n_per_mm, flank.ft_n_per_mm);
    out += buf;
  }
  if (t.realisations >= 2) {
    std::snprintf(buf, sizeof buf, "per feed, mean +- standard error over %d realisations:\n", t.realisations);
    out += buf;
    for (const auto& f : t.feeds) {
      std::snprintf(buf, sizeof buf, "%8.1f  Fc %8.2f +- %6.2f  Ft %8.2f +- %6.2f  hc %8.2f +- %6.2f\n", f.feed_um,
                    f.fc_n_per_mm.mean, f.fc_n_per_mm.stderr_, f.ft_n_per_mm.mean, f.ft_n_per_mm.stderr_,
                    f.hc_um.mean, f.hc_um.stderr_);
      out += buf;
    }
  }
  const auto& f = t.fit;
  if (!t.fit_note.empty()) out += "note: " + t.fit_note + "\n";
  if (t.fit_forces == "chip") {
    out += "fitted to the chip's forces (rake face + cutting edge); left out, the flank's mean Fc / Ft (N/mm):";
    for (std::size_t k = 0; k < t.flank_fc_n_per_mm.size() && k < t.feeds.size(); ++k) {
      std::snprintf(buf, sizeof buf, "  %.0f um %.2f / %.2f", t.feeds[k].feed_um, t.flank_fc_n_per_mm[k],
                    t.flank_ft_n_per_mm[k]);
      out += buf;
    }
    out += "\n";
  }
  std::snprintf(buf, sizeof buf,
                "fit%s: Kte %.2f N/mm, Kre %.2f N/mm, Ktc %.1f N/mm2, Kfc %.1f N/mm2; phi_c %.2f deg, tau_s %.1f MPa, "
                "beta_a %.2f deg\n",
                t.realisations >= 2 ? " on the mean forces" : "", f.kte_n_per_mm, f.kre_n_per_mm, f.ktc_n_per_mm2,
                f.kfc_n_per_mm2, f.shear_angle_deg, f.shear_stress_mpa, f.friction_angle_deg);
  out += buf;
  out += "chip line " + coeff::chip_line_text(f) + " (diagnostic; the fit keeps the seed's mean h/hc)\n";
  if (t.realisations >= 2) {
    const auto& e = t.error;
    std::snprintf(buf, sizeof buf,
                  "estimated error (standard error over the %d per-realisation fits): phi_c %.2f deg (%.1f %%), "
                  "tau_s %.1f MPa (%.1f %%), beta_a %.2f deg (%.1f %%), Ktc %.1f N/mm2 (%.1f %%), Kfc %.1f N/mm2 "
                  "(%.1f %%)\n",
                  t.realisations, e.shear_angle_deg.stderr_, pct(e.shear_angle_deg, f.shear_angle_deg),
                  e.shear_stress_mpa.stderr_, pct(e.shear_stress_mpa, f.shear_stress_mpa),
                  e.friction_angle_deg.stderr_, pct(e.friction_angle_deg, f.friction_angle_deg),
                  e.ktc_n_per_mm2.stderr_, pct(e.ktc_n_per_mm2, f.ktc_n_per_mm2), e.kfc_n_per_mm2.stderr_,
                  pct(e.kfc_n_per_mm2, f.kfc_n_per_mm2));
    out += buf;
  }
  std::snprintf(buf, sizeof buf,
                "total wall time %.1f s on %d concurrent runs, %.1f CPU s, %.3g particle-steps (seed reference: "
                "Kte 15, Kre 29, phi_c 33.7, tau_s 375, beta_a 38.7)\n",
                t.total_wall_s, t.threads, t.total_cpu_s, t.particle_steps);
  out += buf;
  return out;
}

std::string characterisation_json(const CharacterisationTiming& t) {
  auto fit_json = [](const coeff::OrthogonalFit& f) {
    return nlohmann::json{{"kte_n_per_mm", f.kte_n_per_mm},
                          {"kre_n_per_mm", f.kre_n_per_mm},
                          {"ktc_n_per_mm2", f.ktc_n_per_mm2},
                          {"kfc_n_per_mm2", f.kfc_n_per_mm2},
                          {"shear_angle_deg", f.shear_angle_deg},
                          {"shear_stress_mpa", f.shear_stress_mpa},
                          {"friction_angle_deg", f.friction_angle_deg},
                          {"chip_line",
                           {{"intercept_um", io::finite_or_null(f.chip_line_intercept_mm * 1e3)},
                            {"chip_ratio", io::finite_or_null(f.chip_line_ratio)},
                            {"shear_angle_deg", io::finite_or_null(f.shear_angle_from_chip_line_deg)},
                            {"shear_stress_mpa", io::finite_or_null(f.shear_stress_from_chip_line_mpa)}}}};
  };
  nlohmann::json runs = nlohmann::json::array(), feeds = nlohmann::json::array(), fits = nlohmann::json::array();
  for (const auto& r : t.runs) {
    const sph::ToolFaceForce flank = sph::face_force(r.result.tool_faces, sph::ToolFace::kClearanceFace);
    runs.push_back({{"feed_um", r.feed_um},
                    {"realisation", r.realisation},
                    {"particles", r.result.particles},
                    {"steps", r.result.steps},
                    {"wall_s", r.result.wall_s},
                    {"cpu_s", r.cpu_s},
                    {"fc_n_per_mm", r.result.fc_n_per_mm},
                    {"ft_n_per_mm", r.result.ft_n_per_mm},
                    {"chip_thickness_um", r.result.chip_thickness_um},
                    {"clearance_face_fc_n_per_mm", flank.fc_n_per_mm},
                    {"clearance_face_ft_n_per_mm", flank.ft_n_per_mm}});
  }
  for (const auto& f : t.feeds)
    feeds.push_back({{"feed_um", f.feed_um},
                     {"fc_n_per_mm", stat_json(f.fc_n_per_mm)},
                     {"ft_n_per_mm", stat_json(f.ft_n_per_mm)},
                     {"chip_thickness_um", stat_json(f.hc_um)}});
  for (const auto& f : t.realisation_fits) fits.push_back(fit_json(f));
  const auto& e = t.error;
  const auto& f = t.fit;
  auto err = [&](const EnsembleStat& s, double v) {
    auto j = stat_json(s);
    j["stderr_pct"] = io::finite_or_null(pct(s, v));
    return j;
  };
  nlohmann::json j{{"realisations", t.realisations},
                   {"concurrent_runs", t.threads},
                   {"runs", runs},
                   {"feeds", feeds},
                   {"fit_on_mean_forces", fit_json(f)},
                   {"fit_note", t.fit_note},
                   {"fit_forces", t.fit_forces},
                   {"flank_fc_n_per_mm", t.flank_fc_n_per_mm},
                   {"flank_ft_n_per_mm", t.flank_ft_n_per_mm},
                   {"realisation_fits", fits},
                   {"error_method", "standard error of the mean over the per-realisation fits"},
                   {"error",
                    {{"shear_angle_deg", err(e.shear_angle_deg, f.shear_angle_deg)},
                     {"shear_stress_mpa", err(e.shear_stress_mpa, f.shear_stress_mpa)},
                     {"friction_angle_deg", err(e.friction_angle_deg, f.friction_angle_deg)},
                     {"ktc_n_per_mm2", err(e.ktc_n_per_mm2, f.ktc_n_per_mm2)},
                     {"kfc_n_per_mm2", err(e.kfc_n_per_mm2, f.kfc_n_per_mm2)},
                     {"kte_n_per_mm", err(e.kte_n_per_mm, f.kte_n_per_mm)},
                     {"kre_n_per_mm", err(e.kre_n_per_mm, f.kre_n_per_mm)}}},
                   {"total_wall_s", t.total_wall_s},
                   {"total_cpu_s", t.total_cpu_s},
                   {"particle_steps", t.particle_steps}};
  return j.dump(2);
}

}  // namespace sphcut::study
