#include "core/coeff/missing_chip_thickness.hpp"

#include <cmath>

#include "core/common/error.hpp"

namespace sphcut::coeff {

std::string fill_missing_chip_thickness(std::vector<OrthogonalSample>& samples) {
  double ratio_sum = 0;
  int measured = 0;
  for (const auto& s : samples)
    if (s.hc_mm > 0 && s.h_mm > 0) ratio_sum += s.h_mm / s.hc_mm, ++measured;
  std::string note;
  for (auto& s : samples) {
    if (s.hc_mm > 0) continue;
    if (measured == 0)
      throw FailedPrecondition(
          "no run measured a chip thickness: lengthen the cut (cut_length_mm) or refine the runs (particles_per_feed)");
    s.hc_mm = s.h_mm * measured / ratio_sum;
    note += "feed " + std::to_string(std::lround(s.h_mm * 1e3)) + " um measured no chip, used the mean chip ratio; ";
  }
  return note;
}

}  // namespace sphcut::coeff
