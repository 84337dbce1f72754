// Cutter profiles and edge elements (DESIGN.md §5 geometry).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/milling/cutter.hpp"

namespace sphcut::milling {
namespace {

TEST(Cutter, BallElementsFollowLeeAltintasGeometry) {
  const Cutter ball{CutterType::kBall, 8.0, 2, 30.0, 0.0, 0.0};
  const auto el = discretize_flute(ball, 2.0, 0.05);
  ASSERT_FALSE(el.empty());
  double meridian = 0;
  for (const auto& e : el) {
    const double kappa = std::atan2(e.sin_kappa, e.cos_kappa);
    meridian += e.db_mm;
    EXPECT_NEAR(e.z1_mm - e.z0_mm,
                4.0 * (std::cos(kappa - 0.5 * e.db_mm / 4) - std::cos(kappa + 0.5 * e.db_mm / 4)), 1e-12);
    EXPECT_NEAR(e.lag_rad, e.z_mm * std::tan(30 * std::numbers::pi / 180) / 4.0, 1e-12);
    EXPECT_NEAR(std::tan(e.local_helix_deg * std::numbers::pi / 180),
                e.r_mm * std::tan(30 * std::numbers::pi / 180) / 4, 1e-12);
    EXPECT_GE(e.edge_length_mm, e.db_mm);
  }
  EXPECT_NEAR(el.back().z1_mm, 2.0, 1e-12);
  EXPECT_NEAR(meridian, 4.0 * std::acos(1 - 2.0 / 4.0), 1e-12);  // arc length R0 kappa_max
  EXPECT_NEAR(lower_surface_z_mm(ball, 0.0), 0.0, 1e-15);
  EXPECT_NEAR(lower_surface_z_mm(ball, 4.0), 4.0, 1e-12);
  EXPECT_GT(lower_surface_z_mm(ball, 4.1), 1e20);
}

TEST(Cutter, FlatAndBullProfiles) {
  const Cutter flat{CutterType::kFlat, 10.0, 4, 35.0, 0.0, 0.0};
  auto el = discretize_flute(flat, 3.0, 0.1);
  double bottom = 0, side = 0;
  for (const auto& e : el) (e.z1_mm == 0.0 ? bottom : side) += e.db_mm;
  EXPECT_NEAR(bottom, 5.0, 1e-12);
  EXPECT_NEAR(side, 3.0, 1e-12);
  EXPECT_NEAR(el.back().local_helix_deg, 35.0, 1e-12);
  EXPECT_EQ(el.front().local_helix_deg, 0.0);  // radial bottom edge: no inclination

  const Cutter bull{CutterType::kBullNose, 10.0, 4, 35.0, 1.0, 0.0};
  EXPECT_EQ(lower_surface_z_mm(bull, 3.9), 0.0);
  EXPECT_NEAR(lower_surface_z_mm(bull, 5.0), 1.0, 1e-12);
  el = discretize_flute(bull, 3.0, 0.1);
  double total = 0;
  for (const auto& e : el) total += e.db_mm;
  EXPECT_NEAR(total, 4.0 + 0.5 * std::numbers::pi * 1.0 + 2.0, 1e-12);  // flat + quarter arc + side
}

}  // namespace
}  // namespace sphcut::milling
