#include "server/material_convert.hpp"

namespace sphcut::server {

sph::Material to_core_material(const v1::MaterialLaw& law) {
  sph::Material m{};
  m.name = law.name().empty() ? "custom" : law.name();
  m.jc.a_pa = law.jc_a_pa();
  m.jc.b_pa = law.jc_b_pa();
  m.jc.n = law.jc_n();
  m.jc.c = law.jc_c();
  m.jc.m = law.jc_m();
  m.jc.tm_k = law.melt_temperature_k();
  m.jc.tr_k = law.room_temperature_k();
  m.jc.eps_rate0_per_s = law.reference_strain_rate_per_s() > 0 ? law.reference_strain_rate_per_s() : 1.0;
  m.youngs_pa = law.youngs_pa();
  m.poisson = law.poisson();
  m.density_kg_m3 = law.density_kg_m3();
  m.cp_j_per_kg_k = law.cp_j_per_kg_k();
  m.conductivity_w_per_m_k = law.conductivity_w_per_m_k();
  m.taylor_quinney = law.taylor_quinney() > 0 ? law.taylor_quinney() : 0.9;
  if (law.has_tanh_softening()) {
    const auto& t = law.tanh_softening();
    m.jc.tanh = sph::TanhSoftening{true, t.a(), t.b(), t.c(), t.d()};
  }
  if (law.has_mie_gruneisen()) {
    m.mg_s = law.mie_gruneisen().hugoniot_s();
    m.mg_gamma0 = law.mie_gruneisen().gruneisen_gamma0();
    m.hugoniot_given = true;
  }
  return m;
}

v1::MaterialLaw to_proto_material(const sph::Material& m) {
  v1::MaterialLaw law;
  law.set_name(m.name);
  law.set_jc_a_pa(m.jc.a_pa);
  law.set_jc_b_pa(m.jc.b_pa);
  law.set_jc_n(m.jc.n);
  law.set_jc_c(m.jc.c);
  law.set_jc_m(m.jc.m);
  law.set_melt_temperature_k(m.jc.tm_k);
  law.set_room_temperature_k(m.jc.tr_k);
  law.set_reference_strain_rate_per_s(m.jc.eps_rate0_per_s);
  law.set_youngs_pa(m.youngs_pa);
  law.set_poisson(m.poisson);
  law.set_density_kg_m3(m.density_kg_m3);
  law.set_cp_j_per_kg_k(m.cp_j_per_kg_k);
  law.set_conductivity_w_per_m_k(m.conductivity_w_per_m_k);
  law.set_taylor_quinney(m.taylor_quinney);
  if (m.jc.tanh.enabled) {
    auto* t = law.mutable_tanh_softening();
    t->set_a(m.jc.tanh.a);
    t->set_b(m.jc.tanh.b);
    t->set_c(m.jc.tanh.c);
    t->set_d(m.jc.tanh.d);
  }
  if (m.hugoniot_given) {
    law.mutable_mie_gruneisen()->set_hugoniot_s(m.mg_s);
    law.mutable_mie_gruneisen()->set_gruneisen_gamma0(m.mg_gamma0);
  }
  return law;
}

}  // namespace sphcut::server
