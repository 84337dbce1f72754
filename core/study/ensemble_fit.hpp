#pragma once
// The coefficient fit of an ensemble of orthogonal runs: N realisations at each feed. The fit is
// on each feed's mean forces and chip thickness; the coefficients' error is the spread of the N
// per-realisation fits. Shared by the core characterisation study and the service.
#include <string>
#include <vector>

#include "core/coeff/orthogonal_fit.hpp"
#include "core/study/ensemble_stat.hpp"

namespace sphcut::study {

/// What a fit needs of one run (per mm of width). chip_thickness_um 0 = the run measured no chip.
struct RunForces {
  double feed_um = 0, fc_n_per_mm = 0, ft_n_per_mm = 0, chip_thickness_um = 0;
};

/// One feed over its realisations (the chip thickness over the runs that measured one).
struct CharacterisationFeed {
  double feed_um = 0;
  EnsembleStat fc_n_per_mm, ft_n_per_mm, hc_um;
};

/// Mean and standard error over the N per-realisation fits (realisation r of every feed).
struct CoefficientError {
  EnsembleStat shear_angle_deg, shear_stress_mpa, friction_angle_deg, ktc_n_per_mm2, kfc_n_per_mm2, kte_n_per_mm,
      kre_n_per_mm;
};

struct EnsembleFit {
  std::vector<CharacterisationFeed> feeds;
  coeff::OrthogonalFit fit{};                          ///< on the mean Fc, Ft, hc of each feed
  std::string fit_note;                                ///< feeds that took the others' chip ratio
  std::vector<coeff::OrthogonalFit> realisation_fits;  ///< one per realisation (the mean fit when N = 1)
  CoefficientError error{};                            ///< from realisation_fits (NaN errors when N = 1)
};

/// `runs` feed-major (feed 0 realisations 0..N-1, feed 1, ...), N = `realisations` >= 1
/// (InvalidArgument "realisations" unless runs are a whole number of ensembles). Feeds whose runs
/// measured no chip take the other feeds' mean chip ratio (coeff::fill_missing_chip_thickness),
/// said in fit_note; fit errors (InvalidArgument "data[i]...") propagate.
EnsembleFit fit_ensemble(const std::vector<RunForces>& runs, int realisations, double rake_deg);

}  // namespace sphcut::study
