#pragma once
// Rigid cutting tool profile in 2D: rake face, rounded cutting edge, optional flank wear land,
// clearance face. Used by the penalty contact (signed distance, normal, closest point) and to
// place kTool particles. Geometry is a convex polygon dilated by the edge radius, which rounds
// the cutting edge exactly with radius r and keeps the signed distance exact.
//
// Tool frame: the tool moves along -x (its rake face looks towards -x, the chip flows up the
// rake face); y is up. The origin is the tool's lowest point (on the machined surface); with a
// flat wear land the lowest point nearest the rake face.
#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace sphcut::sph {

/// Tool geometry as a machinist gives it. Angles in degrees, lengths in metres.
struct ToolGeometry {
  double rake_deg = 0;        ///< rake angle alpha, (-45, 45); positive leans the rake face back
  double clearance_deg = 7;   ///< clearance angle gamma, (0, 45)
  double edge_radius_m = 0;   ///< cutting-edge radius, >= 0 (0 = sharp)
  double wear_land_m = 0;     ///< flank wear land length VB along the land, >= 0 (0 = new tool)
  double wear_angle_deg = 0;  ///< angle of the wear land to the cutting direction, [-10, clearance)
};

/// Throws InvalidArgument naming the field ("rake_deg", "clearance_deg", "edge_radius_um",
/// "wear_land_um", "wear_angle_deg") and its allowed range.
void validate(const ToolGeometry& geometry);

/// Result of a distance query: signed distance (negative inside the tool), outward unit normal
/// at the closest surface point, and that point. All in the tool frame, metres.
struct ToolDistance {
  double distance_m;
  Eigen::Vector2d normal;
  Eigen::Vector2d closest_m;
};

/// Where on the tool a surface point (or a tool particle) lies, by the outward normal of its
/// nearest surface point: the flat rake face, the rounded cutting edge (the arc between the rake
/// face and the land or clearance face; for a sharp tool the points nearest its apex), the flank
/// wear land with the rounded corner behind it, the clearance face, and the tool's far faces.
enum class ToolFace : std::uint8_t { kRakeFace = 0, kCuttingEdge = 1, kWearLand = 2, kClearanceFace = 3, kBack = 4 };
inline constexpr int kToolFaces = 5;
/// "rake_face", "cutting_edge", "wear_land", "clearance_face", "back".
const char* tool_face_name(ToolFace face);

class ToolProfile {
 public:
  /// Builds the profile; `extent_m` is how far the rake and clearance faces reach from the edge
  /// (the tool is closed beyond that, far from the cut).
  explicit ToolProfile(const ToolGeometry& geometry, double extent_m = 0.01);

  /// Exact signed distance to the tool surface with outward normal and closest surface point.
  ToolDistance query(const Eigen::Vector2d& p_m) const;
  double signed_distance_m(const Eigen::Vector2d& p_m) const { return query(p_m).distance_m; }

  /// The face whose surface is nearest to p (tool frame; inside or outside the tool).
  ToolFace face_of(const Eigen::Vector2d& p_m) const { return face_of_normal(query(p_m).normal); }
  /// The face with this outward unit normal at the nearest surface point (from query(), for a
  /// caller that has queried already).
  ToolFace face_of_normal(const Eigen::Vector2d& normal) const;

  /// Points on the curve at depth `depth_m` >= 0 inside the surface (0 = the surface itself),
  /// spaced `spacing_m` along the curve, kept only within `radius_m` of the origin.
  std::vector<Eigen::Vector2d> sample_offset_curve(double depth_m, double spacing_m, double radius_m) const;

  /// Rake face: outward unit normal (pointing into the chip, ~ -x) and unit direction up the face.
  Eigen::Vector2d rake_normal() const { return rake_normal_; }
  Eigen::Vector2d rake_direction() const { return Eigen::Vector2d(rake_normal_.y(), -rake_normal_.x()); }
  /// Signed distance of a point to the (infinite) rake-face plane, positive on the chip side.
  double rake_plane_distance_m(const Eigen::Vector2d& p_m) const { return rake_normal_.dot(p_m) - rake_offset_m_; }

  const ToolGeometry& geometry() const { return geometry_; }
  /// Vertices (counter-clockwise) of the inner polygon whose r-dilation is the tool.
  const std::vector<Eigen::Vector2d>& inner_polygon() const { return inner_; }

 private:
  struct HalfPlane { Eigen::Vector2d n; double offset; };  // inside: n.p <= offset
  static std::vector<Eigen::Vector2d> clip(const std::vector<HalfPlane>& planes, double box_m);

  ToolGeometry geometry_;
  std::vector<HalfPlane> planes_;       // the sharp (or worn) tool, tool frame
  std::vector<Eigen::Vector2d> inner_;  // planes shifted inwards by the edge radius, clipped
  Eigen::Vector2d rake_normal_, flank_normal_, land_normal_;
  double rake_offset_m_ = 0;
  double box_m_ = 0;
};

}  // namespace sphcut::sph
