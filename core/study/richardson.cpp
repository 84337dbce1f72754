#include "core/study/richardson.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "core/common/error.hpp"

namespace sphcut::study {
namespace {

double relative(double a, double ref) {
  const double scale = std::max(std::abs(ref), 1e-300);
  return std::abs(a - ref) / scale;
}

std::size_t finest_index(const std::vector<Level>& levels) {
  std::size_t k = 0;
  for (std::size_t i = 1; i < levels.size(); ++i)
    if (levels[i].spacing < levels[k].spacing) k = i;
  return k;
}

void check(const std::vector<Level>& levels, std::size_t min_count) {
  if (levels.size() < min_count)
    throw InvalidArgument("levels", "needs at least " + std::to_string(min_count) + " resolutions");
  for (std::size_t i = 0; i < levels.size(); ++i) {
    if (!(levels[i].spacing > 0) || !std::isfinite(levels[i].spacing))
      throw InvalidArgument("levels", "spacing of level " + std::to_string(i) + " must be finite and > 0");
    if (!std::isfinite(levels[i].value))
      throw InvalidArgument("levels", "value of level " + std::to_string(i) + " must be finite");
    for (std::size_t j = 0; j < i; ++j)
      if (levels[i].spacing == levels[j].spacing)
        throw InvalidArgument("levels", "spacings must be distinct");
  }
}

}  // namespace

std::vector<double> error_against_finest(const std::vector<Level>& levels) {
  check(levels, 1);
  const double ref = levels[finest_index(levels)].value;
  std::vector<double> e;
  for (const auto& l : levels) e.push_back(relative(l.value, ref));
  return e;
}

RichardsonEstimate richardson(const std::vector<Level>& levels) {
  check(levels, 3);
  std::vector<std::size_t> order(levels.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](auto a, auto b) { return levels[a].spacing < levels[b].spacing; });
  const double s1 = levels[order[0]].spacing, s2 = levels[order[1]].spacing, s3 = levels[order[2]].spacing;
  const double f1 = levels[order[0]].value, f2 = levels[order[1]].value, f3 = levels[order[2]].value;

  RichardsonEstimate r;
  r.extrapolated = f1;
  r.observed_order = std::numeric_limits<double>::quiet_NaN();
  const double d21 = f2 - f1, d32 = f3 - f2;
  const double tiny = 1e-12 * std::max({std::abs(f1), std::abs(f2), std::abs(f3), 1e-300});
  if (std::abs(d21) <= tiny && std::abs(d32) <= tiny) {
    r.valid = true;  // converged to round-off: any order fits; the error is zero
    r.observed_order = std::numeric_limits<double>::infinity();
  } else if (std::abs(d21) <= tiny || d21 * d32 <= 0) {
    r.note = "three finest levels not monotone: order undefined, errors are against the finest";
  } else {
    // Solve (f3 - f2)/(f2 - f1) = (s3^p - s2^p)/(s2^p - s1^p) for p by bisection; the right side
    // grows monotonically with p (it is (s3/s2)^p-like), so one root at most.
    const double target = d32 / d21;
    auto g = [&](double p) { return (std::pow(s3, p) - std::pow(s2, p)) / (std::pow(s2, p) - std::pow(s1, p)); };
    double lo = 0.05, hi = 10.0;
    if (target < g(lo) || target > g(hi)) {
      r.note = "observed order outside [0.05, 10]: errors are against the finest";
    } else {
      for (int it = 0; it < 200; ++it) {
        const double mid = 0.5 * (lo + hi);
        (g(mid) < target ? lo : hi) = mid;
      }
      const double p = 0.5 * (lo + hi);
      r.valid = true;
      r.observed_order = p;
      // f1 = f0 + C s1^p, f2 = f0 + C s2^p  ->  C = d21 / (s2^p - s1^p).
      r.extrapolated = f1 - d21 / (std::pow(s2, p) - std::pow(s1, p)) * std::pow(s1, p);
    }
  }
  for (const auto& l : levels) r.relative_error.push_back(relative(l.value, r.extrapolated));
  return r;
}

}  // namespace sphcut::study
