#include "core/study/stability_classifier.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/common/error.hpp"

namespace sphcut::study {

std::string to_string(Verdict v) {
  switch (v) {
    case Verdict::kFinished: return "finished";
    case Verdict::kNonFinite: return "non-finite";
    case Verdict::kBlownUp: return "blown-up";
  }
  return "?";
}

StabilityLimits stability_limits(double box_x_min_m, double box_x_max_m, double box_y_min_m, double box_y_max_m,
                                 double box_margin_m, double tool_speed_m_per_s, double c0_m_per_s,
                                 double rho0_kg_per_m3, double dx_m) {
  StabilityLimits l;
  l.box_x_min_m = box_x_min_m, l.box_x_max_m = box_x_max_m;
  l.box_y_min_m = box_y_min_m, l.box_y_max_m = box_y_max_m;
  l.box_margin_m = box_margin_m;
  l.max_speed_m_per_s = 10 * std::abs(tool_speed_m_per_s) + 0.1 * c0_m_per_s;
  l.rho0_kg_per_m3 = rho0_kg_per_m3;
  l.dx_m = dx_m;
  return l;
}

namespace {
void validate(const StabilityLimits& l) {
  if (!(l.box_x_max_m > l.box_x_min_m)) throw InvalidArgument("box_x_max_m", "must exceed box_x_min_m");
  if (!(l.box_y_max_m > l.box_y_min_m)) throw InvalidArgument("box_y_max_m", "must exceed box_y_min_m");
  require_non_negative("box_margin_m", l.box_margin_m);
  require_positive("max_speed_m_per_s", l.max_speed_m_per_s);
  require_positive("rho0_kg_per_m3", l.rho0_kg_per_m3);
  require_in_open_range("min_density_ratio", l.min_density_ratio, 0.0, 1.0);
  if (!(l.max_density_ratio > 1.0)) throw InvalidArgument("max_density_ratio", "must be > 1");
  require_positive("dx_m", l.dx_m);
  require_non_negative("max_penetration_fraction", l.max_penetration_fraction);
}

bool finite_particle(const sph::ParticleSet& p, std::size_t i) {
  return std::isfinite(p.x_m[i]) && std::isfinite(p.y_m[i]) && std::isfinite(p.vx_m_per_s[i]) &&
         std::isfinite(p.vy_m_per_s[i]) && std::isfinite(p.rho_kg_per_m3[i]) && std::isfinite(p.p_pa[i]) &&
         std::isfinite(p.sxx_pa[i]) && std::isfinite(p.sxy_pa[i]) && std::isfinite(p.syy_pa[i]) &&
         std::isfinite(p.szz_pa[i]) && std::isfinite(p.temperature_k[i]);
}
}  // namespace

StabilityReport classify_state(const sph::ParticleSet& p, const StabilityLimits& l,
                               const ToolDistanceFn& tool_distance_m) {
  validate(l);
  StabilityReport r;
  r.min_density_ratio = INFINITY;
  r.max_density_ratio = 0;
  const auto tool_kind = static_cast<std::uint8_t>(sph::ParticleKind::kTool);
  const auto work_kind = static_cast<std::uint8_t>(sph::ParticleKind::kWorkpiece);
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!finite_particle(p, i)) {
      ++r.non_finite_particles;
      continue;
    }
    if (p.kind[i] == tool_kind) continue;
    const double ex = std::max({l.box_x_min_m - p.x_m[i], p.x_m[i] - l.box_x_max_m, 0.0});
    const double ey = std::max({l.box_y_min_m - p.y_m[i], p.y_m[i] - l.box_y_max_m, 0.0});
    const double excursion = std::hypot(ex, ey);
    r.max_box_excursion_m = std::max(r.max_box_excursion_m, excursion);
    if (excursion > l.box_margin_m) ++r.outside_box;
    const double speed = std::hypot(p.vx_m_per_s[i], p.vy_m_per_s[i]);
    r.max_speed_m_per_s = std::max(r.max_speed_m_per_s, speed);
    if (speed > l.max_speed_m_per_s) ++r.too_fast;
    if (p.kind[i] != work_kind) continue;
    const double ratio = p.rho_kg_per_m3[i] / l.rho0_kg_per_m3;
    r.min_density_ratio = std::min(r.min_density_ratio, ratio);
    r.max_density_ratio = std::max(r.max_density_ratio, ratio);
    if (ratio < l.min_density_ratio || ratio > l.max_density_ratio) ++r.density_out;
    if (tool_distance_m) {
      const double depth_dx = -tool_distance_m(p.x_m[i], p.y_m[i]) / l.dx_m;
      r.max_penetration_dx = std::max(r.max_penetration_dx, depth_dx);
      if (depth_dx > l.max_penetration_fraction) ++r.penetrating;
    }
  }
  if (!std::isfinite(r.min_density_ratio)) r.min_density_ratio = 0;
  char buf[200];
  if (r.non_finite_particles > 0) {
    r.verdict = Verdict::kNonFinite;
    std::snprintf(buf, sizeof buf, "%zu particles with non-finite fields", r.non_finite_particles);
    r.reasons.push_back(buf);
    return r;
  }
  if (r.outside_box) {
    std::snprintf(buf, sizeof buf, "%zu particles outside the domain box by > %.3g um (worst %.3g um)", r.outside_box,
                  l.box_margin_m * 1e6, r.max_box_excursion_m * 1e6);
    r.reasons.push_back(buf);
  }
  if (r.too_fast) {
    std::snprintf(buf, sizeof buf, "%zu particles faster than %.4g m/s (max %.4g)", r.too_fast, l.max_speed_m_per_s,
                  r.max_speed_m_per_s);
    r.reasons.push_back(buf);
  }
  if (r.density_out) {
    std::snprintf(buf, sizeof buf, "%zu particles with rho/rho0 outside [%.2g, %.2g] (range %.3g..%.3g)",
                  r.density_out, l.min_density_ratio, l.max_density_ratio, r.min_density_ratio, r.max_density_ratio);
    r.reasons.push_back(buf);
  }
  if (r.penetrating) {
    std::snprintf(buf, sizeof buf, "%zu particles inside the tool deeper than %.2g dx (max %.3g dx)", r.penetrating,
                  l.max_penetration_fraction, r.max_penetration_dx);
    r.reasons.push_back(buf);
  }
  if (!r.reasons.empty()) r.verdict = Verdict::kBlownUp;
  return r;
}

}  // namespace sphcut::study
