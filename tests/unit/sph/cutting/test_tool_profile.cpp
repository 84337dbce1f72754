// Tool profile: signed distances, normals and closest points against hand geometry.
#include <gtest/gtest.h>

#include <cmath>

#include "core/common/error.hpp"
#include "core/sph/cutting/tool_profile.hpp"

using namespace sphcut::sph;
using Eigen::Vector2d;
namespace {
constexpr double kDeg = M_PI / 180;
constexpr double kTol = 1e-12;
}

TEST(ToolProfile, SharpToolDistancesToRakeAndFlankFaces) {
  ToolProfile tool({0, 7, 0, 0, 0});
  // in front of the vertical rake face (tool moves along -x)
  auto q = tool.query({-100e-6, 50e-6});
  EXPECT_NEAR(q.distance_m, 100e-6, kTol);
  EXPECT_NEAR(q.normal.x(), -1, kTol);
  EXPECT_NEAR(q.closest_m.x(), 0, kTol);
  EXPECT_NEAR(q.closest_m.y(), 50e-6, kTol);
  // under the clearance face, rising at 7 degrees from the tip
  const Vector2d p(50e-6, -100e-6);
  const Vector2d n_flank(std::sin(7 * kDeg), -std::cos(7 * kDeg));
  q = tool.query(p);
  EXPECT_NEAR(q.distance_m, n_flank.dot(p), kTol);
  EXPECT_NEAR(q.normal.dot(n_flank), 1, kTol);
  // ahead and below the tip: the tip itself is the closest point
  q = tool.query({-30e-6, -40e-6});
  EXPECT_NEAR(q.distance_m, 50e-6, kTol);
  EXPECT_NEAR(q.closest_m.norm(), 0, kTol);
}

TEST(ToolProfile, EdgeArcDistanceIsRadialDistanceMinusRadius) {
  const double r = 20e-6;
  ToolProfile tool({0, 7, r, 0, 0});
  const Vector2d centre(0, r);  // the origin is the arc's lowest point
  for (double theta_deg : {185.0, 225.0, 260.0, 275.0}) {
    const Vector2d dir(std::cos(theta_deg * kDeg), std::sin(theta_deg * kDeg));
    for (double rho : {5e-6, 20e-6, 50e-6}) {
      const auto q = tool.query(centre + rho * dir);
      EXPECT_NEAR(q.distance_m, rho - r, kTol) << theta_deg << " " << rho;
      EXPECT_NEAR(q.normal.dot(dir), 1, 1e-9);
      EXPECT_NEAR((q.closest_m - (centre + r * dir)).norm(), 0, kTol);
    }
  }
  // rake face is tangent to the arc: x = -r above the centre
  EXPECT_NEAR(tool.query({-r - 10e-6, 200e-6}).distance_m, 10e-6, kTol);
  EXPECT_NEAR(tool.rake_plane_distance_m({-r - 10e-6, 200e-6}), 10e-6, kTol);
}

TEST(ToolProfile, PositiveRakeTiltsTheRakeFaceBack) {
  const double a = 10 * kDeg;
  ToolProfile tool({10, 7, 0, 0, 0});
  EXPECT_NEAR(tool.rake_direction().x(), std::sin(a), kTol);
  EXPECT_NEAR(tool.rake_direction().y(), std::cos(a), kTol);
  // a point 100 um up the rake face, moved 30 um out along its normal
  const Vector2d p = 100e-6 * tool.rake_direction() + 30e-6 * tool.rake_normal();
  EXPECT_NEAR(tool.query(p).distance_m, 30e-6, kTol);
}

TEST(ToolProfile, WornFlankLandHasLengthVbAndIsTheLowestFace) {
  const double vb = 100e-6;
  ToolProfile tool({0, 7, 0, vb, 0});
  // flat land from the origin (rake corner) to x = VB at y = 0
  auto q = tool.query({50e-6, -30e-6});
  EXPECT_NEAR(q.distance_m, 30e-6, kTol);
  EXPECT_NEAR(q.normal.y(), -1, kTol);
  EXPECT_NEAR(tool.query({0, -20e-6}).distance_m, 20e-6, kTol);
  // behind the land the clearance face rises at 7 degrees from (VB, 0)
  const Vector2d p(vb + 100e-6, -10e-6);
  const Vector2d n_flank(std::sin(7 * kDeg), -std::cos(7 * kDeg));
  EXPECT_NEAR(tool.query(p).distance_m, n_flank.dot(p - Vector2d(vb, 0)), kTol);
}

TEST(ToolProfile, FaceOfAPointIsTheFaceOfItsNearestSurfacePoint) {
  const double r = 20e-6;
  ToolProfile tool({0, 7, r, 0, 0});
  const Vector2d centre(0, r);
  // outside: ahead of the rake face, under the arc, under the clearance face
  EXPECT_EQ(tool.face_of({-r - 5e-6, 200e-6}), ToolFace::kRakeFace);
  EXPECT_EQ(tool.face_of({0, -5e-6}), ToolFace::kCuttingEdge);
  EXPECT_EQ(tool.face_of(centre + 30e-6 * Vector2d(std::cos(200 * kDeg), std::sin(200 * kDeg))),
            ToolFace::kCuttingEdge);
  EXPECT_EQ(tool.face_of({300e-6, 300e-6 * std::tan(7 * kDeg) - 5e-6}), ToolFace::kClearanceFace);
  // inside, as the tool particles are: a layer under the arc is the edge, deeper ones near a face that face
  EXPECT_EQ(tool.face_of(centre + 10e-6 * Vector2d(std::cos(250 * kDeg), std::sin(250 * kDeg))),
            ToolFace::kCuttingEdge);
  EXPECT_EQ(tool.face_of({-r + 5e-6, 150e-6}), ToolFace::kRakeFace);
  EXPECT_EQ(tool.face_of({200e-6, 200e-6 * std::tan(7 * kDeg) + 5e-6}), ToolFace::kClearanceFace);
  // a worn tool (VB 100 um, land parallel to the cut): the land, its rear corner, the front edge
  const double vb = 100e-6;
  ToolProfile worn({0, 7, r, vb, 0});
  EXPECT_EQ(worn.face_of({50e-6, -5e-6}), ToolFace::kWearLand);
  EXPECT_EQ(worn.face_of({-5e-6, -5e-6}), ToolFace::kCuttingEdge);
  // the flat land runs to x ~ 79 um (the tool frame starts past the front arc); its rear corner arc there
  const auto rear = worn.query({80e-6, -5e-6});
  EXPECT_GT(rear.normal.x(), 0);
  EXPECT_LT(rear.normal.x(), std::sin(7 * kDeg));  // the corner arc, not a flat face
  EXPECT_EQ(worn.face_of({80e-6, -5e-6}), ToolFace::kWearLand);
  EXPECT_EQ(worn.face_of({84e-6, -5e-6}), ToolFace::kClearanceFace);
  EXPECT_EQ(worn.face_of({vb + 300e-6, 300e-6 * std::tan(7 * kDeg) - 5e-6}), ToolFace::kClearanceFace);
  // without a land nothing is the land
  EXPECT_NE(tool.face_of({50e-6, -5e-6}), ToolFace::kWearLand);
  EXPECT_STREQ(tool_face_name(ToolFace::kClearanceFace), "clearance_face");
}

TEST(ToolProfile, OffsetCurveLiesAtTheRequestedDepthWithEvenSpacing) {
  ToolProfile tool({5, 7, 25e-6, 0, 0});
  for (double depth : {0.0, 10e-6, 40e-6}) {
    const auto pts = tool.sample_offset_curve(depth, 5e-6, 300e-6);
    ASSERT_GT(pts.size(), 50u);
    for (std::size_t i = 0; i < pts.size(); ++i) {
      EXPECT_NEAR(tool.signed_distance_m(pts[i]), -depth, 1e-12);
      EXPECT_LE(pts[i].norm(), 300e-6 + 1e-12);
      // consecutive points are one spacing apart along the curve: a chord no longer than that,
      // and no shorter than across the sharpest corner (interior angle 78 deg: 0.63 spacing)
      if (i > 0) {
        EXPECT_LE((pts[i] - pts[i - 1]).norm(), 5e-6 * (1 + 1e-9));
        EXPECT_GE((pts[i] - pts[i - 1]).norm(), 0.6 * 5e-6);
      }
    }
  }
}

TEST(ToolProfile, RejectsBadGeometryNamingTheField) {
  try {
    ToolProfile tool({0, 0, 0, 0, 0});
    FAIL();
  } catch (const sphcut::InvalidArgument& e) {
    EXPECT_EQ(e.field(), "clearance_deg");
  }
  EXPECT_THROW(ToolProfile({0, 7, -1e-6, 0, 0}), sphcut::InvalidArgument);
  EXPECT_THROW(ToolProfile({60, 7, 0, 0, 0}), sphcut::InvalidArgument);
  EXPECT_THROW(ToolProfile({0, 7, 0, 100e-6, 8}), sphcut::InvalidArgument);
}
