#include <gtest/gtest.h>

#include <cmath>

#include "core/common/error.hpp"
#include "core/study/stability_classifier.hpp"

using namespace sphcut;
using namespace sphcut::study;

namespace {
constexpr double kDx = 1e-5, kRho0 = 2800;

// A healthy 20 x 10 lattice in the box [0, 2e-4] x [-1e-4, 0], at rest, at reference density.
sph::ParticleSet lattice() {
  sph::ParticleSet p;
  for (int j = 0; j < 10; ++j)
    for (int i = 0; i < 20; ++i) {
      p.x_m.push_back((i + 0.5) * kDx);
      p.y_m.push_back(-(j + 0.5) * kDx);
      p.vx_m_per_s.push_back(1.0);
      p.vy_m_per_s.push_back(0.0);
      p.mass_kg_per_m.push_back(kRho0 * kDx * kDx);
      p.rho_kg_per_m3.push_back(kRho0);
      for (auto* f : {&p.p_pa, &p.sxx_pa, &p.sxy_pa, &p.syy_pa, &p.szz_pa, &p.eps_p, &p.eps_p_rate_per_s})
        f->push_back(0.0);
      p.temperature_k.push_back(293);
      p.kind.push_back(static_cast<std::uint8_t>(sph::ParticleKind::kWorkpiece));
      p.id.push_back(int(p.id.size()));
    }
  return p;
}

// Tool speed 10 m/s, c0 5000 m/s: speed bound 100 + 500 = 600 m/s; margin 5 dx.
StabilityLimits limits() { return stability_limits(0, 2e-4, -1e-4, 0, 5 * kDx, 10, 5000, kRho0, kDx); }

// A round tool of radius 3 dx centred above the lattice's right end.
double round_tool(double x, double y) { return std::hypot(x - 2e-4, y - 0.0) - 3 * kDx; }
}  // namespace

TEST(StabilityClassifier, UsualLimitsFollowTheDocumentedRule) {
  const auto l = limits();
  EXPECT_DOUBLE_EQ(l.max_speed_m_per_s, 600);
  EXPECT_DOUBLE_EQ(l.min_density_ratio, 0.5);
  EXPECT_DOUBLE_EQ(l.max_density_ratio, 2.0);
  EXPECT_DOUBLE_EQ(l.max_penetration_fraction, 0.5);
}

TEST(StabilityClassifier, HealthyLatticeFinishes) {
  const auto r = classify_state(lattice(), limits());
  EXPECT_EQ(r.verdict, Verdict::kFinished);
  EXPECT_TRUE(r.reasons.empty());
  EXPECT_DOUBLE_EQ(r.max_speed_m_per_s, 1.0);
  EXPECT_DOUBLE_EQ(r.min_density_ratio, 1.0);
  EXPECT_DOUBLE_EQ(r.max_box_excursion_m, 0.0);
}

TEST(StabilityClassifier, NonFiniteFieldWinsOverBlowUp) {
  auto p = lattice();
  p.sxy_pa[7] = NAN;
  p.x_m[8] = 1.0;  // far away as well
  const auto r = classify_state(p, limits());
  EXPECT_EQ(r.verdict, Verdict::kNonFinite);
  EXPECT_EQ(r.non_finite_particles, 1u);
}

TEST(StabilityClassifier, ParticleBeyondTheBoxMarginIsBlownUpButWithinIsNot) {
  auto p = lattice();
  p.y_m[3] = 4.9 * kDx;  // chip particle above the surface, inside the margin
  EXPECT_EQ(classify_state(p, limits()).verdict, Verdict::kFinished);
  p.y_m[3] = 5.1 * kDx;
  const auto r = classify_state(p, limits());
  EXPECT_EQ(r.verdict, Verdict::kBlownUp);
  EXPECT_EQ(r.outside_box, 1u);
  EXPECT_NEAR(r.max_box_excursion_m, 5.1 * kDx, 1e-15);
}

TEST(StabilityClassifier, SpeedBound) {
  auto p = lattice();
  p.vy_m_per_s[11] = 599;
  EXPECT_EQ(classify_state(p, limits()).verdict, Verdict::kFinished);
  p.vx_m_per_s[11] = 0, p.vy_m_per_s[11] = 601;
  const auto r = classify_state(p, limits());
  EXPECT_EQ(r.verdict, Verdict::kBlownUp);
  EXPECT_EQ(r.too_fast, 1u);
}

TEST(StabilityClassifier, DensityRatioOutsideHalfToTwo) {
  auto p = lattice();
  p.rho_kg_per_m3[0] = 0.51 * kRho0;
  p.rho_kg_per_m3[1] = 1.99 * kRho0;
  EXPECT_EQ(classify_state(p, limits()).verdict, Verdict::kFinished);
  p.rho_kg_per_m3[1] = 2.01 * kRho0;
  auto r = classify_state(p, limits());
  EXPECT_EQ(r.verdict, Verdict::kBlownUp);
  EXPECT_EQ(r.density_out, 1u);
  EXPECT_NEAR(r.max_density_ratio, 2.01, 1e-12);
  // Tool particles carry their own density: never judged by it.
  p.kind[1] = static_cast<std::uint8_t>(sph::ParticleKind::kTool);
  EXPECT_EQ(classify_state(p, limits()).verdict, Verdict::kFinished);
}

TEST(StabilityClassifier, PenetrationIntoTheToolBeyondHalfASpacing) {
  auto p = lattice();
  // Lattice particles nearest the tool centre (2e-4, 0) are at distance ~0.7 dx: 2.3 dx deep.
  auto r = classify_state(p, limits(), round_tool);
  EXPECT_EQ(r.verdict, Verdict::kBlownUp);
  EXPECT_GT(r.penetrating, 0u);
  EXPECT_NEAR(r.max_penetration_dx, 3 - std::hypot(0.5, 0.5), 1e-9);
  // Move the particles out of the tool except one 0.4 dx deep: allowed.
  auto q = lattice();
  for (std::size_t i = 0; i < q.size(); ++i)
    if (round_tool(q.x_m[i], q.y_m[i]) < 0) q.x_m[i] -= 4 * kDx;
  q.x_m[0] = 2e-4 - 2.6 * kDx, q.y_m[0] = 0;
  r = classify_state(q, limits(), round_tool);
  EXPECT_EQ(r.verdict, Verdict::kFinished) << (r.reasons.empty() ? "" : r.reasons[0]);
  EXPECT_NEAR(r.max_penetration_dx, 0.4, 1e-9);
}

TEST(StabilityClassifier, RejectsBadLimitsNamingTheField) {
  auto l = limits();
  l.min_density_ratio = 1.5;
  try {
    classify_state(lattice(), l);
    FAIL();
  } catch (const InvalidArgument& e) {
    EXPECT_EQ(e.field(), "min_density_ratio");
  }
}
