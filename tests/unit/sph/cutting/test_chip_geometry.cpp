// Chip thickness and segmentation on synthetic particle strips with known geometry.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/sph/cutting/chip_geometry.hpp"

using namespace sphcut::sph;
using Eigen::Vector2d;

namespace {
// Particles on a dx lattice filling 0 <= w < thickness(u), rotated so u runs along `dir`.
void strip(double dx, double length, const std::function<double(double)>& thickness, const Vector2d& dir,
           std::vector<double>& x, std::vector<double>& y) {
  const Vector2d d = dir.normalized(), n(-d.y(), d.x());
  for (double u = 0.5 * dx; u < length; u += dx)
    for (double w = 0.5 * dx; w < thickness(u); w += dx) {
      const Vector2d p = u * d + w * n;
      x.push_back(p.x());
      y.push_back(p.y());
    }
}
}  // namespace

TEST(ChipGeometry, UniformStripThicknessIsRecoveredAtAnAngle) {
  const double dx = 5e-6, t0 = 60e-6;
  const Vector2d dir(std::sin(0.3), std::cos(0.3));
  std::vector<double> x, y;
  strip(dx, 600e-6, [&](double) { return t0; }, dir, x, y);
  const auto p = measure_chip_profile(x, y, {0, 0}, dir, 0, 600e-6, -1e-3, 1e-3, 2 * dx, dx);
  EXPECT_NEAR(p.mean_m, t0, 1e-9);
  EXPECT_NEAR(p.peak_m, t0, 1e-9);
  EXPECT_NEAR(p.valley_m, t0, 1e-9);
  EXPECT_FALSE(analyse_segments(p).segmented);
}

TEST(ChipGeometry, SawtoothStripIsSegmentedWithItsPitch) {
  const double dx = 4e-6, pitch = 100e-6;
  const Vector2d dir(0, 1);
  std::vector<double> x, y;
  auto saw = [&](double u) { return 40e-6 + 40e-6 * (u / pitch - std::floor(u / pitch)); };
  strip(dx, 600e-6, saw, dir, x, y);
  const auto p = measure_chip_profile(x, y, {0, 0}, dir, 0, 600e-6, -1e-3, 1e-3, 2 * dx, dx);
  EXPECT_NEAR(p.mean_m, 60e-6, 3e-6);
  EXPECT_NEAR(p.peak_m, 76e-6, 4e-6);
  EXPECT_NEAR(p.valley_m, 44e-6, 4e-6);
  const auto s = analyse_segments(p);
  EXPECT_TRUE(s.segmented);
  EXPECT_NEAR(s.pitch_m, pitch, 0.05 * pitch);
  EXPECT_GT(s.degree, 0.3);
}

TEST(ChipGeometry, BandExcludesParticlesOutsideIt) {
  std::vector<double> x{0, 0, 0, 5}, y{1, 2, 3, 2};
  const auto p = measure_chip_profile(x, y, {0, 0}, {0, 1}, 0.5, 3.5, -1, 1, 1, 0.1);
  EXPECT_EQ(p.particles, 3u);
  EXPECT_NEAR(p.mean_m, 0.1, 1e-12);
}

TEST(ChipGeometry, DominantPeriodOfANoisySinusoid) {
  std::mt19937 rng(1);
  std::normal_distribution<double> noise(0, 0.3);
  const double dt = 1e-8, period = 7.3e-7;
  std::vector<double> f(3000);
  for (std::size_t i = 0; i < f.size(); ++i) f[i] = 50 + 5 * std::sin(2 * M_PI * i * dt / period) + noise(rng);
  const auto d = dominant_period(f, dt);
  EXPECT_NEAR(d.period, period, 0.01 * period);
  EXPECT_GT(d.explained, 0.8);
}
