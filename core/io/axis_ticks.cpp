#include "core/io/axis_ticks.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace sphcut::io {
namespace {

// Fewest decimals (0..10) that represent `step` exactly enough for labels.
int decimals_for(double step) {
  for (int d = 0; d < 10; ++d) {
    const double scaled = step * std::pow(10.0, d);
    if (std::fabs(scaled - std::round(scaled)) < 1e-6 * std::max(1.0, scaled)) return d;
  }
  return 10;
}

std::string printf_string(const char* fmt, int precision, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, precision, v);
  return buf;
}

}  // namespace

std::string format_tick(double value, double step) {
  if (!(step > 0.0) || !std::isfinite(step)) step = std::fabs(value) > 0 ? std::fabs(value) : 1.0;
  if (std::fabs(value) < 1e-9 * step) return "0";
  const double mag = std::fabs(value);
  if (mag >= 1e5 || mag < 1e-3) {
    // Mantissa digits follow the step relative to the value's own exponent.
    const int exp10 = static_cast<int>(std::floor(std::log10(mag)));
    const int digits = std::clamp(decimals_for(step / std::pow(10.0, exp10)), 0, 6);
    std::string s = printf_string("%.*e", digits, value);
    // Compact the exponent: "1.5e+06" -> "1.5e6", "2e-05" -> "2e-5".
    const auto e = s.find('e');
    std::string mant = s.substr(0, e), ex = s.substr(e + 1);
    const bool neg = ex[0] == '-';
    ex = ex.substr(1);
    ex.erase(0, std::min(ex.find_first_not_of('0'), ex.size() - 1));
    return mant + "e" + (neg ? "-" : "") + ex;
  }
  return printf_string("%.*f", decimals_for(step), value);
}

Ticks linear_ticks(double lo, double hi, int target_count, bool expand) {
  if (!std::isfinite(lo) || !std::isfinite(hi)) lo = 0.0, hi = 1.0;
  if (lo > hi) std::swap(lo, hi);
  if (hi - lo <= 1e-12 * std::max(std::fabs(lo), std::fabs(hi))) {
    const double pad = lo == 0.0 ? 1.0 : 0.1 * std::fabs(lo);
    lo -= pad, hi += pad;
  }
  target_count = std::max(target_count, 2);
  const double raw = (hi - lo) / (target_count - 1);
  const double p10 = std::pow(10.0, std::floor(std::log10(raw)));
  double step = 10.0 * p10;
  for (double m : {1.0, 2.0, 2.5, 5.0}) {
    if (m * p10 >= raw * 0.999) {
      step = m * p10;
      break;
    }
  }
  return linear_ticks_with_step(lo, hi, step, expand);
}

Ticks linear_ticks_with_step(double lo, double hi, double step, bool expand) {
  if (!std::isfinite(lo) || !std::isfinite(hi) || !(hi > lo) || !(step > 0.0) || (hi - lo) / step > 200.0)
    return linear_ticks(lo, hi, 6, expand);
  Ticks t;
  const double first = std::ceil(lo / step - 1e-9), last = std::floor(hi / step + 1e-9);
  t.lo = expand ? std::min(lo, std::floor(lo / step + 1e-9) * step) : lo;
  t.hi = expand ? std::max(hi, std::ceil(hi / step - 1e-9) * step) : hi;
  const double k0 = expand ? std::floor(lo / step + 1e-9) : first;
  const double k1 = expand ? std::ceil(hi / step - 1e-9) : last;
  for (double k = k0; k <= k1 + 0.5; k += 1.0) {
    double v = k * step;
    if (std::fabs(v) < 1e-9 * step) v = 0.0;  // avoid "-0"
    t.values.push_back(v);
    t.labels.push_back(format_tick(v, step));
  }
  return t;
}

Ticks log_ticks(double lo, double hi) {
  if (!(lo > 0.0) || !(hi > 0.0) || !std::isfinite(lo) || !std::isfinite(hi)) lo = 1.0, hi = 10.0;
  if (lo > hi) std::swap(lo, hi);
  int d0 = static_cast<int>(std::floor(std::log10(lo) + 1e-9));
  int d1 = static_cast<int>(std::ceil(std::log10(hi) - 1e-9));
  if (d1 <= d0) d1 = d0 + 1;
  Ticks t;
  t.lo = std::pow(10.0, d0);
  t.hi = std::pow(10.0, d1);
  const int span = d1 - d0;
  const int every = span > 16 ? 4 : (span > 8 ? 2 : 1);
  auto label = [](double v, int d) {
    if (d >= -3 && d <= 4) return format_tick(v, std::pow(10.0, std::min(d, 0)));
    return format_tick(v, v);
  };
  for (int d = d0; d <= d1; ++d) {
    const double dec = std::pow(10.0, d);
    if ((d - d0) % every == 0) {
      t.values.push_back(dec);
      t.labels.push_back(label(dec, d));
    }
    if (span <= 2 && d < d1) {
      for (double m : {2.0, 5.0}) {
        t.values.push_back(m * dec);
        t.labels.push_back(label(m * dec, d));
      }
    }
  }
  return t;
}

}  // namespace sphcut::io
