#include "core/study/skip_study.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "core/common/error.hpp"
#include "core/sph/material.hpp"

namespace sphcut::study {

namespace {
std::string number(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", x);
  return buf;
}

SkipVariant variant(std::string name, const sph::OrthogonalSpec& spec) {
  SkipVariant v;
  v.name = std::move(name);
  v.spec = spec;
  return v;
}
}  // namespace

std::vector<SkipVariant> default_skip_variants(const sph::OrthogonalSpec& given) {
  sph::OrthogonalSpec base = given;
  base.steady_stop_tol = 0;
  base.active_zone_feeds = 0;
  std::vector<SkipVariant> v;
  v.push_back(variant("base", base));
  auto vel = base;
  vel.velocity_scale = std::min(100.0, 10 * base.velocity_scale);
  v.push_back(variant("velocity_scale=" + number(vel.velocity_scale), vel));
  // x4: half the steps, Fc +3 to +5 %; the scale a user would weigh against the 5 % budget
  // (x16 moves Fc +7 to +11 %, core/study/README.md "Session 24").
  auto mass = base;
  mass.mass_scale = 4;
  v.push_back(variant("mass_scale=4", mass));
  auto longer = base;
  // The auto length is max(10 feeds, 40 dx); twice that shows what auto-sizing saves.
  const double auto_mm = std::max(10 * base.feed_um, 40 * base.feed_um / base.particles_per_feed) * 1e-3;
  longer.cut_length_mm = 2 * auto_mm;
  v.push_back(variant("cut_length=2x auto", longer));
  // Conduction: the opposite of what the base computes, so the row is what "auto" saves or costs.
  char pe[64];
  std::snprintf(pe, sizeof pe, " (Pe %.3g)", sph::simulated_peclet_number(base));
  auto heat = base;
  const bool base_on = sph::conduction_enabled(base);
  heat.solver.heat_conduction = !base_on;
  heat.conduction = base_on ? "off" : "on";
  v.push_back(variant(std::string(base_on ? "conduction off" : "conduction on") + pe, heat));
  for (double tol : {0.05, 0.02}) {
    auto stop = base;
    stop.steady_stop_tol = tol;
    v.push_back(variant("steady_stop=" + number(tol), stop));
  }
  for (double feeds : {2.0, 3.0, 5.0}) {
    auto zone = base;
    zone.active_zone_feeds = feeds;
    v.push_back(variant("active_zone=" + number(feeds) + " feeds", zone));
  }
  auto defaults = base;
  const sph::OrthogonalSpec d;
  defaults.steady_stop_tol = d.steady_stop_tol;
  defaults.active_zone_feeds = d.active_zone_feeds;
  defaults.conduction = d.conduction;
  v.push_back(variant("economy defaults", defaults));
  // Not a skip: a 3 % smaller time step, to show how far any perturbation moves a coarse run.
  auto noise = base;
  noise.solver.cfl = 0.97 * base.solver.cfl;
  v.push_back(variant("noise floor: cfl x0.97", noise));
  return v;
}

std::vector<SkipVariant> run_skip_study(std::vector<SkipVariant> variants, const OrthogonalRunner& runner) {
  if (variants.empty()) throw InvalidArgument("variants", "give at least the base spec");
  sph::validate(variants.front().spec);  // bad input is refused, not reported as every variant failing
  const OrthogonalRunner run = runner ? runner : [](const sph::OrthogonalSpec& s) { return sph::run_orthogonal(s); };
  // A variant identical to one already run (e.g. "economy defaults" = base when "auto" resolves
  // the same way) reuses that result instead of running again.
  std::map<std::string, sph::OrthogonalResult> done;
  for (auto& v : variants) {
    try {
      const std::string key = sph::canonical_json(v.spec) + std::to_string(v.spec.threads);
      auto it = done.find(key);
      if (it == done.end()) it = done.emplace(key, run(v.spec)).first;
      const auto& r = it->second;
      v.ok = true;
      v.wall_s = r.wall_s, v.steps = r.steps, v.particles = r.particles;
      v.fc_n_per_mm = r.fc_n_per_mm, v.ft_n_per_mm = r.ft_n_per_mm, v.chip_thickness_um = r.chip_thickness_um;
      v.frozen_fraction = r.frozen_fraction, v.stopped_early = r.stopped_early;
      v.cut_length_run_mm = r.cut_length_run_mm, v.conduction_on = r.conduction_on;
    } catch (const std::exception& e) {
      v.error = e.what();
    }
  }
  const auto& b = variants.front();
  auto rel = [](double a, double ref) { return ref != 0 ? (a - ref) / std::abs(ref) : 0.0; };
  for (auto& v : variants) {
    if (!v.ok || !b.ok) continue;
    // Work = particle-steps actually updated (held particles of the active zone cost ~nothing).
    auto work = [](const SkipVariant& x) { return double(x.steps) * x.particles * (1 - x.frozen_fraction); };
    v.speedup = work(b) / std::max(1.0, work(v));
    v.wall_speedup = v.wall_s > 0 && b.wall_s > 0 ? b.wall_s / v.wall_s : 0;
    v.fc_change = rel(v.fc_n_per_mm, b.fc_n_per_mm);
    v.ft_change = rel(v.ft_n_per_mm, b.ft_n_per_mm);
    v.hc_change = rel(v.chip_thickness_um, b.chip_thickness_um);
  }
  return variants;
}

double cutting_peclet_number(const sph::OrthogonalSpec& spec) {
  const sph::Material m = sph::resolve_material(spec);
  const double alpha = m.conductivity_w_per_m_k / (m.density_kg_m3 * m.cp_j_per_kg_k);
  return spec.speed_m_per_s * spec.feed_um * 1e-6 / alpha;
}

std::string skip_study_text(const std::vector<SkipVariant>& variants) {
  std::string out =
      "saving = updated particle-steps of the base / of the variant; wall = the wall-time ratio;\n"
      "cut = tool travel when the run ended (* = steady-stop); held = share of particle-steps held by the active zone\n";
  char buf[400];
  std::snprintf(buf, sizeof buf, "%-26s %9s %9s %8s %9s %9s %9s %8s %8s %8s %8s %8s %8s %6s %5s\n", "variant", "particles",
                "steps", "wall_s", "Fc_N/mm", "Ft_N/mm", "hc_um", "saving", "wall", "dFc", "dFt", "dhc", "cut_mm",
                "held", "cond");
  out += buf;
  for (const auto& v : variants) {
    if (!v.ok) {
      std::snprintf(buf, sizeof buf, "%-26s FAILED: %s\n", v.name.c_str(), v.error.c_str());
    } else {
      std::snprintf(buf, sizeof buf,
                    "%-26s %9ld %9ld %8.1f %9.2f %9.2f %9.2f %7.2fx %7.2fx %7.1f%% %7.1f%% %7.1f%% %7.3f%s %5.1f%% %5s\n",
                    v.name.c_str(), v.particles, v.steps, v.wall_s, v.fc_n_per_mm, v.ft_n_per_mm, v.chip_thickness_um,
                    v.speedup, v.wall_speedup, 100 * v.fc_change, 100 * v.ft_change, 100 * v.hc_change,
                    v.cut_length_run_mm, v.stopped_early ? "*" : " ", 100 * v.frozen_fraction,
                    v.conduction_on ? "on" : "off");
    }
    out += buf;
  }
  std::snprintf(buf, sizeof buf,
                "thermal Peclet number v h / alpha = %.1f physical, %.1f simulated; conduction \"auto\" computes it "
                "below %g (real)\n",
                cutting_peclet_number(variants.front().spec), sph::simulated_peclet_number(variants.front().spec),
                sph::kConductionPecletThreshold);
  out += buf;
  return out;
}

}  // namespace sphcut::study
