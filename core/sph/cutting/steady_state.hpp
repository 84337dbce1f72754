#pragma once
// Steady-state detection and error bars for noisy, autocorrelated force histories.
#include <cstddef>
#include <vector>

namespace sphcut::sph {

/// Mean and standard error of a correlated series by batch means: the window is cut into
/// `batches` contiguous batches whose means are nearly independent when a batch is much longer
/// than the correlation time; stderr = std(batch means) / sqrt(batches).
struct BatchMeans {
  double mean = 0, stderr_ = 0;
  int batches = 0;
};
BatchMeans batch_means(const std::vector<double>& values, std::size_t begin, std::size_t end, int batches = 10);

struct SteadyOptions {
  double tolerance = 0.05;     ///< allowed relative drift of the mean across the window, (0, 1)
  double min_fraction = 0.2;   ///< shortest window as a fraction of the series, (0, 1)
  int blocks = 40;             ///< the start is resolved to 1/(5 blocks) of the series, >= 8
};

/// The detected steady window [begin, end) (sample indices; end = series end) and its mean.
struct SteadyWindow {
  bool found = false;          ///< false: no window passed; begin..end is then the last min_fraction
  std::size_t begin = 0, end = 0;
  double mean = 0, stderr_ = 0;
};

/// Window start by MSER truncation (White 1997: minimise var(tail)/len(tail)^2 over batch means,
/// start at most 1 - min_fraction into the series); `found` when the window's linear trend is
/// below tolerance*|mean| plus twice the trend's own standard error. When the MSER window fails
/// that test, later starts are tried (up to 1 - min_fraction): the first that passes is the window
/// (a slow rise can pull MSER's start into it; session 9).
SteadyWindow find_steady_window(const std::vector<double>& values, const SteadyOptions& options = {});

/// Mean and batch-means standard error of `values` over a window found on another series.
BatchMeans window_stats(const std::vector<double>& values, const SteadyWindow& window);

/// Steady-stop test for a run in progress: true when Fc and Ft each have a steady window
/// (find_steady_window with drift tolerance `tolerance`) of at least `min_window_samples`
/// samples whose drift across the window, plus twice its standard error (trend of 10 batch
/// means), is below tolerance |mean|, and whose mean is known to +-tolerance (2 stderr).
bool forces_steady(const std::vector<double>& fc, const std::vector<double>& ft, double tolerance,
                   std::size_t min_window_samples);

/// Least-squares linear trend of samples v(t) across their time span, relative to their mean:
/// slope x (t_last - t_first) / |mean| (0 for fewer than 3 samples, equal times or a zero mean).
/// Why: the chip thickness is sampled, not binned, and can keep growing while the forces settle.
double relative_trend(const std::vector<double>& t, const std::vector<double>& v);

/// A sampled quantity over the steady window: the positive samples v(t) at t >= window_start plus
/// the last state's (t_last, v_last; left out when not positive), their mean, count and
/// relative_trend. Zero everywhere when none qualifies.
struct WindowSamples {
  double mean = 0;
  std::size_t count = 0;
  double drift = 0;
};
WindowSamples window_samples(const std::vector<double>& t, const std::vector<double>& v, double window_start,
                             double t_last, double v_last);

/// A chip whose thickness trends by more than this across the steady window is flagged.
inline constexpr double kChipDriftWarning = 0.05;

}  // namespace sphcut::sph
