#include "core/sph/cutting/stray_particles.hpp"

#include <algorithm>
#include <cmath>

namespace sphcut::sph {

double elastic_wave_particle_speed_m_per_s(double stress_pa, double density_kg_m3, double sound_speed_m_per_s) {
  return 2 * stress_pa / (density_kg_m3 * sound_speed_m_per_s);
}

StrayParticleGuard::StrayParticleGuard(const SceneLayout& s, double v, double factor, double support_m,
                                       double wave_speed_floor_m_per_s)
    : layout_(s) {
  const double v_max = std::max(factor * v, wave_speed_floor_m_per_s);
  v2_max_ = v_max * v_max;
  const double h = s.feed_m;
  x_lo_ = -20 * h;
  x_hi_ = s.workpiece_length_m + 20 * h;
  y_lo_ = -s.workpiece_height_m - 2 * h;
  y_hi_ = s.cut_length_m + 20 * h;
  pitch_m_ = std::max(3.0 * s.dx_m, 1.2 * support_m);  // beyond the kernel support: no interaction
}

std::size_t StrayParticleGuard::retire(ParticleSet& ps) {
  std::size_t now = 0;
  const std::size_t per_row = std::max<std::size_t>(1, std::size_t(layout_.workpiece_length_m / pitch_m_));
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (ps.kind[i] != static_cast<std::uint8_t>(ParticleKind::kWorkpiece)) continue;
    const double v2 = ps.vx_m_per_s[i] * ps.vx_m_per_s[i] + ps.vy_m_per_s[i] * ps.vy_m_per_s[i];
    const bool outside = ps.x_m[i] < x_lo_ || ps.x_m[i] > x_hi_ || ps.y_m[i] < y_lo_ || ps.y_m[i] > y_hi_;
    if (!(v2 > v2_max_ || outside || !std::isfinite(v2))) continue;
    const std::size_t slot = retired_++;
    ps.kind[i] = static_cast<std::uint8_t>(ParticleKind::kFixed);
    ps.x_m[i] = (double(slot % per_row) + 0.5) * pitch_m_;
    ps.y_m[i] = -layout_.workpiece_height_m - 2 * pitch_m_ - double(slot / per_row) * pitch_m_;
    ps.vx_m_per_s[i] = ps.vy_m_per_s[i] = 0;
    ps.sxx_pa[i] = ps.syy_pa[i] = ps.szz_pa[i] = ps.sxy_pa[i] = ps.p_pa[i] = 0;
    ++now;
  }
  return now;
}

}  // namespace sphcut::sph
