#include "core/sph/solver_options.hpp"

#include <cmath>

#include "core/common/error.hpp"

namespace sphcut::sph {

void validate(const SolverOptions& o) {
  require_in_range("solver.h_over_dx", o.h_over_dx, 1.0, 2.0);
  require_in_range("solver.renormalise_min_det", o.renormalise_min_det, 0.0, 1.0);
  require_in_range("solver.av_alpha", o.av_alpha, 0.0, 10.0);
  require_in_range("solver.av_beta", o.av_beta, 0.0, 10.0);
  require_in_range("solver.artificial_stress_eps", o.artificial_stress_eps, 0.0, 1.0);
  require_in_range("solver.artificial_stress_n", o.artificial_stress_n, 1, 8);
  if (o.artificial_stress_form != ArtificialStressForm::kGrayMonaghan &&
      o.artificial_stress_form != ArtificialStressForm::kClosingPairs)
    throw InvalidArgument("solver.artificial_stress_form", "must be kGrayMonaghan or kClosingPairs");
  require_in_range("solver.xsph_eps", o.xsph_eps, 0.0, 1.0);
  require_in_range("solver.tension_cutoff_mpa", o.tension_cutoff_pa * 1e-6, 0.0, 1e5);
  require_in_range("solver.av_heating_fraction", o.av_heating_fraction, 0.0, 1.0);
  require_in_range("solver.cfl", o.cfl, 1e-6, 1.0);
  require_in_range("solver.tool_heat_capacity_ratio", o.tool_heat_capacity_ratio, 0.0, 100.0);
  require_in_range("solver.tool_conductivity_ratio", o.tool_conductivity_ratio, 0.0, 100.0);
  require_in_range("solver.neighbour_skin", o.neighbour_skin, 0.0, 0.5);
  if (!(o.max_dt_s > 0)) throw InvalidArgument("solver.max_dt_s", "must be > 0 (infinity = no bound)");
  if (o.pair_precision != PairPrecision::kDouble && o.pair_precision != PairPrecision::kFloat)
    throw InvalidArgument("solver.pair_precision", "must be kDouble or kFloat");
  require_in_range("solver.threads", o.threads, 0, 1024);
}

}  // namespace sphcut::sph
