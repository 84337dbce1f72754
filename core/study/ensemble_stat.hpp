#pragma once
// Mean and standard error of the mean over ensemble realisations: the error bar of a chaotic
// run's answer is the spread across independent realisations, not one run's batch means.
#include <vector>

namespace sphcut::study {

struct EnsembleStat {
  int n = 0;
  double mean = 0;
  double sd = 0;       ///< sample standard deviation (n - 1); NaN when n < 2
  double stderr_ = 0;  ///< standard error of the mean, sd / sqrt(n); NaN when n < 2
};

/// Statistics of `values` (at least one, InvalidArgument "values" otherwise).
EnsembleStat ensemble_stat(const std::vector<double>& values);

/// Statistics of the strictly positive values only: a chip thickness of 0 means "not measured"
/// (the run ended before its chip left the primary zone), not a thin chip. n = 0, mean 0 and NaN
/// spread when no value is positive.
EnsembleStat ensemble_stat_of_measured(const std::vector<double>& values);

}  // namespace sphcut::study
