#include "core/study/characterisation.hpp"

#include <chrono>
#include <cstdio>
#include <set>

#include "core/common/error.hpp"

namespace sphcut::study {

sph::OrthogonalSpec seed_characterisation_spec() {
  sph::OrthogonalSpec s;
  s.material_name = "AA7075-T6";
  s.rake_deg = 0;
  s.clearance_deg = 7;
  s.edge_radius_um = 20;
  s.speed_m_per_s = 10;
  s.feed_um = 50;
  return s;
}

CharacterisationTiming time_characterisation(const sph::OrthogonalSpec& base, const std::vector<double>& feeds_um,
                                             const OrthogonalRunner& runner) {
  if (std::set<double>(feeds_um.begin(), feeds_um.end()).size() < 2)
    throw InvalidArgument("feeds_um", "needs at least two distinct feeds");
  const OrthogonalRunner run = runner ? runner : [](const sph::OrthogonalSpec& s) { return sph::run_orthogonal(s); };
  const auto t0 = std::chrono::steady_clock::now();
  CharacterisationTiming t;
  std::vector<coeff::OrthogonalSample> samples;
  for (double f : feeds_um) {
    auto s = base;
    s.feed_um = f;
    t.runs.push_back({f, run(s)});
    const auto& r = t.runs.back().result;
    // Forces are per mm of width, so width 1 mm gives them in N.
    samples.push_back({f * 1e-3, r.fc_n_per_mm, r.ft_n_per_mm, r.chip_thickness_um * 1e-3});
  }
  t.fit = coeff::fit_orthogonal(samples, 1.0, base.rake_deg);
  t.total_wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return t;
}

std::string characterisation_text(const CharacterisationTiming& t) {
  std::string out;
  char buf[256];
  std::snprintf(buf, sizeof buf, "%8s %9s %8s %8s %9s %9s %9s\n", "feed_um", "particles", "steps", "wall_s", "Fc_N/mm",
                "Ft_N/mm", "hc_um");
  out += buf;
  for (const auto& r : t.runs) {
    std::snprintf(buf, sizeof buf, "%8.1f %9ld %8ld %8.1f %9.2f %9.2f %9.2f\n", r.feed_um, r.result.particles,
                  r.result.steps, r.result.wall_s, r.result.fc_n_per_mm, r.result.ft_n_per_mm,
                  r.result.chip_thickness_um);
    out += buf;
  }
  const auto& f = t.fit;
  std::snprintf(buf, sizeof buf,
                "fit: Kte %.2f N/mm, Kre %.2f N/mm, Ktc %.1f N/mm2, Kfc %.1f N/mm2; phi_c %.2f deg, tau_s %.1f MPa, "
                "beta_a %.2f deg\n",
                f.kte_n_per_mm, f.kre_n_per_mm, f.ktc_n_per_mm2, f.kfc_n_per_mm2, f.shear_angle_deg,
                f.shear_stress_mpa, f.friction_angle_deg);
  out += buf;
  std::snprintf(buf, sizeof buf, "total wall time %.1f s (seed reference: Kte 15, Kre 29, phi_c 33.7, tau_s 375, beta_a 38.7)\n",
                t.total_wall_s);
  out += buf;
  return out;
}

}  // namespace sphcut::study
