// Material library and Johnson-Cook law.
#include <gtest/gtest.h>

#include <cmath>

#include "core/common/error.hpp"
#include "core/sph/material.hpp"

namespace sphcut::sph {
namespace {

TEST(MaterialLibrary, HoldsTheReferenceLaws) {
  const Material& al = find_material("Al6061-T6");
  EXPECT_DOUBLE_EQ(al.jc.a_pa, 324e6);
  EXPECT_DOUBLE_EQ(al.jc.b_pa, 114e6);
  EXPECT_DOUBLE_EQ(al.jc.n, 0.42);
  EXPECT_DOUBLE_EQ(al.youngs_pa, 69e9);
  const Material& ti = find_material("Ti6Al4V-Johnson");
  EXPECT_DOUBLE_EQ(ti.jc.a_pa, 862e6);
  EXPECT_DOUBLE_EQ(find_material("AA7075-T6").jc.c, 0.0);
  EXPECT_EQ(material_library().size(), 6u);
  for (const auto& m : material_library()) EXPECT_NO_THROW(validate(m)) << m.name;
}

TEST(MaterialLibrary, UnknownNameListsTheKnownOnes) {
  try {
    find_material("unobtainium");
    FAIL();
  } catch (const NotFound& e) {
    EXPECT_NE(std::string(e.what()).find("AISI1045"), std::string::npos);
  }
}

TEST(MaterialLibrary, ValidationNamesTheField) {
  Material m = find_material("OFHC-Cu");
  m.poisson = 0.6;
  try {
    validate(m);
    FAIL();
  } catch (const InvalidArgument& e) {
    EXPECT_EQ(e.field(), "poisson");
  }
  m = find_material("OFHC-Cu");
  m.jc.tm_k = 200;
  EXPECT_THROW(validate(m), InvalidArgument);
}

TEST(MaterialLibrary, ElasticConstantsAndWaveSpeed) {
  const Material& st = find_material("AISI1045");
  EXPECT_NEAR(st.shear_modulus_pa(), 205e9 / (2 * 1.29), 1.0);
  EXPECT_NEAR(st.bulk_modulus_pa(), 205e9 / (3 * (1 - 0.58)), 1.0);
  // steel longitudinal wave speed ~ 5.9 km/s
  EXPECT_NEAR(st.sound_speed_m_per_s(), 5900.0, 300.0);
}

TEST(JohnsonCook, FlowStressTerms) {
  const JohnsonCook jc = find_material("OFHC-Cu").jc;
  EXPECT_DOUBLE_EQ(jc_flow_stress_pa(jc, 0.0, 0.0, jc.tr_k), jc.a_pa);
  EXPECT_NEAR(jc_flow_stress_pa(jc, 0.5, 0.0, jc.tr_k), 90e6 + 292e6 * std::pow(0.5, 0.31), 1.0);
  EXPECT_NEAR(jc_flow_stress_pa(jc, 0.0, 1000.0, jc.tr_k), 90e6 * (1 + 0.025 * std::log(1000.0)), 1.0);
  const double t_half = 0.5 * (jc.tm_k + jc.tr_k);
  EXPECT_NEAR(jc_flow_stress_pa(jc, 0.0, 0.0, t_half), 90e6 * (1 - std::pow(0.5, 1.09)), 1.0);
  EXPECT_DOUBLE_EQ(jc_flow_stress_pa(jc, 0.2, 0.0, jc.tm_k + 10), 0.0);
}

}  // namespace
}  // namespace sphcut::sph
