#pragma once
// Chip measurements of a cutting scene: which material forms the chip, its thickness normal to
// the flow along the rake face, chip ratio, type (thickness segments and shear bands) and pitch.
#include <Eigen/Core>

#include <string>

#include "core/sph/cutting/chip_geometry.hpp"
#include "core/sph/cutting/tool_profile.hpp"
#include "core/sph/cutting/workpiece_scene.hpp"
#include "core/sph/particles.hpp"

namespace sphcut::sph {

struct ChipMeasurement {
  std::size_t chip_particles = 0;   ///< workpiece particles above the uncut surface (y > dx/2)
  double thickness_m = 0;           ///< mean chip thickness hc (0 when no chip)
  double peak_m = 0, valley_m = 0;  ///< 90th / 10th percentile thickness
  double chip_ratio = 0;            ///< h / hc (0 when no chip)
  std::string chip_type = "none";   ///< "continuous", "segmented" or "none"
  double segment_pitch_m = 0;       ///< spacing of the recurring bands, else the thickness's period (segmented only)
  double segmentation_degree = 0;   ///< (peak - valley) / peak
  bool thickness_segmented = false;       ///< the thickness profile alone is periodically wavy
  bool bands_periodic = false;            ///< the slices' strain recurs periodically (and the thickness varies)
  double shear_band_strain_contrast = 0;  ///< slices' strain, 90th / 10th percentile (0: not measured)
  ChipProfile profile;                    ///< the measured thickness and strain profile
  /// Mean thickness at the chip particles cut in the last RecentChip::travel_m of the tool's travel
  /// (0: no RecentChip given, or fewer than 8 of them out of the shear zone yet).
  double recent_thickness_m = 0;
};

/// How far back a run's recent chip reaches, in feeds of travel: enough chip out of the shear zone
/// to measure (at a chip ratio of 0.5, some 2.5 feeds of chip length), little enough to follow it.
inline constexpr double kRecentChipFeeds = 5;

/// The chip cut last: where each particle lay before the cut (x by id; the tool moves along -x, so
/// material at x0 <= tool x + travel_m was cut in the last travel_m). The whole chip's mean carries
/// its tip, cut as the tool entered and the thinnest part of it (session 27).
struct RecentChip {
  const std::vector<double>* initial_x_m_of_id = nullptr;
  double travel_m = 0;
};

/// Chip = workpiece particles above the uncut surface. Arc length along the chip is the shortest
/// path through the particle graph from the chip root; at each chip particle more than one feed
/// above the uncut surface the thickness is the contiguous run of chip particles on the line
/// across the local flow (the arc-length gradient), so a curled chip is measured across itself.
/// The profile (thickness and median plastic strain per arc-length slice) gives mean, peak/valley,
/// the thickness segmentation and the strain contrast; the chip is "segmented" only when both
/// the thickness oscillates and the strain is localised (chip_type in chip_geometry.hpp).
/// `tool_origin_m` is the tool-frame origin in the world frame now. `recent`, when given, also
/// measures the chip cut last (recent_thickness_m).
ChipMeasurement measure_chip(const ParticleSet& ps, const ToolProfile& tool, const SceneLayout& layout,
                             const Eigen::Vector2d& tool_origin_m, const RecentChip& recent = {});

/// The chip where it leaves the rake face, measured from the flow instead of the free surface.
struct ChipFlow {
  std::size_t particles = 0;   ///< chip particles in the band (0: no chip there yet)
  double speed_ratio = 0;      ///< (rho/rho0)-weighted mean chip speed up the rake face / tool speed
  double band_thickness_m = 0; ///< extent of the band particles normal to the rake face, plus dx
};

/// Mass conservation in a steady cut: rho0 h V = rho hc v_chip, so h/hc = rho v_chip / (rho0 V).
/// The band is the chip particles 1 to 2 feeds above the uncut surface, measured up the rake face
/// in the tool frame (past the primary shear zone), within 5 feeds of the rake plane. Its mean
/// speed gives the chip ratio without locating the free surface, and follows the chip as it is
/// now, not as it was when the chip tip formed. `tool_speed_m_per_s` > 0 (the tool moves along -x).
ChipFlow measure_chip_flow(const ParticleSet& ps, const ToolProfile& tool, const SceneLayout& layout,
                           const Eigen::Vector2d& tool_origin_m, double tool_speed_m_per_s, double rho0_kg_per_m3);

}  // namespace sphcut::sph
