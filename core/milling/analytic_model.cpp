#include "core/milling/analytic_model.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace sphcut::milling {

double default_analytic_element_mm(const Cutter& cutter) {
  return std::min(0.02, cutter.radius_mm() / 200.0);
}

ForceHistory analytic_forces(const CutGeometry& g) {
  ForceHistory out;
  out.resize(g.steps_per_rev);
  const size_t n = g.elements.size();
  // The flute lag is fixed per element: rotate by it with the angle-sum identities, so the inner
  // loop has no trigonometric calls.
  std::vector<double> cos_lag(n), sin_lag(n);
  for (size_t k = 0; k < n; ++k) {
    cos_lag[k] = std::cos(g.elements[k].lag_rad);
    sin_lag[k] = std::sin(g.elements[k].lag_rad);
  }
  const double pitch = 2 * std::numbers::pi / g.flutes;
  // Every flute sees the same cut: the forces repeat with the tooth period. Compute one period
  // (when the steps divide it) and tile it.
  const int period = g.steps_per_rev % g.flutes == 0 ? g.steps_per_rev / g.flutes : g.steps_per_rev;
  for (int s = 0; s < period; ++s) {
    double f[3] = {0, 0, 0}, torque = 0;
    for (int j = 0; j < g.flutes; ++j) {
      const double phi = s * g.step_rad + j * pitch;
      const double s0 = std::sin(phi), c0 = std::cos(phi);
      for (size_t k = 0; k < n; ++k) {
        const EdgeElement& e = g.elements[k];
        const double sin_psi = s0 * cos_lag[k] - c0 * sin_lag[k];
        const double cos_psi = c0 * cos_lag[k] + s0 * sin_lag[k];
        // Outward normal n = (sin k sin psi, sin k cos psi, -cos k); h = c f.n.
        const double h = g.feed_per_tooth_mm * (g.feed_x * e.sin_kappa * sin_psi - g.feed_z * e.cos_kappa);
        if (h <= 1e-12 * g.feed_per_tooth_mm) continue;  // round-off at psi = pi is not a cut
        const double x = e.r_mm * sin_psi, y = e.r_mm * cos_psi;
        if (!g.inside_wall(x, y) || e.z_mm > g.stock_top_z_mm(x)) continue;
        add_element_force(e, g.coefficients[k], sin_psi, cos_psi, h * e.db_mm, true, f, torque);
      }
    }
    out.fx_n[s] = f[0];
    out.fy_n[s] = f[1];
    out.fz_n[s] = f[2];
    out.torque_n_mm[s] = torque;
  }
  for (int s = period; s < g.steps_per_rev; ++s) {
    out.fx_n[s] = out.fx_n[s % period];
    out.fy_n[s] = out.fy_n[s % period];
    out.fz_n[s] = out.fz_n[s % period];
    out.torque_n_mm[s] = out.torque_n_mm[s % period];
  }
  return out;
}

}  // namespace sphcut::milling
