#pragma once
// Chip measurements from particle positions: thickness normal to the chip flow along a strip,
// and the segmentation (degree and pitch) of its thickness profile.
#include <Eigen/Core>

#include <vector>

namespace sphcut::sph {

/// Thickness profile of a strip of particles. u runs along the flow, thickness across it.
struct ChipProfile {
  std::vector<double> u_m, thickness_m;  ///< one entry per slice holding particles
  double mean_m = 0;                     ///< mean slice thickness
  double peak_m = 0, valley_m = 0;       ///< 90th / 10th percentile of slice thickness
  std::size_t particles = 0;             ///< particles inside the measured band
};

/// Cuts the band u in [u_min, u_max], w in [w_min, w_max] (u = (p - origin).flow_dir, w across)
/// into slices `slice_m` long; a slice's thickness is the extent of its particles across the flow
/// plus one spacing `dx_m` (each particle stands for a cell dx wide). Requires slice_m, dx_m > 0.
ChipProfile measure_chip_profile(const std::vector<double>& x_m, const std::vector<double>& y_m,
                                 const Eigen::Vector2d& origin_m, const Eigen::Vector2d& flow_dir,
                                 double u_min_m, double u_max_m, double w_min_m, double w_max_m,
                                 double slice_m, double dx_m);

/// Segmentation of a thickness profile.
struct SegmentAnalysis {
  bool segmented = false;
  double degree = 0;         ///< (peak - valley) / peak of the thickness (0 = uniform)
  double pitch_m = 0;        ///< wavelength of the strongest oscillation (0 when none resolved)
  double explained = 0;      ///< fraction of the detrended variance the best sinusoid explains
};

/// Strongest sinusoid of the detrended profile over wavelengths [2 slices, length / min_periods];
/// segmented when degree > degree_threshold and that sinusoid explains > 30 % of the variance.
SegmentAnalysis analyse_segments(const ChipProfile& profile, double min_periods = 2.0,
                                 double degree_threshold = 0.25);

/// Dominant period (in samples' time units) of a uniformly sampled signal, with the fraction of
/// the detrended variance it explains; used on force histories. Periods in [2 dt, T / min_periods].
struct DominantPeriod { double period = 0, explained = 0; };
DominantPeriod dominant_period(const std::vector<double>& values, double sample_spacing, double min_periods = 3.0);

}  // namespace sphcut::sph
