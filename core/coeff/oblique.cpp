#include "core/coeff/oblique.hpp"

#include <cmath>
#include <numbers>

#include "core/common/error.hpp"

namespace sphcut::coeff {
namespace {
constexpr double kDeg = std::numbers::pi / 180.0;
}

void validate(const OrthogonalParameters& p) {
  require_positive("shear_stress_mpa", p.shear_stress_mpa);
  require_in_open_range("shear_angle_deg", p.shear_angle_deg, 0.0, 90.0);
  require_in_range("friction_angle_deg", p.friction_angle_deg, 0.0, 89.0);
  require_in_open_range("rake_deg", p.rake_deg, -45.0, 45.0);
}

ObliqueCoefficients oblique_coefficients(const OrthogonalParameters& p, double helix_deg) {
  validate(p);
  require_in_range("helix_deg", helix_deg, 0.0, 80.0);
  const double phi = p.shear_angle_deg * kDeg;
  const double alpha = p.rake_deg * kDeg;
  const double i = helix_deg * kDeg;
  const double eta = i;  // Stabler's rule: chip flow angle = inclination
  const double beta_n = std::atan(std::tan(p.friction_angle_deg * kDeg) * std::cos(eta));
  const double tan_i = std::tan(i), tan_eta = std::tan(eta);
  const double d =
      std::sqrt(std::pow(std::cos(phi + beta_n - alpha), 2) + std::pow(tan_eta * std::sin(beta_n), 2));
  const double base = p.shear_stress_mpa / std::sin(phi) / d;
  ObliqueCoefficients k{};
  k.ktc_n_per_mm2 = base * (std::cos(beta_n - alpha) + tan_i * tan_eta * std::sin(beta_n));
  k.krc_n_per_mm2 = base / std::cos(i) * std::sin(beta_n - alpha);
  k.kac_n_per_mm2 = base * (std::cos(beta_n - alpha) * tan_i - tan_eta * std::sin(beta_n));
  k.beta_n_deg = beta_n / kDeg;
  return k;
}

}  // namespace sphcut::coeff
