#include "core/sph/cutting/steady_state.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/common/error.hpp"

namespace sphcut::sph {
namespace {
double mean_of(const std::vector<double>& v, std::size_t b, std::size_t e) {
  double s = 0;
  for (std::size_t i = b; i < e; ++i) s += v[i];
  return e > b ? s / double(e - b) : 0.0;
}

// Least-squares slope of y against its index, and the slope's standard error.
void trend(const double* y, std::size_t count, double& slope, double& slope_se) {
  const double n = double(count);
  double mx = (n - 1) / 2, my = 0;
  for (std::size_t i = 0; i < count; ++i) my += y[i];
  my /= n;
  double sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < count; ++i) {
    sxx += (i - mx) * (i - mx);
    sxy += (i - mx) * (y[i] - my);
  }
  slope = sxy / sxx;
  double rss = 0;
  for (std::size_t i = 0; i < count; ++i) {
    const double r = y[i] - my - slope * (i - mx);
    rss += r * r;
  }
  slope_se = n > 2 ? std::sqrt(rss / (n - 2) / sxx) : 0.0;
}
}  // namespace

BatchMeans batch_means(const std::vector<double>& v, std::size_t begin, std::size_t end, int batches) {
  if (end > v.size() || begin >= end) throw InvalidArgument("window", "empty or out of range");
  const std::size_t n = end - begin;
  const int nb = std::max(1, std::min<int>(batches, int(n / 2)));
  BatchMeans out;
  out.batches = nb;
  out.mean = mean_of(v, begin, end);
  if (nb < 2) return out;
  std::vector<double> m(nb);
  for (int k = 0; k < nb; ++k) m[k] = mean_of(v, begin + n * k / nb, begin + n * (k + 1) / nb);
  const double mm = mean_of(m, 0, m.size());
  double ss = 0;
  for (double x : m) ss += (x - mm) * (x - mm);
  out.stderr_ = std::sqrt(ss / (nb - 1) / nb);
  return out;
}

SteadyWindow find_steady_window(const std::vector<double>& v, const SteadyOptions& o) {
  require_in_open_range("tolerance", o.tolerance, 0, 1);
  require_in_open_range("min_fraction", o.min_fraction, 0, 1);
  if (o.blocks < 8) throw InvalidArgument("blocks", "must be >= 8");
  const std::size_t n = v.size();
  SteadyWindow w;
  w.end = n;
  if (n == 0) return w;
  // MSER truncation (White 1997) on batches: the start minimising var(tail) / len(tail)^2 trades
  // the bias of keeping the transient against the variance of a short window.
  const std::size_t nb = std::min<std::size_t>(n, std::size_t(std::max(o.blocks, 8)) * 5);
  std::vector<double> block(nb);
  for (std::size_t k = 0; k < nb; ++k) block[k] = mean_of(v, n * k / nb, n * (k + 1) / nb);
  const std::size_t last_start = std::size_t(std::floor(nb * (1 - o.min_fraction)));
  double best = std::numeric_limits<double>::infinity();
  std::size_t best_s = last_start;
  double sum = 0, sum2 = 0;  // running tail sums, from the end
  for (std::size_t s = nb; s-- > 0;) {
    sum += block[s], sum2 += block[s] * block[s];
    if (s > last_start) continue;
    const double len = double(nb - s);
    const double var = std::max(0.0, sum2 - sum * sum / len);
    const double mser = var / (len * len);
    if (mser <= best) best = mser, best_s = s;
  }
  // Steady only if the window shows no trend beyond tolerance*|mean| plus twice its own error.
  double scale = 0;
  for (double b : block) scale = std::max(scale, std::abs(b));
  auto passes = [&](std::size_t start) {
    const std::size_t len = nb - start;  // the window's blocks, block[start..nb)
    if (len < 4) return false;
    double slope, slope_se;
    trend(block.data() + start, len, slope, slope_se);
    const double drift = std::abs(slope) * len;
    return drift <= o.tolerance * std::max(std::abs(mean_of(v, n * start / nb, n)), 1e-6 * scale) +
                        2 * slope_se * len;
  };
  // MSER favours long tails (len^2), so a slow rise of the forces (a cut still building its chip)
  // can pull its start into the rise, and that window fails the trend test. The transient then
  // ends later: the longest tail after the MSER start that passes the test is the window.
  std::size_t start = best_s;
  while (!(w.found = passes(start)) && start < last_start) ++start;
  if (!w.found) start = best_s;
  w.begin = n * start / nb;
  const auto bm = batch_means(v, w.begin, n);
  w.mean = bm.mean, w.stderr_ = bm.stderr_;
  return w;
}

BatchMeans window_stats(const std::vector<double>& v, const SteadyWindow& w) {
  return batch_means(v, w.begin, std::min(w.end, v.size()));
}

bool forces_steady(const std::vector<double>& fc, const std::vector<double>& ft, double tolerance,
                   std::size_t min_window_samples) {
  require_in_open_range("tolerance", tolerance, 0, 1);
  if (fc.size() != ft.size()) throw InvalidArgument("ft", "must have as many samples as fc");
  constexpr int kBatches = 10;
  if (fc.size() < std::max<std::size_t>(min_window_samples, 2 * kBatches)) return false;
  SteadyOptions o;
  o.tolerance = tolerance;
  for (const auto* v : {&fc, &ft}) {
    const SteadyWindow w = find_steady_window(*v, o);
    if (!w.found || w.end - w.begin < std::max<std::size_t>(min_window_samples, 2 * kBatches)) return false;
    // Stricter than the reporting test: stop only when the drift across the window is below the
    // tolerance with its uncertainty added (upper 2-sigma bound, on batch means because the
    // samples are correlated), and the mean is known to +-tolerance.
    std::vector<double> m(kBatches);
    const std::size_t n = w.end - w.begin;
    for (int k = 0; k < kBatches; ++k) m[k] = mean_of(*v, w.begin + n * k / kBatches, w.begin + n * (k + 1) / kBatches);
    double slope, slope_se;
    trend(m.data(), m.size(), slope, slope_se);
    const double allowed = tolerance * std::abs(w.mean);
    if ((std::abs(slope) + 2 * slope_se) * kBatches > allowed) return false;
    if (2 * w.stderr_ > allowed) return false;
  }
  return true;
}

double relative_trend(const std::vector<double>& t, const std::vector<double>& v) {
  const std::size_t n = std::min(t.size(), v.size());
  if (n < 3) return 0;
  double t_mean = 0, v_mean = 0;
  for (std::size_t i = 0; i < n; ++i) t_mean += t[i], v_mean += v[i];
  t_mean /= double(n), v_mean /= double(n);
  double stt = 0, stv = 0;
  for (std::size_t i = 0; i < n; ++i)
    stt += (t[i] - t_mean) * (t[i] - t_mean), stv += (t[i] - t_mean) * (v[i] - v_mean);
  if (stt <= 0 || v_mean == 0) return 0;
  const auto [lo, hi] = std::minmax_element(t.begin(), t.begin() + std::ptrdiff_t(n));
  return stv / stt * (*hi - *lo) / std::abs(v_mean);
}

WindowSamples window_samples(const std::vector<double>& t, const std::vector<double>& v, double window_start,
                             double t_last, double v_last) {
  std::vector<double> ts, vs;
  for (std::size_t k = 0; k < std::min(t.size(), v.size()); ++k)
    if (t[k] >= window_start && v[k] > 0) ts.push_back(t[k]), vs.push_back(v[k]);
  if (v_last > 0) ts.push_back(t_last), vs.push_back(v_last);
  WindowSamples w;
  if (vs.empty()) return w;
  for (double x : vs) w.mean += x;
  w.count = vs.size();
  w.mean /= double(w.count);
  w.drift = relative_trend(ts, vs);
  return w;
}

}  // namespace sphcut::sph
