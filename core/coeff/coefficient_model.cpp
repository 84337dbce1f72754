#include "core/coeff/coefficient_model.hpp"

#include <sstream>

#include "core/common/error.hpp"

namespace sphcut::coeff {

CoefficientModel CoefficientModel::constant(const CuttingCoefficients& k) {
  CoefficientModel m;
  m.constant_ = true;
  m.constant_values_ = k;
  m.validate();
  return m;
}

CoefficientModel CoefficientModel::from_orthogonal(const OrthogonalParameters& p,
                                                   const EdgeCoefficients& edge) {
  CoefficientModel m;
  m.constant_ = false;
  m.orthogonal_ = p;
  m.edge_ = edge;
  m.validate();
  return m;
}

void CoefficientModel::validate() const {
  if (constant_) {
    // Bounds far past any material (Ktc of hardened steel ~5e3 N/mm2), short of overflowing the
    // forces. Ktc pushes against the cut, so it is not negative; the others may take either sign
    // (the seed's Kac is -725, and a fit of scattered runs can give a negative edge term).
    const auto& k = constant_values_;
    require_in_range("coefficients.ktc", k.ktc_n_per_mm2, 0.0, 1e6);
    require_in_range("coefficients.krc", k.krc_n_per_mm2, -1e6, 1e6);
    require_in_range("coefficients.kac", k.kac_n_per_mm2, -1e6, 1e6);
    require_in_range("coefficients.kte", k.kte_n_per_mm, -1e5, 1e5);
    require_in_range("coefficients.kre", k.kre_n_per_mm, -1e5, 1e5);
    require_in_range("coefficients.kae", k.kae_n_per_mm, -1e5, 1e5);
    return;
  }
  try {
    coeff::validate(orthogonal_);
  } catch (const InvalidArgument& e) {
    throw InvalidArgument("orthogonal." + e.field(), e.message());
  }
  // Fitted edge forces may come out of either sign from scattered runs: bounded, not signed.
  require_in_range("orthogonal.kte", edge_.kte_n_per_mm, -1e5, 1e5);
  require_in_range("orthogonal.kre", edge_.kre_n_per_mm, -1e5, 1e5);
  require_in_range("orthogonal.kae", edge_.kae_n_per_mm, -1e5, 1e5);
}

CuttingCoefficients CoefficientModel::at_helix_deg(double helix_deg) const {
  if (constant_) return constant_values_;
  const ObliqueCoefficients o = oblique_coefficients(orthogonal_, helix_deg);
  return {o.ktc_n_per_mm2,    o.krc_n_per_mm2,    o.kac_n_per_mm2,
          edge_.kte_n_per_mm, edge_.kre_n_per_mm, edge_.kae_n_per_mm};
}

std::string CoefficientModel::describe() const {
  std::ostringstream s;
  if (constant_) {
    const auto& k = constant_values_;
    s << "constant(ktc=" << k.ktc_n_per_mm2 << ", krc=" << k.krc_n_per_mm2 << ", kac=" << k.kac_n_per_mm2
      << " N/mm^2; kte=" << k.kte_n_per_mm << ", kre=" << k.kre_n_per_mm << ", kae=" << k.kae_n_per_mm
      << " N/mm)";
  } else {
    const auto& p = orthogonal_;
    s << "orthogonal(tau_s=" << p.shear_stress_mpa << " MPa, phi_c=" << p.shear_angle_deg
      << " deg, beta_a=" << p.friction_angle_deg << " deg, rake=" << p.rake_deg
      << " deg; kte=" << edge_.kte_n_per_mm << ", kre=" << edge_.kre_n_per_mm
      << ", kae=" << edge_.kae_n_per_mm << " N/mm) + oblique transform per i(z)";
  }
  return s.str();
}

}  // namespace sphcut::coeff
