#pragma once
// Richardson extrapolation of a quantity computed at several resolutions: the observed order of
// convergence from the three finest levels, the extrapolated (zero-spacing) value and each
// level's estimated error against it. Spacings need not form a constant ratio.
#include <string>
#include <vector>

namespace sphcut::study {

/// One level of a sweep: particle spacing (any unit, > 0) and the value computed there.
struct Level {
  double spacing;
  double value;
};

/// Result of richardson(). When the three finest values do not converge monotonically
/// (differences change sign, or no order in [0.05, 10] fits), `valid` is false, the
/// extrapolated value is the finest one and the estimated errors are those against the finest.
struct RichardsonEstimate {
  bool valid = false;
  double observed_order = 0;    ///< p in value(s) = value0 + C s^p (NaN when not valid)
  double extrapolated = 0;      ///< value0, the estimate at zero spacing
  std::vector<double> relative_error;  ///< |value_i - value0| / |value0| per level, input order
  std::string note;             ///< why not valid, empty when valid
};

/// Needs >= 3 levels with distinct spacings > 0 and finite values; otherwise InvalidArgument
/// ("levels"). With exactly the three finest used for p and value0.
RichardsonEstimate richardson(const std::vector<Level>& levels);

/// Relative difference of each level against the finest (smallest spacing) one.
std::vector<double> error_against_finest(const std::vector<Level>& levels);

}  // namespace sphcut::study
