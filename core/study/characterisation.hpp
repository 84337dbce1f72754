#pragma once
// Time to coefficients: orthogonal SPH runs at several feeds through run_orthogonal, then the
// coefficient fit (coeff::fit_orthogonal), with the wall time of the whole characterisation.
// The SPH chip is chaotic (one run's Ft moves 11-24 % under a 3 % time-step change), so each
// feed can be run as an ensemble of N realisations (sph::OrthogonalSpec::realisation_seed); the
// fit is then made on the mean forces, with the coefficients' error from the spread of the N
// per-realisation fits.
#include <functional>
#include <string>
#include <vector>

#include "core/coeff/orthogonal_fit.hpp"
#include "core/study/convergence_study.hpp"
#include "core/study/ensemble_fit.hpp"
#include "core/study/ensemble_stat.hpp"

namespace sphcut::study {

struct CharacterisationRun {
  double feed_um = 0;
  int realisation = 0;  ///< index in the ensemble; the run's seed is base seed + this
  double cpu_s = 0;     ///< CPU seconds of the run (one OpenMP thread)
  sph::OrthogonalResult result;
};

struct CharacterisationTiming {
  int realisations = 1, threads = 1;     ///< ensemble size per feed; runs at once
  std::string fit_forces = "total";      ///< CharacterisationOptions::fit_forces
  /// With fit_forces "chip": the flank's (clearance face + wear land) Fc and Ft left out, mean
  /// over each feed's runs, in feed order (N/mm).
  std::vector<double> flank_fc_n_per_mm, flank_ft_n_per_mm;
  std::vector<CharacterisationRun> runs;  ///< feed-major: feed 0 realisations 0..N-1, feed 1, ...
  std::vector<CharacterisationFeed> feeds;
  coeff::OrthogonalFit fit{};             ///< on the mean Fc, Ft, hc of each feed
  std::string fit_note;                   ///< feeds that measured no chip (study::fit_ensemble)
  std::vector<coeff::OrthogonalFit> realisation_fits;  ///< one per realisation (the mean fit when N = 1)
  CoefficientError error{};               ///< from realisation_fits (NaN errors when N = 1)
  double total_wall_s = 0;                ///< all runs plus the fits
  double total_cpu_s = 0;                 ///< sum of the runs' CPU seconds
  double particle_steps = 0;              ///< sum of particles x steps over the runs
};

struct CharacterisationOptions {
  int realisations = 1;  ///< runs per feed, [1, 1000]; seeds base.realisation_seed + 0..N-1
  int threads = 0;       ///< runs at once, each with one OpenMP thread, [0, 256]; 0 = the core count
  /// Called once per finished run (serialised, in finishing order); may be empty.
  std::function<void(const CharacterisationRun&, std::size_t done, std::size_t total)> on_run;
  /// Which forces the lines are fitted to: "total" (the tool's, the default) or "chip" (rake
  /// face and cutting edge only: the clearance face and wear land, the flank's rubbing, left
  /// out; the run's tool_faces split). Why: with particle contact the flank's share carries the
  /// resolution error and, at a fixed ppf, grows with the feed (core/sph/cutting/README.md,
  /// session 15); the chip's own forces converge. InvalidArgument "fit_forces" otherwise, or
  /// when a run has no split.
  std::string fit_forces = "total";
};

/// A characterisation's default resolution and ensemble (`sphcut characterize`, `study
/// characterisation`, the API's CharacterizeSpec without particles_per_feed): with the flank's
/// default Coulomb bound, the seed's Table 3 forces and chips at 9 per feed sit within 5.0 / 6.4 /
/// 5.2 % (Fc / Ft / hc) of 13.5 per feed, and 3 feeds x 2 realisations take 274 s on 2 cores
/// (core/sph/cutting/README.md, session 23). At 6 per feed Ft at 250 um is 18 % above 9's.
inline constexpr double kCharacterisationParticlesPerFeed = 9;
inline constexpr int kCharacterisationRealisations = 2;

/// The characterisation's base spec: the seed's Table 3 case (sph::seed_table3_spec).
sph::OrthogonalSpec seed_characterisation_spec();

/// Runs `base` at each feed (um, >= 2 distinct, InvalidArgument "feeds_um") and realisation
/// (InvalidArgument "realisations", "threads") and fits per mm of width. Run errors propagate
/// (a characterisation with a failed run has no answer). The numbers do not depend on threads.
CharacterisationTiming time_characterisation(const sph::OrthogonalSpec& base, const std::vector<double>& feeds_um,
                                             const OrthogonalRunner& runner = {},
                                             const CharacterisationOptions& options = {});

std::string characterisation_text(const CharacterisationTiming& t);
std::string characterisation_json(const CharacterisationTiming& t);

}  // namespace sphcut::study
