#include "core/sph/plasticity.hpp"

#include <cmath>

namespace sphcut::sph {

double von_mises_pa(const Deviatoric& s) {
  const double j2 = 0.5 * (s.sxx * s.sxx + s.syy * s.syy + s.szz * s.szz) + s.sxy * s.sxy;
  return std::sqrt(3.0 * j2);
}

ReturnResult radial_return(Deviatoric& s, const JohnsonCook& jc, double g_pa, double eps_p, double temperature_k,
                           double dt_s, bool use_rate, bool use_thermal) {
  ReturnResult out;
  const double t_k = use_thermal ? temperature_k : jc.tr_k;
  const double trial = von_mises_pa(s);
  auto flow = [&](double d_eps) {
    const double rate = use_rate ? d_eps / dt_s : 0.0;
    return jc_flow_stress_pa(jc, eps_p + d_eps, rate, t_k);
  };
  const double y0 = flow(0.0);
  out.flow_stress_pa = y0;
  if (trial <= y0) return out;
  // f(d) = trial - 3 G d - sigma_y(d): f(0) > 0, f(trial/3G) <= 0. Newton inside the bracket,
  // bisection when Newton leaves it. Derivative of sigma_y by a one-sided finite difference.
  double lo = 0.0, hi = trial / (3.0 * g_pa);
  double d = (trial - y0) / (3.0 * g_pa);
  for (int it = 0; it < 40; ++it) {
    const double f = trial - 3.0 * g_pa * d - flow(d);
    if (f > 0) lo = d; else hi = d;
    if (std::abs(f) <= 1e-10 * trial || hi - lo <= 1e-14 * hi) break;
    const double step = 1e-7 * std::max(d, 1e-12);
    const double df = -3.0 * g_pa - (flow(d + step) - flow(d)) / step;
    double next = d - f / df;
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    d = next;
  }
  const double y = std::max(0.0, trial - 3.0 * g_pa * d);
  const double scale = trial > 0 ? y / trial : 0.0;
  s.sxx *= scale;
  s.syy *= scale;
  s.szz *= scale;
  s.sxy *= scale;
  out.d_eps_p = d;
  out.flow_stress_pa = y;
  return out;
}

}  // namespace sphcut::sph
