#pragma once
// Material laws for the SPH solver: Johnson-Cook flow stress (optionally with the TANH model's
// flow softening) plus elastic, thermal and EOS constants. The built-in library holds the laws
// of shared/reference §1 (and Ti6Al4V-TANH) by name; any user set passes through validate()
// first. All SI units.
#include <string>
#include <vector>

namespace sphcut::sph {

/// Flow softening of the TANH model (Calamaz, Coupard & Girot 2008), a factor on the JC law:
/// B eps^n becomes B eps^n exp(-eps^a), and the product gains D + (1 - D) tanh(1 / (eps + S)^c)
/// with D = 1 - (T/Tm)^d and S = (T/Tm)^b (absolute temperatures). Past a strain that falls as
/// the material heats the flow stress drops towards D times the JC value: the softening (dynamic
/// recrystallisation) that lets a continuum model of Ti6Al4V form the shear bands of a
/// segmented chip. Off, the law is plain JC to the bit.
struct TanhSoftening {
  bool enabled = false;
  double a = 0;  ///< exponent of the hardening term's decay exp(-eps^a), in (0, 10]
  double b = 0;  ///< temperature exponent of the strain offset S, in (0, 10]
  double c = 0;  ///< exponent of the softening onset, in (0, 50]
  double d = 0;  ///< temperature exponent of the softened floor D, in (0, 10]
};

/// Johnson-Cook flow stress sigma_y = (A + B eps^n)(1 + C ln(epsdot/epsdot0))(1 - T*^m),
/// T* = (T - Tr)/(Tm - Tr), times the TANH factor when `tanh` is enabled.
struct JohnsonCook {
  double a_pa = 0;              ///< initial yield stress A, > 0
  double b_pa = 0;              ///< hardening modulus B, >= 0
  double n = 1;                 ///< hardening exponent, in (0, 2]
  double c = 0;                 ///< strain-rate sensitivity, in [0, 1]
  double m = 1;                 ///< thermal-softening exponent, > 0
  double tm_k = 1000;           ///< melting temperature, > tr_k
  double tr_k = 293;            ///< reference (room) temperature, > 0
  double eps_rate0_per_s = 1.0; ///< reference plastic strain rate, > 0
  TanhSoftening tanh;           ///< optional flow softening (off: plain JC)
};

/// Equation of state for the pressure.
enum class EosKind {
  kLinear,        ///< p = K (rho/rho0 - 1): isothermal, adequate for metals in cutting
  kMieGruneisen,  ///< shock Hugoniot (c0, s) plus Grueneisen gamma0 thermal term
};

/// One material: name, JC law, elastic, thermal and EOS constants.
struct Material {
  std::string name;                    ///< library key or a user label
  JohnsonCook jc;                      ///< flow stress law
  double youngs_pa = 0;                ///< Young's modulus E, > 0
  double poisson = 0.3;                ///< Poisson ratio, in (0, 0.5)
  double density_kg_m3 = 0;            ///< reference density rho0, > 0
  double cp_j_per_kg_k = 0;            ///< specific heat, > 0
  double conductivity_w_per_m_k = 0;   ///< thermal conductivity, >= 0
  double taylor_quinney = 0.9;         ///< fraction of plastic work turned into heat, in [0, 1]
  EosKind eos = EosKind::kLinear;      ///< which EOS gives the pressure
  double mg_s = 1.4;                   ///< Mie-Grueneisen Hugoniot slope s (Us = c0 + s up), >= 0
  double mg_gamma0 = 2.0;              ///< Mie-Grueneisen coefficient gamma0, >= 0
  /// mg_s and mg_gamma0 are the law's own (every library entry; a custom law that gives them),
  /// not the placeholders above: what a cut needs before it runs the Mie-Grueneisen EOS.
  bool hugoniot_given = false;
  bool plastic = true;                 ///< false = purely elastic (verification cases)
  std::string source;                  ///< where the numbers come from (library entries)

  double bulk_modulus_pa() const;      ///< K = E / (3 (1 - 2 nu))
  double shear_modulus_pa() const;     ///< G = E / (2 (1 + nu))
  double sound_speed_m_per_s() const;  ///< c0 = sqrt((K + 4G/3) / rho0), the longitudinal wave speed
};

/// The built-in laws of shared/reference §1: "Al6061-T6", "AA7075-T6", "Ti6Al4V",
/// "Ti6Al4V-Johnson", "AISI1045", "OFHC-Cu"; and "Ti6Al4V-TANH" (Johnson's law with the TANH
/// softening, not in the reference).
const std::vector<Material>& material_library();

/// The six laws of shared/reference §1 alone, in library order: what the stability matrices span
/// (their case lists, and the results measured on them, stay those of the reference laws).
const std::vector<Material>& reference_material_library();

/// The library material called `name` (exact match); NotFound listing the known names otherwise.
const Material& find_material(const std::string& name);

/// Throws InvalidArgument naming the first bad field (e.g. "jc.a_pa", "poisson") and its range.
void validate(const Material& material);

/// Johnson-Cook flow stress (Pa) at plastic strain eps_p, plastic rate (1/s) and temperature (K).
/// Rates below epsdot0 give no rate term; T >= Tm gives zero (melted).
double jc_flow_stress_pa(const JohnsonCook& jc, double eps_p, double eps_rate_per_s, double temperature_k);

/// The strain part of the flow stress (Pa) at one temperature (K): A + B eps^n, or with the TANH
/// softening (A + B eps^n exp(-eps^a)) (D + (1 - D) tanh((eps + S)^-c)). The temperature's terms
/// D and S are worked out once, since the radial return's Newton iteration varies eps alone.
class StrainTerm {
 public:
  StrainTerm(const JohnsonCook& jc, double temperature_k);
  /// At plastic strain eps_p (>= 0); `slope` receives the derivative in eps_p (0 at eps_p = 0,
  /// where eps^n has none for n < 1).
  double operator()(double eps_p, double& slope) const;
  /// D at this temperature: the least the TANH factor can be (1 without the softening).
  double floor() const { return softened_; }

 private:
  const JohnsonCook& jc_;
  double softened_ = 1.0, offset_ = 0.0;  // D and S of the TANH factor
};

/// StrainTerm(jc, temperature_k)(eps_p, slope) in one call.
double strain_term_pa(const JohnsonCook& jc, double eps_p, double temperature_k, double& slope);

/// The least the TANH factor can be at temperatures up to temperature_k: D = 1 - (T/Tm)^d
/// (1 without the softening). A lower bound on the flow stress for the elastic screen.
double tanh_floor(const JohnsonCook& jc, double temperature_k);

}  // namespace sphcut::sph
