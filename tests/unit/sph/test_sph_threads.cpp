// Thread-count independence of the solver's parallel parts: the neighbour grid built by 1, 2 or
// 3 threads, sums by chunks (chunked_sums), the time-balanced pass split (BalancedBlocks), and the
// standard cutting scene stepped on 1 and 2 threads, which must agree to the bit (state, tool
// force and energy ledger).
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>
#include <vector>

#include "core/common/error.hpp"
#include "core/sph/balanced_blocks.hpp"
#include "core/sph/chunked_sums.hpp"
#include "core/sph/neighbour_grid.hpp"
#include "tests/bench/cutting_bench_scene.hpp"

using namespace sphcut::sph;

namespace {
bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// A jittered plate with a raised strip and repeated x values (ties for the stable in-cell sort).
void scattered_points(std::size_t n, std::vector<double>& x, std::vector<double>& y) {
  x.resize(n);
  y.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double col = double(i % 97), row = double(i / 97);
    x[i] = 1e-5 * (col + 0.3 * std::sin(13.0 * double(i)));
    y[i] = 1e-5 * (row + 0.3 * std::cos(7.0 * double(i))) + (col > 80 ? 2e-4 : 0.0);
    if (i % 11 == 0 && i > 0) x[i] = x[i - 1];
  }
}
}  // namespace

TEST(NeighbourGrid, BuildGivesTheSameOrderAndRowsForAnyThreadCount) {
  std::vector<double> x, y;
  scattered_points(6000, x, y);
  const double support = 2.6e-5;
  NeighbourGrid serial;
  serial.build(x.data(), y.data(), x.size(), support, 1);
  for (int threads : {2, 3}) {
    NeighbourGrid g;
    g.build(x.data(), y.data(), x.size(), support, threads);
    ASSERT_EQ(g.cells_x(), serial.cells_x());
    ASSERT_EQ(g.cells_y(), serial.cells_y());
    EXPECT_TRUE(same_bits(g.centre_x_m(), serial.centre_x_m()));
    ASSERT_EQ(g.order(), serial.order()) << threads << " threads";
    for (std::size_t i = 0; i < x.size(); ++i) {
      IndexRange a[3], b[3];
      g.rows(i, a);
      serial.rows(i, b);
      for (int k = 0; k < 3; ++k) {
        ASSERT_EQ(a[k].begin, b[k].begin);
        ASSERT_EQ(a[k].end, b[k].end);
      }
    }
  }
  // Sorted by cell (row-major), and by x inside a cell.
  const auto& order = serial.order();
  double x_lo = INFINITY, y_lo = INFINITY;
  for (std::size_t i = 0; i < x.size(); ++i) x_lo = std::min(x_lo, x[i]), y_lo = std::min(y_lo, y[i]);
  auto cell = [&](std::int32_t i) {
    const auto cx = std::min<long>(long((x[i] - x_lo) / support), serial.cells_x() - 1);
    const auto cy = std::min<long>(long((y[i] - y_lo) / support), serial.cells_y() - 1);
    return cy * serial.cells_x() + cx;
  };
  for (std::size_t k = 1; k < order.size(); ++k) {
    ASSERT_LE(cell(order[k - 1]), cell(order[k])) << k;
    if (cell(order[k - 1]) == cell(order[k])) {
      ASSERT_LE(x[order[k - 1]], x[order[k]]) << k;
      if (x[order[k - 1]] == x[order[k]]) {
        ASSERT_LT(order[k - 1], order[k]) << "stable for ties, " << k;
      }
    }
  }
}

TEST(NeighbourGrid, MovedRangeHoldsEveryChangedPlaceAndTheRangedReorderEqualsTheFullOne) {
  std::vector<double> x, y;
  scattered_points(6000, x, y);
  const double support = 2.6e-5;
  std::vector<double> scratch;
  auto full_order = [](std::vector<double> v, const std::vector<std::int32_t>& order) {
    std::vector<double> out(v.size());
    for (std::size_t k = 0; k < v.size(); ++k) out[k] = v[order[k]];
    return out;
  };
  for (int threads : {1, 2, 3}) {
    NeighbourGrid g;
    g.build(x.data(), y.data(), x.size(), support, threads);
    auto xs = x, ys = y;  // sorted once: the next build of the same points changes nothing
    apply_order(xs, g.order(), scratch, 0, xs.size());
    apply_order(ys, g.order(), scratch, 0, ys.size());
    ASSERT_EQ(xs, full_order(x, g.order()));
    g.build(xs.data(), ys.data(), xs.size(), support, threads);
    EXPECT_EQ(g.moved_range(), std::make_pair(std::size_t(0), std::size_t(0))) << threads << " threads";
    // Two particles move one cell up, one slides past its in-cell neighbour in x.
    ys[1500] += support;
    ys[4200] += support;
    std::swap(xs[3000], xs[3001]);
    g.build(xs.data(), ys.data(), xs.size(), support, threads);
    const auto& order = g.order();
    std::size_t first = xs.size(), last = 0;
    for (std::size_t k = 0; k < order.size(); ++k)
      if (order[k] != std::int32_t(k)) first = std::min(first, k), last = k + 1;
    ASSERT_LT(first, last);
    EXPECT_EQ(g.moved_range(), std::make_pair(first, last)) << threads << " threads";
    EXPECT_LT(last - first, xs.size() / 2);  // a local change, a local range
    const auto expected = full_order(xs, order);
    apply_order(xs, order, scratch, first, last);
    EXPECT_EQ(xs, expected) << threads << " threads";
  }
}

TEST(NeighbourGrid, ParallelBuildStillRejectsNonFinitePositions) {
  std::vector<double> x, y;
  scattered_points(5000, x, y);
  y[4321] = NAN;
  NeighbourGrid g;
  EXPECT_THROW(g.build(x.data(), y.data(), x.size(), 2.6e-5, 2), sphcut::NumericalFailure);
  y[4321] = 1.0;  // a particle 1 m away: a grid of ~1e10 cells
  EXPECT_THROW(g.build(x.data(), y.data(), x.size(), 2.6e-5, 2), sphcut::NumericalFailure);
}

TEST(ChunkedSums, SameBitsForAnyThreadCountAndTheChunkOrderSum) {
  // Terms of very different size, so that another summation order changes the rounding.
  const std::size_t n = 10007;
  std::vector<double> v(n);
  for (std::size_t i = 0; i < n; ++i) v[i] = (i % 3 == 0 ? 1e16 : 1.0) * std::sin(double(i)) + 0.1 * double(i % 7);
  auto run = [&](int threads) {
    std::vector<double> scratch;
    return chunked_sums<2>(n, threads, scratch, [&](std::size_t a0, std::size_t a1, double* s) {
      for (std::size_t a = a0; a < a1; ++a) {
        s[0] += v[a];
        s[1] += v[a] * v[a];
      }
    });
  };
  // The reference: sums of kSumChunk-long runs, added in order.
  double ref0 = 0, ref1 = 0;
  for (std::size_t c = 0; c < n; c += kSumChunk) {
    double s0 = 0, s1 = 0;
    for (std::size_t a = c; a < std::min(n, c + kSumChunk); ++a) s0 += v[a], s1 += v[a] * v[a];
    ref0 += s0;
    ref1 += s1;
  }
  for (int threads : {1, 2, 3}) {
    const auto s = run(threads);
    EXPECT_TRUE(same_bits(s[0], ref0)) << threads << " threads: " << s[0] << " vs " << ref0;
    EXPECT_TRUE(same_bits(s[1], ref1)) << threads << " threads";
  }
}

TEST(BalancedBlocks, CoversEveryParticleOnceAndGivesTheSlowerBlockFewerParticles) {
  const std::size_t n = 4000;
  BalancedBlocks split;
  std::vector<std::atomic<int>> seen(n);
  std::vector<double> sink(n, 0.0);
  for (int call = 0; call < 30; ++call) {
    for (auto& s : seen) s = 0;
    split.run(n, 2, [&](std::size_t a0, std::size_t a1) {
      for (std::size_t a = a0; a < a1; ++a) {
        ++seen[a];
        // The first quarter costs ~10x more per particle (like the tool particles' neighbours).
        const int work = a < n / 4 ? 2000 : 200;
        double acc = double(a);
        for (int k = 0; k < work; ++k) acc = std::sqrt(acc + 1.0);
        sink[a] = acc;
      }
    });
    for (std::size_t a = 0; a < n; ++a) ASSERT_EQ(seen[a].load(), 1) << "particle " << a << ", call " << call;
  }
  ASSERT_EQ(split.shares().size(), 2u);
  // Costs 1000 x 10 + 3000 x 1: equal times put the split near particle 650 (share 0.16); thread 0
  // holds the expensive quarter, so its share must have dropped well below one half.
  EXPECT_LT(split.shares()[0], 0.42);
  EXPECT_NEAR(split.shares()[0] + split.shares()[1], 1.0, 1e-12);
  // One thread: a single call over everything.
  BalancedBlocks one;
  int calls = 0;
  one.run(n, 1, [&](std::size_t a0, std::size_t a1) {
    ++calls;
    EXPECT_EQ(a0, 0u);
    EXPECT_EQ(a1, n);
  });
  EXPECT_EQ(calls, 1);
}

namespace {
void expect_same_state(const Solver& a, const Solver& b, const char* what) {
  const ParticleSet &p = a.particles(), &q = b.particles();
  ASSERT_EQ(p.size(), q.size());
  ASSERT_EQ(p.id, q.id) << what;
  const std::vector<double> ParticleSet::*fields[] = {
      &ParticleSet::x_m,    &ParticleSet::y_m,    &ParticleSet::vx_m_per_s, &ParticleSet::vy_m_per_s,
      &ParticleSet::rho_kg_per_m3, &ParticleSet::sxx_pa, &ParticleSet::syy_pa, &ParticleSet::sxy_pa,
      &ParticleSet::szz_pa, &ParticleSet::eps_p, &ParticleSet::temperature_k, &ParticleSet::p_pa};
  for (auto f : fields)
    for (std::size_t i = 0; i < p.size(); ++i)
      ASSERT_TRUE(same_bits((p.*f)[i], (q.*f)[i])) << what << ": particle " << i;
  EXPECT_TRUE(same_bits(a.tool_force_n_per_m().x(), b.tool_force_n_per_m().x())) << what;
  EXPECT_TRUE(same_bits(a.tool_force_n_per_m().y(), b.tool_force_n_per_m().y())) << what;
  EXPECT_TRUE(same_bits(a.time_s(), b.time_s())) << what;
  const EnergyLedger e = a.energy(), f = b.energy();
  EXPECT_TRUE(same_bits(e.kinetic_j_per_m, f.kinetic_j_per_m)) << what;
  EXPECT_TRUE(same_bits(e.elastic_j_per_m, f.elastic_j_per_m)) << what;
  EXPECT_TRUE(same_bits(e.plastic_j_per_m, f.plastic_j_per_m)) << what;
  EXPECT_TRUE(same_bits(e.return_mapping_j_per_m, f.return_mapping_j_per_m)) << what;
  EXPECT_TRUE(same_bits(e.estimate_j_per_m, f.estimate_j_per_m)) << what;
  EXPECT_TRUE(same_bits(e.artificial_j_per_m, f.artificial_j_per_m)) << what;
  EXPECT_TRUE(same_bits(e.contact_j_per_m, f.contact_j_per_m)) << what;
  EXPECT_TRUE(same_bits(e.external_work_j_per_m, f.external_work_j_per_m)) << what;
}
}  // namespace

TEST(SolverThreads, TheCuttingBenchmarkSceneGivesTheSameBitsOnOneAndTwoThreads) {
  struct Case {
    bool penalty;
    PairPrecision precision;
    bool fused;  // SolverOptions::fused_renormalisation
    const char* what;
    double skin = 0;  // SolverOptions::neighbour_skin
  };
  for (const Case c : {Case{false, PairPrecision::kDouble, false, "tool particles, double"},
                       Case{true, PairPrecision::kDouble, false, "penalty, double"},
                       Case{false, PairPrecision::kFloat, false, "tool particles, float"},
                       Case{false, PairPrecision::kDouble, true, "tool particles, double, fused renormalisation"},
                       Case{false, PairPrecision::kFloat, true, "tool particles, float, fused renormalisation"},
                       Case{false, PairPrecision::kDouble, false, "tool particles, double, skin 0.02", 0.02},
                       Case{false, PairPrecision::kFloat, true, "tool particles, float, fused, skin 0.02", 0.02}}) {
    SolverOptions opts;
    opts.fused_renormalisation = c.fused;
    opts.neighbour_skin = c.skin;
    Solver one = sphcut::bench::make_cutting_bench_solver(1, c.penalty, c.precision, opts);
    Solver two = sphcut::bench::make_cutting_bench_solver(2, c.penalty, c.precision, opts);
    ASSERT_GE(two.particles().size(), 4096u) << "below 2 x 2048 particles the solver runs one thread";
    // The penalty tool reaches the material only after ~1000 steps of this scene.
    const int steps = c.penalty ? 1400 : 40;
    for (int i = 0; i < steps; ++i) {
      one.step();
      two.step();
    }
    expect_same_state(one, two, c.what);
    // The cut is under way: the tool pushes (a vacuous comparison of resting states proves little).
    EXPECT_GT(std::abs(one.tool_force_n_per_m().x()), 1e3) << c.what;
    EXPECT_GT(one.energy().plastic_j_per_m, 0.0) << c.what;
  }
}
