#pragma once
// Time to coefficients: orthogonal SPH runs at several feeds through run_orthogonal, then the
// coefficient fit (coeff::fit_orthogonal), with the wall time of the whole characterisation.
#include <string>
#include <vector>

#include "core/coeff/orthogonal_fit.hpp"
#include "core/study/convergence_study.hpp"

namespace sphcut::study {

struct CharacterisationRun {
  double feed_um = 0;
  sph::OrthogonalResult result;
};

struct CharacterisationTiming {
  std::vector<CharacterisationRun> runs;
  coeff::OrthogonalFit fit{};
  double total_wall_s = 0;   ///< all runs plus the fit
};

/// The seed's Table 3 case: AA7075-T6, rake 0, clearance 7, edge radius 20 um, 10 m/s.
sph::OrthogonalSpec seed_characterisation_spec();

/// Runs `base` at each feed (um, >= 2 distinct, InvalidArgument "feeds_um") and fits per mm of
/// width. Run errors propagate (a characterisation with a failed feed has no answer).
CharacterisationTiming time_characterisation(const sph::OrthogonalSpec& base, const std::vector<double>& feeds_um,
                                             const OrthogonalRunner& runner = {});

std::string characterisation_text(const CharacterisationTiming& t);

}  // namespace sphcut::study
