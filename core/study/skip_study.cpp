#include "core/study/skip_study.hpp"

#include <cmath>
#include <cstdio>

#include "core/common/error.hpp"
#include "core/sph/material.hpp"

namespace sphcut::study {

namespace {
SkipVariant variant(std::string name, const sph::OrthogonalSpec& spec) {
  SkipVariant v;
  v.name = std::move(name);
  v.spec = spec;
  return v;
}
}  // namespace

std::vector<SkipVariant> default_skip_variants(const sph::OrthogonalSpec& base) {
  std::vector<SkipVariant> v;
  v.push_back(variant("base", base));
  auto vel = base;
  vel.velocity_scale = 10;
  v.push_back(variant("velocity_scale=10", vel));
  auto mass = base;
  mass.mass_scale = 100;
  v.push_back(variant("mass_scale=100", mass));
  auto longer = base;
  // The auto length is max(10 feeds, 40 dx); twice that shows what auto-sizing saves.
  const double auto_mm = std::max(10 * base.feed_um, 40 * base.feed_um / base.particles_per_feed) * 1e-3;
  longer.cut_length_mm = 2 * auto_mm;
  v.push_back(variant("cut_length=2x auto", longer));
  auto heat = base;
  heat.solver.heat_conduction = !base.solver.heat_conduction;
  v.push_back(variant(base.solver.heat_conduction ? "conduction off" : "conduction on", heat));
  return v;
}

std::vector<SkipVariant> run_skip_study(std::vector<SkipVariant> variants, const OrthogonalRunner& runner) {
  if (variants.empty()) throw InvalidArgument("variants", "give at least the base spec");
  const OrthogonalRunner run = runner ? runner : [](const sph::OrthogonalSpec& s) { return sph::run_orthogonal(s); };
  for (auto& v : variants) {
    try {
      const auto r = run(v.spec);
      v.ok = true;
      v.wall_s = r.wall_s, v.steps = r.steps, v.particles = r.particles;
      v.fc_n_per_mm = r.fc_n_per_mm, v.ft_n_per_mm = r.ft_n_per_mm, v.chip_thickness_um = r.chip_thickness_um;
    } catch (const std::exception& e) {
      v.error = e.what();
    }
  }
  const auto& b = variants.front();
  auto rel = [](double a, double ref) { return ref != 0 ? (a - ref) / std::abs(ref) : 0.0; };
  for (auto& v : variants) {
    if (!v.ok || !b.ok) continue;
    v.speedup = double(b.steps) * b.particles / std::max(1.0, double(v.steps) * v.particles);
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
  std::string out = "saving = particle-steps of the base / of the variant; wall = the wall-time ratio\n";
  char buf[320];
  std::snprintf(buf, sizeof buf, "%-22s %9s %9s %8s %9s %9s %9s %8s %8s %8s %8s %8s\n", "variant", "particles", "steps",
                "wall_s", "Fc_N/mm", "Ft_N/mm", "hc_um", "saving", "wall", "dFc", "dFt", "dhc");
  out += buf;
  for (const auto& v : variants) {
    if (!v.ok) {
      std::snprintf(buf, sizeof buf, "%-22s FAILED: %s\n", v.name.c_str(), v.error.c_str());
    } else {
      std::snprintf(buf, sizeof buf, "%-22s %9ld %9ld %8.1f %9.2f %9.2f %9.2f %7.2fx %7.2fx %7.1f%% %7.1f%% %7.1f%%\n",
                    v.name.c_str(), v.particles, v.steps, v.wall_s, v.fc_n_per_mm, v.ft_n_per_mm,
                    v.chip_thickness_um, v.speedup, v.wall_speedup, 100 * v.fc_change, 100 * v.ft_change, 100 * v.hc_change);
    }
    out += buf;
  }
  std::snprintf(buf, sizeof buf, "thermal Peclet number v h / alpha = %.1f (conduction matters below ~10)\n",
                cutting_peclet_number(variants.front().spec));
  out += buf;
  return out;
}

}  // namespace sphcut::study
