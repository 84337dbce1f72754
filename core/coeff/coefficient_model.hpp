#pragma once
// The six cutting coefficients of seed eq. 1 along a cutting edge: either six constants (e.g.
// Altintas' mechanistic slot values) or derived per edge element from orthogonal parameters and
// the local helix angle i(z) through the oblique transform.
#include <string>

#include "core/coeff/oblique.hpp"

namespace sphcut::coeff {

/// Shearing coefficients (N/mm^2, on h db) and edge coefficients (N/mm, on the edge length dS).
struct CuttingCoefficients {
  double ktc_n_per_mm2 = 0, krc_n_per_mm2 = 0, kac_n_per_mm2 = 0;
  double kte_n_per_mm = 0, kre_n_per_mm = 0, kae_n_per_mm = 0;
};

/// Edge coefficients measured in orthogonal cutting (seed eq. 5); kae usually 0.
struct EdgeCoefficients {
  double kte_n_per_mm = 0, kre_n_per_mm = 0, kae_n_per_mm = 0;
};

class CoefficientModel {
 public:
  /// Default: constant zero coefficients (predicts zero force); use the factories.
  CoefficientModel() = default;
  /// The same six numbers at every helix angle. All must be finite.
  static CoefficientModel constant(const CuttingCoefficients& k);
  /// Shearing coefficients from the oblique transform at each local helix; edge ones constant.
  static CoefficientModel from_orthogonal(const OrthogonalParameters& p, const EdgeCoefficients& edge);

  bool is_constant() const { return constant_; }
  const CuttingCoefficients& constant_values() const { return constant_values_; }
  const OrthogonalParameters& orthogonal() const { return orthogonal_; }
  const EdgeCoefficients& edge() const { return edge_; }

  /// Coefficients for an edge element whose local helix angle is helix_deg (in [0, 80]).
  CuttingCoefficients at_helix_deg(double helix_deg) const;

  /// Throws InvalidArgument ("coefficients.ktc", "orthogonal.shear_angle_deg", ...) if out of range.
  void validate() const;

  /// One line for reports, e.g. "orthogonal(tau_s=375 MPa, phi_c=33.7 deg, ...)".
  std::string describe() const;

 private:
  bool constant_ = true;
  CuttingCoefficients constant_values_{};
  OrthogonalParameters orthogonal_{};
  EdgeCoefficients edge_{};
};

}  // namespace sphcut::coeff
