// Z-map engagement model (seed §4.2) against the analytic model, its convergence, and the seed's
// Table 6 slope case up-hill and down-hill.
#include <gtest/gtest.h>

#include <cmath>

#include "core/common/error.hpp"
#include "core/milling/zmap_model.hpp"
#include "tests/unit/milling/milling_test_support.hpp"

namespace sphcut::milling {
namespace {
using testing::rms_error_of_peak;
using testing::table6_request;

MillingPrediction run(MillingRequest r, MillingModel model) {
  r.model = model;
  if (model == MillingModel::kAnalytic) r.zmap_cell_mm = 0;  // the analytic model has no Z-map
  return predict_milling_forces(r);
}

// The seed's own check (Fig. 12): Altintas' coefficients, ball-end slot. The analytic model takes
// the first-order chip thickness h = c sin(phi) sin(kappa); the Z-map measures the true
// trochoidal chip, which differs by O(c / 2R(z)). A light feed keeps that term well below 1 %.
MillingRequest comparison_request(double radial_depth_mm, bool up) {
  MillingRequest r = table6_request();
  r.coefficients = testing::altintas_coefficients();
  r.feed_per_tooth_mm = 0.02;
  r.radial_depth_mm = radial_depth_mm;
  r.up_milling = up;
  return r;
}

TEST(ZmapModel, AgreesWithAnalyticOnSlotAndHalfImmersionWithinOnePercent) {
  struct Case {
    double ae;
    bool up;
  } cases[] = {{0.0, false}, {4.0, true}, {4.0, false}};
  for (const auto& c : cases) {
    const MillingRequest r = comparison_request(c.ae, c.up);
    const MillingPrediction a = run(r, MillingModel::kAnalytic), z = run(r, MillingModel::kZmap);
    SCOPED_TRACE(::testing::Message() << "AE " << c.ae << (c.up ? " up" : " down"));
    EXPECT_LT(rms_error_of_peak(a, z), 0.01);
    EXPECT_NEAR(z.fy.mean, a.fy.mean, 0.01 * a.fy.max);
  }
}

TEST(ZmapModel, HalfImmersionCutsOnlyOnItsSide) {
  // Up milling with AE = R0: a flute cuts for tip angles in (0, 90 deg) plus its helix lag
  // (ap tan(i0) / R0 = 16.5 deg); with two flutes the force is zero in between.
  const MillingRequest r = comparison_request(4.0, true);
  const MillingPrediction z = run(r, MillingModel::kZmap);
  for (int deg : {120, 140, 160}) EXPECT_LT(std::hypot(z.fx_n[deg], z.fy_n[deg], z.fz_n[deg]), 1e-6) << deg;
  EXPECT_GT(std::hypot(z.fx_n[45], z.fy_n[45], z.fz_n[45]), 50.0);
}

TEST(ZmapModel, ConvergesToAnalyticAsCellAndStepShrink) {
  const MillingRequest base = comparison_request(0.0, false);
  double previous = 1.0;
  for (auto [cell_mm, step_deg] : {std::pair{0.08, 2.0}, {0.04, 1.0}, {0.02, 0.5}}) {
    MillingRequest r = base;
    r.zmap_cell_mm = cell_mm;
    r.angle_step_deg = step_deg;
    const double error = rms_error_of_peak(run(r, MillingModel::kAnalytic), run(r, MillingModel::kZmap));
    SCOPED_TRACE(::testing::Message() << "cell " << cell_mm << " step " << step_deg << " error " << error);
    EXPECT_LT(error, 0.8 * previous);
    previous = error;
  }
  EXPECT_LT(previous, 0.012);
}

TEST(ZmapModel, Table6SlopeUpHillAndDownHill) {
  // Seed Table 6 with its 15 deg surface, tool path along the slope, seed orthogonal coefficients.
  MillingRequest r = table6_request();
  const MillingPrediction flat = run(r, MillingModel::kZmap);
  r.slope_deg = 15;
  const MillingPrediction up = run(r, MillingModel::kZmap);
  const MillingPrediction up_analytic = run(r, MillingModel::kAnalytic);
  r.slope_deg = -15;
  const MillingPrediction down = run(r, MillingModel::kZmap);
  // Going down-hill the ball's lower part (normal pointing down) meets new material, so its radial
  // force pushes the tool up: Fz rises. Going up-hill the tip rides over cut material and the cut
  // moves up the ball, where the radial force is nearly horizontal: Fz falls.
  EXPECT_GT(down.fz.mean, 1.3 * flat.fz.mean);
  EXPECT_LT(up.fz.mean, 0.7 * flat.fz.mean);
  // Up-hill the tip (psi near 0) does not cut: the force drops to zero between the flutes' cuts.
  EXPECT_LT(up.fz.min, 1e-6);
  EXPECT_GT(down.fz.min, 0.1 * down.fz.mean);
  // The two models agree on the up-hill case to a few percent (the first-order chip is c f.n).
  EXPECT_LT(rms_error_of_peak(up_analytic, up), 0.03);
  for (const auto* p : {&flat, &up, &down}) {
    EXPECT_GT(p->fy.max, 300.0);  // the seed's Fig. 16 scale: hundreds of newtons
    EXPECT_LT(p->fy.max, 900.0);
  }
}

TEST(ZmapModel, RejectsCuttersAndDepthsItCannotRepresent) {
  MillingRequest r = table6_request();
  r.model = MillingModel::kZmap;
  r.cutter.type = CutterType::kFlat;
  try {
    predict_milling_forces(r);
    FAIL();
  } catch (const InvalidArgument& e) {
    EXPECT_EQ(e.field(), "cutter");
  }
  r = table6_request();
  r.model = MillingModel::kZmap;
  r.axial_depth_mm = 4.5;
  // The depth and the slope break the rule together: the field is the rule, the message the
  // numbers in it (printed as the range checks print them, not "4.000000").
  try {
    predict_milling_forces(r);
    FAIL();
  } catch (const InvalidArgument& e) {
    EXPECT_EQ(e.field(), "axial_depth_mm + |tan(slope_deg)| R0");
    EXPECT_EQ(e.message(),
              "with model zmap must be <= R0 = 4 mm (the Z-map cuts with the ball only), got 4.5 + "
              "|tan(0)| 4 = 4.5 mm");
  }
  r = table6_request();
  r.model = MillingModel::kZmap;
  r.zmap_cell_mm = 5;
  EXPECT_THROW(predict_milling_forces(r), InvalidArgument);
}

// A grid that would not fit in memory is refused before it is allocated, naming the cell and the
// coarsest one that fits; a huge ball's default cell stays inside the cell's allowed range.
TEST(ZmapModel, RefusesAGridOverItsCellLimitAndKeepsTheDefaultCellInRange) {
  MillingRequest r = table6_request();
  r.model = MillingModel::kZmap;
  r.cutter.diameter_mm = 50;
  r.cutter.flute_length_mm = 50;
  r.axial_depth_mm = 15;
  r.zmap_cell_mm = 0.002;  // ~6e8 cells
  try {
    predict_milling_forces(r);
    FAIL() << "a 6e8-cell Z-map was allocated";
  } catch (const InvalidArgument& e) {
    EXPECT_EQ(e.field(), "zmap_cell_mm");
    EXPECT_NE(std::string(e.what()).find("use cells of at least 0.011"), std::string::npos) << e.what();
  }
  r.zmap_cell_mm = 0;  // default: R0 / 200 = 0.125 mm
  EXPECT_GT(predict_milling_forces(r).fx.max - predict_milling_forces(r).fx.min, 0);
  r.cutter.diameter_mm = 1000;
  r.cutter.flute_length_mm = 1000;
  EXPECT_EQ(default_zmap_cell_mm(r.cutter), 1.0);  // R0 / 200 = 2.5 mm, past the allowed 1 mm
  const MillingPrediction big = predict_milling_forces(r);
  EXPECT_EQ(big.zmap_cell_mm, 1.0);
  EXPECT_GT(big.fx.max - big.fx.min, 0);
}

}  // namespace
}  // namespace sphcut::milling
