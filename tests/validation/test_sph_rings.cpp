// Colliding rubber rings (Gray, Monaghan & Swift 2001; shared/reference §4): two elastic rings
// (inner radius 3 cm, outer 4 cm, E = 1e7 Pa, nu = 0.4, rho = 1) approach each other; with the
// artificial stress they bounce apart without fragmenting. Checks: the rings' velocities reverse,
// no particle is left isolated (nearest neighbour > 1.6 dx) and no pair collapsed (< 0.4 dx).
// Measured (dx = 1 mm, 4392 particles, ~1 min of CPU): renormalise_min_det = 0.6 bounces cleanly
// (left ring -48 m/s after +241 m/s, nn 0.75..1.07 dx, ledger imbalance 3 %); so does renormalise
// off. The default 0.05 (and 0.3) corrects the outermost surface layer too and GAINS energy when
// the free surfaces collide (imbalance ~19 at 0.05): a known limit of the corrected form in
// surface-to-surface contact, traded against plate bending accuracy (see solver_options.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/sph/solver.hpp"
#include "tests/unit/sph/sph_test_blocks.hpp"

namespace sphcut::sph {
namespace {

constexpr double kInner = 0.03, kOuter = 0.04;

void add_ring(ParticleSet& p, double dx, double cx, double vx) {
  const int n = static_cast<int>(std::ceil(kOuter / dx));
  for (int j = -n; j <= n; ++j)
    for (int i = -n; i <= n; ++i) {
      const double x = (i + 0.5) * dx, y = (j + 0.5) * dx, r = std::hypot(x, y);
      if (r < kInner || r > kOuter) continue;
      p.x_m.push_back(cx + x);
      p.y_m.push_back(y);
      p.vx_m_per_s.push_back(vx);
      p.vy_m_per_s.push_back(0);
      p.mass_kg_per_m.push_back(dx * dx);
      p.rho_kg_per_m3.push_back(1.0);
      p.kind.push_back(0);
      p.id.push_back(static_cast<std::int32_t>(p.id.size()));
    }
}

void bounce(const SolverOptions& base, const char* label) {
  const double dx = 1e-3, e = 1e7, nu = 0.4;
  const Material mat = testing::elastic_material(e, nu, 1.0);
  const double c0 = std::sqrt(mat.bulk_modulus_pa());  // rho = 1
  const double v = 0.059 * c0;
  ParticleSet p;
  add_ring(p, dx, -kOuter - 2 * dx, v);
  const std::size_t half = p.size();
  add_ring(p, dx, kOuter + 2 * dx, -v);
  SolverOptions opt = base;
  opt.renormalise_min_det = 0.6;  // leave the outermost layer uncorrected: stable in contact
  Solver solver(std::move(p), mat, opt, dx);
  auto left_velocity = [&] {
    const ParticleSet& s = solver.particles();
    double m = 0, mv = 0;
    for (std::size_t i = 0; i < s.size(); ++i)
      if (static_cast<std::size_t>(s.id[i]) < half) {
        m += s.mass_kg_per_m[i];
        mv += s.mass_kg_per_m[i] * s.vx_m_per_s[i];
      }
    return mv / m;
  };
  // time for the rings to close the gap, squeeze and separate again (a few wall transits)
  const double t_end = 4.0 * kOuter / v;
  while (solver.time_s() < t_end && left_velocity() > -0.2 * v) solver.step();
  const ParticleSet& s = solver.particles();
  double nn_min = INFINITY, nn_max = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    double best = INFINITY;
    for (std::size_t j = 0; j < s.size(); ++j)
      if (j != i && std::abs(s.x_m[i] - s.x_m[j]) < 3 * dx)
        best = std::min(best, std::hypot(s.x_m[i] - s.x_m[j], s.y_m[i] - s.y_m[j]));
    nn_min = std::min(nn_min, best);
    nn_max = std::max(nn_max, best);
  }
  std::printf("rings (%s): %zu particles, t %.3e s (%ld steps), left ring vx %.1f m/s (start %.1f), "
              "nn min %.2f dx, max %.2f dx, energy imbalance %.2e\n",
              label, s.size(), solver.time_s(), solver.steps(), left_velocity(), v, nn_min / dx, nn_max / dx,
              solver.energy().imbalance);
  EXPECT_LT(left_velocity(), -0.2 * v);  // bounced
  EXPECT_GT(nn_min, 0.4 * dx);
  EXPECT_LT(nn_max, 1.6 * dx);
  EXPECT_LT(solver.energy().imbalance, 0.05);
}

TEST(SphRings, BounceApartWithoutFragmenting) { bounce(SolverOptions{}, "Gray-Monaghan eps 0.3"); }

// The closing-pairs artificial stress at the eps the plate needs (test_sph_plate.cpp).
TEST(SphRings, ClosingPairsArtificialStressBounceApartWithoutFragmenting) {
  SolverOptions opt;
  opt.artificial_stress_form = ArtificialStressForm::kClosingPairs;
  opt.artificial_stress_eps = 1.0;
  bounce(opt, "closing pairs eps 1");
}

}  // namespace
}  // namespace sphcut::sph
