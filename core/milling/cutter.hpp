#pragma once
// End-mill geometry in the frame of DESIGN.md §5: z along the tool axis, up from the tool tip;
// one profile (flat bottom, corner arc of radius rc, cylindrical side) covers the three shapes:
// ball (rc = R0), flat (rc = 0) and bull-nose (0 < rc < R0). Flutes have a constant lead:
// flute lag psi(z) = z tan(i0) / R0.
#include <string>
#include <vector>

namespace sphcut::milling {

enum class CutterType { kBall, kFlat, kBullNose };

/// "ball" | "flat" | "bull" -> CutterType; InvalidArgument naming "cutter" otherwise.
CutterType parse_cutter_type(const std::string& text);
std::string to_string(CutterType type);

struct Cutter {
  CutterType type = CutterType::kBall;
  double diameter_mm = 8.0;       ///< 2 R0, in (0, 1000]
  int flutes = 2;                 ///< N, in [1, 16]
  double helix_deg = 30.0;        ///< i0 at the cylindrical side, in [0, 70]
  double corner_radius_mm = 0.0;  ///< bull nose only, in (0, R0); ignored for ball and flat
  double flute_length_mm = 0.0;   ///< cutting length from the tip; 0 = the diameter

  double radius_mm() const { return 0.5 * diameter_mm; }
  /// Radius of the corner arc actually used: R0 (ball), 0 (flat) or corner_radius_mm (bull).
  double profile_corner_radius_mm() const;
  double effective_flute_length_mm() const { return flute_length_mm > 0 ? flute_length_mm : diameter_mm; }
};

/// Throws InvalidArgument ("diameter_mm", "flutes", "helix_deg", "corner_radius_mm", ...).
void validate(const Cutter& cutter);

/// Height above the tip of the tool's lower surface at distance r_mm from the axis; a very large
/// number for r beyond R0 (the tool does not reach there).
double lower_surface_z_mm(const Cutter& cutter, double r_mm);

/// One elementary cutting edge ("elementary tool") of one flute: a short piece of the flute
/// curve, with everything the force models need precomputed.
struct EdgeElement {
  double r_mm, z_mm;                  ///< mid point: radius from the axis, height above the tip
  double r0_mm, r1_mm, z0_mm, z1_mm;  ///< extent of the piece (increasing along the flute)
  double sin_kappa, cos_kappa;        ///< kappa: angle of the surface normal from -z (0 at the tip)
  double db_mm;                       ///< length in the meridian plane (the "db" of seed eq. 1)
  double edge_length_mm;              ///< true flute length dS, helix included
  double lag_rad;                     ///< psi(z) = z tan(i0) / R0
  double local_helix_deg;             ///< i(z) = atan(R(z) tan(i0) / R0); 0 on a flat bottom
};

/// The flute from the tip up to z_top_mm (<= flute length), cut into pieces no longer than
/// element_mm in the meridian plane, ending exactly at z_top_mm.
std::vector<EdgeElement> discretize_flute(const Cutter& cutter, double z_top_mm, double element_mm);

}  // namespace sphcut::milling
