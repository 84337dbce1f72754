#include "core/study/ensemble_stat.hpp"

#include <cmath>
#include <limits>

#include "core/common/error.hpp"

namespace sphcut::study {

EnsembleStat ensemble_stat(const std::vector<double>& values) {
  if (values.empty()) throw InvalidArgument("values", "needs at least one realisation");
  EnsembleStat s;
  s.n = int(values.size());
  for (double v : values) s.mean += v;
  s.mean /= s.n;
  if (s.n < 2) {
    s.sd = s.stderr_ = std::numeric_limits<double>::quiet_NaN();
    return s;
  }
  double ss = 0;
  for (double v : values) ss += (v - s.mean) * (v - s.mean);
  s.sd = std::sqrt(ss / (s.n - 1));
  s.stderr_ = s.sd / std::sqrt(double(s.n));
  return s;
}

EnsembleStat ensemble_stat_of_measured(const std::vector<double>& values) {
  std::vector<double> measured;
  for (double v : values)
    if (v > 0) measured.push_back(v);
  if (measured.empty()) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    return {0, 0.0, nan, nan};
  }
  return ensemble_stat(measured);
}

}  // namespace sphcut::study
