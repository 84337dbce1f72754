#pragma once
// One short stress case: the orthogonal scene of a spec, run for a bounded number of steps with
// the state classified every few steps (stability_classifier.hpp); and the whole matrix with
// its summary and the failed cases as JSON.
#include <functional>
#include <string>
#include <vector>

#include "core/sph/cutting/orthogonal_spec.hpp"
#include "core/study/stability_classifier.hpp"

namespace sphcut::study {

/// How long a case runs: until the tool travelled `travel_feeds` feeds, or `max_steps` steps.
struct StabilityRunOptions {
  long max_steps = 800;           ///< [10, 1e7]
  double travel_feeds = 3;        ///< (0, 100]
  int check_every_steps = 50;     ///< classifier period, [1, 1e6]
  double max_penetration_fraction = 0.5;  ///< in dx, see StabilityLimits
  /// A state that passes the classifier but whose energy ledger created more than this fraction
  /// of the external work from nothing is an instability in progress: blown-up. (0, inf].
  double max_energy_imbalance = 1.0;
};

struct StabilityOutcome {
  sph::OrthogonalSpec spec;
  Verdict verdict = Verdict::kFinished;
  std::vector<std::string> reasons;  ///< why not finished (classifier lines or solver error)
  long steps = 0, particles = 0;
  double travel_dx = 0;              ///< tool travel reached, in particle spacings
  double energy_imbalance = 0;       ///< solver ledger at the end (or at the failure)
  double max_speed_ratio = 0;        ///< max particle speed / tool speed
  double min_density_ratio = 0, max_density_ratio = 0, max_penetration_dx = 0;
  double wall_s = 0;
};

/// Runs one case (spec.threads respected). Never throws for numerical trouble (it is the
/// verdict); throws InvalidArgument for a bad spec or options.
StabilityOutcome run_stability_case(const sph::OrthogonalSpec& spec, const StabilityRunOptions& options = {});

/// Counts by verdict and energy-imbalance statistics of finished cases.
struct StabilitySummary {
  int cases = 0, finished = 0, non_finite = 0, blown_up = 0;
  double max_energy_imbalance = 0, median_energy_imbalance = 0;  ///< finished cases
  int imbalance_over_2pct = 0;                                   ///< finished cases with imbalance > 0.02
  /// The same over finished cases whose tool travelled >= 1 dx (below that the external work is
  /// too small for the ratio to mean much).
  int engaged = 0;
  double median_engaged_imbalance = 0, max_engaged_imbalance = 0;
  double wall_s = 0;
};
StabilitySummary summarize(const std::vector<StabilityOutcome>& outcomes);

/// Runs all specs in order; `on_case` (may be empty) after each with its index.
std::vector<StabilityOutcome> run_stability_matrix(const std::vector<sph::OrthogonalSpec>& specs,
                                                   const StabilityRunOptions& options = {},
                                                   const std::function<void(int, const StabilityOutcome&)>& on_case = {});

/// Summary table, then failure counts per axis bucket (material, contact, correction, CFL band).
std::string stability_summary_text(const std::vector<StabilityOutcome>& outcomes);
/// JSON array of the failed (not finished) cases, each with verdict, reasons, numbers and the
/// full spec (canonical_json of the spec, parsed).
std::string failed_cases_json(const std::vector<StabilityOutcome>& outcomes);

}  // namespace sphcut::study
