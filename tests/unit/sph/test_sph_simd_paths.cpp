// The pair loops run with the instruction set the CPU offers (generic, AVX2, AVX-512): the paths
// differ only in the order of the neighbour sums, so a plastically sheared block must evolve the
// same on each of them to round-off.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "core/sph/simd_level.hpp"
#include "core/sph/solver.hpp"
#include "sph_test_blocks.hpp"

using namespace sphcut::sph;

namespace {
struct Snapshot {
  std::vector<double> x, y, sxx, eps_p, t;  // by particle id
  double fx = 0;
};

// A Ti6Al4V block (fixed base, tool rows on top) sheared by the tool: plasticity, heating,
// conduction, renormalisation and artificial stress all act within 60 steps.
Snapshot shear_block(SimdLevel level, PairPrecision precision) {
  use_simd_level(level);
  const double dx = 5e-6;
  const Material mat = find_material("Ti6Al4V-Johnson");
  ParticleSet p;
  sphcut::sph::testing::add_block(p, 40, 3, dx, 0, 0, mat.density_kg_m3, ParticleKind::kFixed);
  sphcut::sph::testing::add_block(p, 40, 24, dx, 0, 3 * dx, mat.density_kg_m3, ParticleKind::kWorkpiece);
  sphcut::sph::testing::add_block(p, 40, 3, dx, 0, 27 * dx, mat.density_kg_m3, ParticleKind::kTool);
  SolverOptions opt;
  opt.threads = 1;
  opt.heat_conduction = true;
  opt.pair_precision = precision;
  Solver s(std::move(p), mat, opt, dx);
  s.set_tool_velocity(50.0, 0.0);
  for (int k = 0; k < 60; ++k) s.step();
  const ParticleSet& q = s.particles();
  Snapshot out;
  const std::size_t n = q.size();
  for (auto* v : {&out.x, &out.y, &out.sxx, &out.eps_p, &out.t}) v->resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto id = static_cast<std::size_t>(q.id[i]);
    out.x[id] = q.x_m[i];
    out.y[id] = q.y_m[i];
    out.sxx[id] = q.sxx_pa[i];
    out.eps_p[id] = q.eps_p[i];
    out.t[id] = q.temperature_k[i];
  }
  out.fx = s.tool_force_n_per_m().x();
  return out;
}

double max_rel_diff(const std::vector<double>& a, const std::vector<double>& b) {
  double scale = 0, diff = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    scale = std::max(scale, std::abs(a[i]));
    diff = std::max(diff, std::abs(a[i] - b[i]));
  }
  return scale > 0 ? diff / scale : diff;
}
}  // namespace

// Pair sums in double and in float: the same agreement, at each type's round-off (float 6e-8,
// double 1.1e-16; measured float: x 5e-11, sxx 1e-7, eps_p 7e-8, T 2e-9, fx 7e-10; double: x
// 1e-17, sxx 4e-14). Tolerances ~10-20x the measured values.
class SphSimdPaths : public ::testing::TestWithParam<PairPrecision> {};

TEST_P(SphSimdPaths, VectorPathsMatchTheGenericOneToRoundOff) {
  const PairPrecision precision = GetParam();
  const bool f32 = precision == PairPrecision::kFloat;
  const SimdLevel best = use_simd_level(SimdLevel::kAvx512);
  if (best == SimdLevel::kGeneric) GTEST_SKIP() << "this CPU offers only the generic path";
  const Snapshot ref = shear_block(SimdLevel::kGeneric, precision);
  ASSERT_GT(*std::max_element(ref.eps_p.begin(), ref.eps_p.end()), 1e-3) << "the block did not yield";
  for (int lv = static_cast<int>(SimdLevel::kAvx2); lv <= static_cast<int>(best); ++lv) {
    const Snapshot got = shear_block(static_cast<SimdLevel>(lv), precision);
    SCOPED_TRACE(simd_level_name(static_cast<SimdLevel>(lv)));
    std::printf("%s %s: max rel diff x %.2e y %.2e sxx %.2e eps_p %.2e T %.2e fx %.2e\n", f32 ? "float" : "double",
                simd_level_name(static_cast<SimdLevel>(lv)).c_str(), max_rel_diff(ref.x, got.x),
                max_rel_diff(ref.y, got.y), max_rel_diff(ref.sxx, got.sxx), max_rel_diff(ref.eps_p, got.eps_p),
                max_rel_diff(ref.t, got.t), std::abs(got.fx - ref.fx) / std::abs(ref.fx));
    EXPECT_LT(max_rel_diff(ref.x, got.x), f32 ? 1e-9 : 1e-12);
    EXPECT_LT(max_rel_diff(ref.y, got.y), f32 ? 1e-9 : 1e-12);
    EXPECT_LT(max_rel_diff(ref.sxx, got.sxx), f32 ? 1e-6 : 1e-7);
    EXPECT_LT(max_rel_diff(ref.eps_p, got.eps_p), f32 ? 1e-6 : 1e-7);
    EXPECT_LT(max_rel_diff(ref.t, got.t), f32 ? 3e-8 : 1e-9);
    EXPECT_NEAR(got.fx, ref.fx, (f32 ? 1e-8 : 1e-7) * std::abs(ref.fx));
  }
  use_simd_level(best);
}

INSTANTIATE_TEST_SUITE_P(PairPrecision, SphSimdPaths,
                         ::testing::Values(PairPrecision::kDouble, PairPrecision::kFloat),
                         [](const auto& info) { return info.param == PairPrecision::kFloat ? "float" : "double"; });
