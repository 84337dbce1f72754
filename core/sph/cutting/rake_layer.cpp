#include "core/sph/cutting/rake_layer.hpp"

#include <algorithm>
#include <cmath>

namespace sphcut::sph {

RakeLayerSampler::RakeLayerSampler(const ToolProfile& tool, const SceneLayout& layout,
                                   double tool_speed_m_per_s)
    : tool_(tool),
      feed_m_(layout.feed_m),
      bin_m_(layout.feed_m / 20),
      along_bin_m_(layout.feed_m / 4),
      contact_row_m_(std::max(layout.feed_m / 10, layout.dx_m)),
      speed_m_per_s_(tool_speed_m_per_s) {}

RakeLayerSampler::State& RakeLayerSampler::State::operator+=(const State& o) {
  for (int k = 0; k < kBins; ++k) {
    count[k] += o.count[k], eps_p[k] += o.eps_p[k], temperature_k[k] += o.temperature_k[k];
    shear_pa[k] += o.shear_pa[k], slip_m_per_s[k] += o.slip_m_per_s[k];
  }
  for (int b = 0; b < kAlongBins; ++b) {
    a_count[b] += o.a_count[b], a_pressure_pa[b] += o.a_pressure_pa[b], a_shear_pa[b] += o.a_shear_pa[b];
    a_temperature_k[b] += o.a_temperature_k[b], a_eps_p[b] += o.a_eps_p[b];
  }
  return *this;
}

void RakeLayerSampler::add(const ParticleSet& ps, const Eigen::Vector2d& origin, double time_s) {
  State s;
  s.time_s = time_s;
  const Eigen::Vector2d up = tool_.rake_direction();
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (ps.kind[i] != static_cast<std::uint8_t>(ParticleKind::kWorkpiece)) continue;
    const Eigen::Vector2d p(ps.x_m[i] - origin.x(), ps.y_m[i] - origin.y());
    if (std::abs(tool_.rake_plane_distance_m(p)) > 0.5 * feed_m_ + bin_m_) continue;  // cheap reject first
    const ToolDistance q = tool_.query(p);
    const double height = q.closest_m.dot(up);
    if (q.distance_m <= 0 || height < 0 || height >= kAlongBins * along_bin_m_) continue;
    if (tool_.face_of_normal(q.normal) != ToolFace::kRakeFace) continue;
    // Shear traction on the tool, t.S.n (the pressure has no share in it since t is normal to n).
    const Eigen::Vector2d n = q.normal;
    const double shear = up.x() * (ps.sxx_pa[i] * n.x() + ps.sxy_pa[i] * n.y()) +
                         up.y() * (ps.sxy_pa[i] * n.x() + ps.syy_pa[i] * n.y());
    if (q.distance_m < contact_row_m_) {
      const auto a = std::size_t(height / along_bin_m_);
      const double s_nn = n.x() * (ps.sxx_pa[i] * n.x() + ps.sxy_pa[i] * n.y()) +
                          n.y() * (ps.sxy_pa[i] * n.x() + ps.syy_pa[i] * n.y());
      s.a_count[a] += 1;
      s.a_pressure_pa[a] += ps.p_pa[i] - s_nn;
      s.a_shear_pa[a] += shear;
      s.a_temperature_k[a] += ps.temperature_k[i];
      s.a_eps_p[a] += ps.eps_p[i];
    }
    const auto k = std::size_t(q.distance_m / bin_m_);
    if (height < feed_m_ || height >= 2 * feed_m_ || k >= std::size_t(kBins)) continue;
    const Eigen::Vector2d v_rel(ps.vx_m_per_s[i] + speed_m_per_s_, ps.vy_m_per_s[i]);  // tool at (-V, 0)
    s.count[k] += 1;
    s.eps_p[k] += ps.eps_p[i];
    s.temperature_k[k] += ps.temperature_k[i];
    s.shear_pa[k] += shear;
    s.slip_m_per_s[k] += v_rel.dot(up);
  }
  states_.push_back(std::move(s));
}

RakeLayerProfile RakeLayerSampler::profile(double from_time_s) const {
  RakeLayerProfile r;
  r.band_from_um = feed_m_ * 1e6, r.band_to_um = 2 * feed_m_ * 1e6, r.bin_width_um = bin_m_ * 1e6;
  r.along_bin_um = along_bin_m_ * 1e6;
  State sum;
  std::vector<std::size_t> in_contact(kAlongBins, 0);  // states with the contact row there
  for (const State& s : states_) {
    if (s.time_s < from_time_s) continue;
    ++r.states;
    sum += s;
    for (int b = 0; b < kAlongBins; ++b) in_contact[b] += s.a_count[b] > 0;
  }
  for (int k = 0; k < kBins; ++k) {
    const double n = sum.count[k];
    if (n == 0) continue;
    r.distance_um.push_back((k + 0.5) * bin_m_ * 1e6);
    r.particles.push_back(n / double(r.states));
    r.eps_p.push_back(sum.eps_p[k] / n);
    r.temperature_k.push_back(sum.temperature_k[k] / n);
    r.shear_stress_mpa.push_back(sum.shear_pa[k] / n * 1e-6);
    r.slip_speed_m_per_s.push_back(sum.slip_m_per_s[k] / n);
  }
  for (int b = 0; b < kAlongBins; ++b) {
    const double n = sum.a_count[b];
    if (n == 0) continue;
    r.along_height_um.push_back((b + 0.5) * along_bin_m_ * 1e6);
    r.along_particles.push_back(n / double(r.states));
    r.along_pressure_mpa.push_back(sum.a_pressure_pa[b] / n * 1e-6);
    r.along_shear_stress_mpa.push_back(sum.a_shear_pa[b] / n * 1e-6);
    r.along_temperature_k.push_back(sum.a_temperature_k[b] / n);
    r.along_eps_p.push_back(sum.a_eps_p[b] / n);
    if (2 * in_contact[b] >= r.states) r.contact_height_um = (b + 1) * along_bin_m_ * 1e6;
  }
  return r;
}

}  // namespace sphcut::sph
