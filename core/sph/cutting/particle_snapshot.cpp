#include "core/sph/cutting/particle_snapshot.hpp"

#include <cmath>

#include "core/common/error.hpp"

namespace sphcut::sph {

double von_mises_pa(double sxx, double syy, double szz, double sxy) {
  return std::sqrt(1.5 * (sxx * sxx + syy * syy + szz * szz + 2 * sxy * sxy));
}

std::vector<std::pair<std::string, std::vector<double>>> snapshot_fields(const ParticleSet& ps) {
  const std::size_t n = ps.size();
  std::vector<double> vm(n), kind(n), id(n);
  for (std::size_t i = 0; i < n; ++i) {
    vm[i] = von_mises_pa(ps.sxx_pa[i], ps.syy_pa[i], ps.szz_pa[i], ps.sxy_pa[i]);
    kind[i] = ps.kind[i];
    id[i] = ps.id[i];
  }
  return {{"vx", ps.vx_m_per_s},   {"vy", ps.vy_m_per_s}, {"sxx", ps.sxx_pa},         {"syy", ps.syy_pa},
          {"szz", ps.szz_pa},      {"sxy", ps.sxy_pa},    {"p", ps.p_pa},             {"von_mises", vm},
          {"eps_p", ps.eps_p},     {"eps_p_rate", ps.eps_p_rate_per_s},               {"T", ps.temperature_k},
          {"rho", ps.rho_kg_per_m3}, {"mass", ps.mass_kg_per_m}, {"kind", kind},      {"id", id}};
}

ParticleSet particles_from_snapshot(const io::Snapshot& s) {
  const std::size_t n = s.x_m.size();
  auto field = [&](const char* name) -> const std::vector<double>& {
    const auto it = s.fields.find(name);
    if (it == s.fields.end() || it->second.size() != n)
      throw InvalidArgument("restart", std::string("snapshot lacks field '") + name + "' of " + std::to_string(n) +
                                           " values");
    return it->second;
  };
  ParticleSet ps;
  ps.x_m = s.x_m;
  ps.y_m = s.y_m;
  if (s.y_m.size() != n) throw InvalidArgument("restart", "x and y differ in length");
  ps.vx_m_per_s = field("vx");
  ps.vy_m_per_s = field("vy");
  ps.sxx_pa = field("sxx");
  ps.syy_pa = field("syy");
  ps.szz_pa = field("szz");
  ps.sxy_pa = field("sxy");
  ps.p_pa = field("p");
  ps.eps_p = field("eps_p");
  ps.eps_p_rate_per_s = field("eps_p_rate");
  ps.temperature_k = field("T");
  ps.rho_kg_per_m3 = field("rho");
  ps.mass_kg_per_m = field("mass");
  const auto& kind = field("kind");
  const auto& id = field("id");
  ps.kind.resize(n);
  ps.id.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    ps.kind[i] = static_cast<std::uint8_t>(std::lround(kind[i]));
    ps.id[i] = static_cast<std::int32_t>(std::lround(id[i]));
  }
  return ps;
}

}  // namespace sphcut::sph
