#pragma once
// "Nice" axis ticks (1, 2, 2.5, 5 x 10^k steps; decades on log axes) and their text labels.
#include <string>
#include <vector>

namespace sphcut::io {

/// Tick positions with labels, and the axis range they were chosen for.
struct Ticks {
  double lo = 0.0, hi = 1.0;        ///< axis range (data units; not log10 on log axes)
  std::vector<double> values;       ///< tick positions, ascending, all within [lo, hi]
  std::vector<std::string> labels;  ///< one label per tick
};

/// About `target_count` (>= 2) ticks over [lo, hi]. With `expand`, the range grows to the enclosing
/// tick multiples (for plot axes); without, ticks stay inside [lo, hi] (for colour bars).
/// A degenerate or non-finite range is widened so that the result is always usable.
Ticks linear_ticks(double lo, double hi, int target_count = 6, bool expand = true);

/// Ticks at multiples of a given `step` (> 0) over [lo, hi], expanded to them with `expand`.
/// Falls back to linear_ticks when the step would give more than 200 ticks.
Ticks linear_ticks_with_step(double lo, double hi, double step, bool expand = true);

/// Decade ticks for a log axis over [lo, hi] (both > 0; otherwise [1, 10] is used); the range grows
/// to whole decades. Spans under two decades also get 2x and 5x ticks; long spans skip decades.
Ticks log_ticks(double lo, double hi);

/// Short label for a tick value on a grid of spacing `step` (> 0): "0", "2.5", "-40", "1.2e-05".
std::string format_tick(double value, double step);

}  // namespace sphcut::io
