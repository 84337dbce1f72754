#pragma once
// Shared set-up of the milling tests: the seed's Table 6 tool and coefficient sets.
#include <algorithm>
#include <cmath>

#include "core/milling/prediction.hpp"

namespace sphcut::milling::testing {

/// Altintas' slot coefficients quoted by the seed (§4.2, Fig. 12 comparison).
inline coeff::CoefficientModel altintas_coefficients() {
  return coeff::CoefficientModel::constant({2172.1, 848.90, -725.07, 17.29, 7.79, -6.63});
}

/// The seed's AA7075-T6 orthogonal parameters (Table 5, Kte = 15, Kre = 29 N/mm).
inline coeff::CoefficientModel seed_orthogonal_coefficients() {
  return coeff::CoefficientModel::from_orthogonal({375, 33.7, 38.7, 0}, {15, 29, 0});
}

/// Seed Table 6: ball R0 = 4 mm, 2 flutes, helix 30 deg, c = 0.15 mm, ap = 2 mm, full slot.
inline MillingRequest table6_request() {
  MillingRequest r;
  r.cutter = {CutterType::kBall, 8.0, 2, 30.0, 0.0, 0.0};
  r.feed_per_tooth_mm = 0.15;
  r.axial_depth_mm = 2.0;
  r.coefficients = seed_orthogonal_coefficients();
  return r;
}

/// RMS over the revolution of |F_a - F_b| (3D vector), divided by the peak |F_a|.
inline double rms_error_of_peak(const MillingPrediction& a, const MillingPrediction& b) {
  double peak = 0, sum = 0;
  for (size_t k = 0; k < a.fx_n.size(); ++k) {
    peak = std::max(peak, std::hypot(a.fx_n[k], a.fy_n[k], a.fz_n[k]));
    sum += std::pow(a.fx_n[k] - b.fx_n[k], 2) + std::pow(a.fy_n[k] - b.fy_n[k], 2) +
           std::pow(a.fz_n[k] - b.fz_n[k], 2);
  }
  return std::sqrt(sum / static_cast<double>(a.fx_n.size())) / peak;
}

}  // namespace sphcut::milling::testing
