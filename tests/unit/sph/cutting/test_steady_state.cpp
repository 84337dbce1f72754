// Steady-window detection and batch-means error bars on synthetic signals with known answers.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "core/sph/cutting/steady_state.hpp"

using namespace sphcut::sph;

TEST(SteadyState, FindsTheWindowAfterAnExponentialTransient) {
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0, 2.0);
  const int n = 4000;
  const double tau = 300, f0 = 100;  // samples, N/mm
  std::vector<double> f(n);
  for (int i = 0; i < n; ++i) f[i] = f0 * (1 - std::exp(-i / tau)) + noise(rng);
  const auto w = find_steady_window(f);
  ASSERT_TRUE(w.found);
  EXPECT_GE(w.begin, std::size_t(2 * tau));   // the ramp is excluded
  EXPECT_LE(w.begin, std::size_t(8 * tau));   // but the window is not needlessly short
  EXPECT_NEAR(w.mean, f0, 1.0);
  // noise sigma 2 over >= 2400 samples: error ~0.04 plus what is left of the transient
  EXPECT_GT(w.stderr_, 0.01);
  EXPECT_LT(w.stderr_, 0.3);
}

// A cut that builds its chip: a slow rise over 60 % of the history under noise of 15 % (as a
// coarse SPH force), then a plateau. MSER alone puts the start inside the rise here (its len^2
// favours long tails) and that window fails the trend test; the window must be the plateau's.
TEST(SteadyState, ASlowRiseUnderNoiseEndsWhereThePlateauBegins) {
  std::mt19937 rng(11);
  std::normal_distribution<double> noise(0, 15.0);
  const int n = 1000, rise = 600;
  const double f0 = 100;
  std::vector<double> f(n);
  for (int i = 0; i < n; ++i) f[i] = f0 * (i < rise ? 0.7 + 0.3 * i / rise : 1.0) + noise(rng);
  const auto w = find_steady_window(f);
  ASSERT_TRUE(w.found);
  EXPECT_GE(w.begin, std::size_t(rise / 2));  // past most of the rise
  EXPECT_LE(w.begin, std::size_t(rise + 100));  // and not needlessly short
  EXPECT_NEAR(w.mean, f0, 3.0);
  std::printf("slow rise: window [%zu, %zu), mean %.2f +- %.2f\n", w.begin, w.end, w.mean, w.stderr_);
}

TEST(SteadyState, ARampNeverSettles) {
  std::vector<double> f(2000);
  for (int i = 0; i < 2000; ++i) f[i] = 10 + 0.05 * i;
  EXPECT_FALSE(find_steady_window(f).found);
}

TEST(SteadyState, BatchMeansAccountForAutocorrelation) {
  // AR(1) with phi = 0.9: the naive error is too small by sqrt((1+phi)/(1-phi)) = 4.36.
  std::mt19937 rng(3);
  std::normal_distribution<double> e(0, 1);
  const int n = 200000;
  const double phi = 0.9;
  std::vector<double> x(n);
  x[0] = 0;
  for (int i = 1; i < n; ++i) x[i] = phi * x[i - 1] + e(rng);
  const double sigma_x = 1 / std::sqrt(1 - phi * phi);
  const double naive = sigma_x / std::sqrt(double(n));
  const double exact = naive * std::sqrt((1 + phi) / (1 - phi));
  const auto bm = batch_means(x, 0, n, 20);
  EXPECT_GT(bm.stderr_, 0.5 * exact);
  EXPECT_LT(bm.stderr_, 1.6 * exact);
  EXPECT_GT(bm.stderr_, 2.0 * naive);
}

TEST(SteadyState, RelativeTrendOfALineIsItsRiseOverItsMean) {
  std::vector<double> t, v;
  for (int i = 0; i <= 10; ++i) t.push_back(i), v.push_back(100 + 2 * i);  // rises by 20 about a mean of 110
  EXPECT_NEAR(relative_trend(t, v), 20.0 / 110.0, 1e-12);
  for (double& x : v) x = 220 - x;  // falling: 120 down to 100, mean 110
  EXPECT_NEAR(relative_trend(t, v), -20.0 / 110.0, 1e-12);
  // Zero-mean noise about a constant has no trend; too few samples or no time span give none.
  std::vector<double> flat{100, 101, 99, 100, 99, 101, 100};  // orthogonal to t - mean(t)
  std::vector<double> tf{0, 1, 2, 3, 4, 5, 6};
  EXPECT_NEAR(relative_trend(tf, flat), 0.0, 1e-12);
  EXPECT_EQ(relative_trend({0, 1}, {1, 2}), 0.0);
  EXPECT_EQ(relative_trend({3, 3, 3}, {1, 2, 3}), 0.0);
}

TEST(SteadyState, WindowSamplesAverageTheWindowAndTheLastStateAndSkipTheUnmeasured) {
  // Samples at t = 0..9 reading 100 + 2t; the window opens at t = 5, t = 7 was not measured (0),
  // and the last state (t = 10) reads 120: 110, 112, 116, 118, 120 are averaged.
  std::vector<double> t, v;
  for (int i = 0; i < 10; ++i) t.push_back(i), v.push_back(i == 7 ? 0.0 : 100 + 2 * i);
  const WindowSamples w = window_samples(t, v, 5, 10, 120);
  EXPECT_EQ(w.count, 5u);
  EXPECT_NEAR(w.mean, (110 + 112 + 116 + 118 + 120) / 5.0, 1e-12);
  EXPECT_NEAR(w.drift, relative_trend({5, 6, 8, 9, 10}, {110, 112, 116, 118, 120}), 1e-15);
  EXPECT_GT(w.drift, 0.0);
  // An unmeasured last state is left out; nothing measured gives zeros.
  EXPECT_EQ(window_samples(t, v, 5, 10, 0).count, 4u);
  const WindowSamples none = window_samples(t, std::vector<double>(10, 0.0), 0, 10, 0);
  EXPECT_EQ(none.count, 0u);
  EXPECT_EQ(none.mean, 0.0);
  EXPECT_EQ(none.drift, 0.0);
}
