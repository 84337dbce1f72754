#pragma once
// Heat sources and conduction. Conduction by the Brookshaw/Cleary SPH Laplacian:
// dT_a/dt = 1/(rho_a cp) sum_b (m_b/rho_b) (4 k_a k_b/(k_a+k_b)) (T_a - T_b) (x_ab . grad W_ab)/(r^2 +
// eta^2); the factor 2k is the material's, and a pair with a tool particle of another conductivity carries
// the harmonic mean of the two relative to it (PassInputsT::conductivity_ratio; 1 between equals).
namespace sphcut::sph {

/// Pair term of the conduction sum (K/m^2, before the 2k/(rho_a cp) factor): V_b T_ab F r^2/(r^2+eta^2),
/// with inv_r2e = 1/(r^2 + eta^2).
template <class Real>  // double, or float in the float pair sums
inline Real conduction_pair(Real volume_b, Real t_ab, Real f_kernel, Real r2, Real inv_r2e) {
  return volume_b * t_ab * f_kernel * r2 * inv_r2e;
}

/// Temperature rise (K) from plastic work: beta sigma_y d_eps / (rho cp).
inline double plastic_heating_k(double taylor_quinney, double flow_stress_pa, double d_eps_p, double rho,
                                double cp) {
  return taylor_quinney * flow_stress_pa * d_eps_p / (rho * cp);
}

}  // namespace sphcut::sph
