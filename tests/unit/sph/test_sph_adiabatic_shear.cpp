// Adiabatic shear localisation of Ti6Al4V (Lesuer JC) in a sheared layer: why the cut's chip
// does not segment starts here (core/sph/cutting/README.md, "Adiabatic shear localisation").
// A layer between 3 fixed rows and 3 rigid rows sliding at constant nominal rate, plastic heat
// only (no conduction, no AV heating). While homogeneous the layer must follow the adiabatic JC
// curve integrated by hand; past its peak (eps_p ~0.75) a hot row at mid-height must grow into a
// band, and without thermal softening the same hot row must stay diffuse.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>
#include <vector>

#include "core/sph/solver.hpp"
#include "sph_test_blocks.hpp"

namespace sphcut::sph {
namespace {

struct ShearSpec {
  double dx_m = 40e-6;
  int nx = 64, ny = 21;             // ny odd: a row at mid-height; nx ~3 ny: free ends far away
  int grip_rows = 3;                // pre-hardened rows next to each boundary
  double grip_eps_p = 2.0;          // their initial plastic strain (sigma_y ~3.2 GPa)
  double rate_per_s = 3e5;          // nominal engineering shear rate v / gap
  double d_temperature_k = 200;     // imperfection: peak temperature excess at mid-height,
                                    // Gaussian of half-width dx (+74 K on the next rows)
  double gamma_end = 2.0;           // nominal shear at the end
  int samples = 20;
  bool thermal_softening = true;
};

struct ShearSample {
  double gamma = 0;             // nominal shear v t / gap
  double time_s = 0;
  double tau_pa = 0;            // mean s_xy of the outer gauge rows (away from band and grips)
  double eps_outer = 0;         // their mean plastic strain
  double t_outer_k = 0;         // their mean temperature
  double eps_centre = 0;        // largest row median within 1 row of mid-height
  double eps_far = 0;           // median of the outer gauge rows' medians
  double fwhm_m = 0;            // full width at half maximum of (row median - eps_far)
};

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

// FWHM (in rows) of the profile above `base` around row `centre`, linear between rows.
double fwhm_rows(const std::vector<double>& prof, int centre, double base) {
  const double half = 0.5 * (prof[centre] - base);
  if (!(half > 0)) return 0;
  auto edge = [&](int dir) {
    int r = centre;
    while (r + dir >= 0 && r + dir < static_cast<int>(prof.size()) && prof[r + dir] - base > half) r += dir;
    if (r + dir < 0 || r + dir >= static_cast<int>(prof.size())) return static_cast<double>(r - centre);
    const double a = prof[r] - base, b = prof[r + dir] - base;
    return (r - centre) + dir * (a - half) / (a - b);
  };
  return edge(+1) - edge(-1);
}

std::vector<ShearSample> shear_layer(const ShearSpec& sp) {
  const double dx = sp.dx_m;
  const int nx = sp.nx, ny = sp.ny;
  const Material mat = find_material("Ti6Al4V");
  ParticleSet p;
  testing::add_block(p, nx, 3, dx, 0.0, 0.0, mat.density_kg_m3, ParticleKind::kFixed);
  testing::add_block(p, nx, ny, dx, 0.0, 3 * dx, mat.density_kg_m3, ParticleKind::kWorkpiece);
  testing::add_block(p, nx, 3, dx, 0.0, (3 + ny) * dx, mat.density_kg_m3, ParticleKind::kTool);
  const double gap = (ny + 1) * dx, v_top = sp.rate_per_s * gap;
  const int mid = (ny - 1) / 2;
  p.temperature_k.assign(p.size(), mat.jc.tr_k);
  p.eps_p.assign(p.size(), 0.0);
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != static_cast<std::uint8_t>(ParticleKind::kWorkpiece)) continue;
    const int row = static_cast<int>(p.id[i]) / nx - 3;
    // Linear initial velocity: no start-up shear wave.
    p.vx_m_per_s[i] = v_top * (row + 1) / (ny + 1.0);
    // A hot row alone is narrower than the kernel: it stayed a 1.4-1.7x bump (measured) instead of
    // growing; with its neighbours warm too it grows.
    const double z = row - mid;
    p.temperature_k[i] += sp.d_temperature_k * std::exp(-z * z);
    // Grips: next to the boundaries (one-sided sums) the layer was weakest and took the band
    // (measured: the row under the rigid rows reached eps_p 4-5 against ~0.7 mid-layer); hardened far
    // above the gauge's peak stress they stay elastic.
    if (row < sp.grip_rows || row >= ny - sp.grip_rows) p.eps_p[i] = sp.grip_eps_p;
  }
  SolverOptions opt;
  opt.threads = 1;
  opt.av_heating = false;               // plastic heat only, as the hand integration
  opt.heat_conduction = false;          // adiabatic
  opt.tool_shear_from_material = true;  // the rigid rows drag (a slipping wall drives nothing)
  opt.thermal_softening = sp.thermal_softening;
  Solver solver(std::move(p), mat, opt, dx);
  solver.set_tool_velocity(v_top, 0.0);
  const int lo = sp.grip_rows + 1, hi = ny - sp.grip_rows - 1;  // outer gauge rows: [lo, hi)
  std::vector<ShearSample> out;
  for (int k = 1; k <= sp.samples; ++k) {
    while (v_top * solver.time_s() < sp.gamma_end * k / sp.samples * gap) solver.step();
    const ParticleSet& s = solver.particles();
    std::vector<std::vector<double>> rows(ny);
    ShearSample o;
    o.time_s = solver.time_s();
    o.gamma = v_top * o.time_s / gap;
    int n_outer = 0;
    for (std::size_t i = 0; i < s.size(); ++i) {
      if (s.kind[i] != static_cast<std::uint8_t>(ParticleKind::kWorkpiece)) continue;
      const int col = s.id[i] % nx, row = s.id[i] / nx - 3;
      if (col < nx / 3 || col >= nx - nx / 3) continue;  // the free ends carry no shear
      rows[row].push_back(s.eps_p[i]);
      if (std::abs(row - mid) >= ny / 4 && row >= lo && row < hi) {
        o.tau_pa += s.sxy_pa[i];
        o.eps_outer += s.eps_p[i];
        o.t_outer_k += s.temperature_k[i];
        ++n_outer;
      }
    }
    o.tau_pa /= n_outer;
    o.eps_outer /= n_outer;
    o.t_outer_k /= n_outer;
    std::vector<double> prof(ny), far;
    for (int r = 0; r < ny; ++r) {
      prof[r] = median(rows[r]);
      if (std::abs(r - mid) >= ny / 4 && r >= lo && r < hi) far.push_back(prof[r]);
    }
    // Row medians zigzag by ~10 % (SPH row noise): the band centre is the largest of 3 rows.
    int c = mid;
    for (int r = mid - 1; r <= mid + 1; ++r)
      if (prof[r] > prof[c]) c = r;
    o.eps_centre = prof[c];
    o.eps_far = median(far);
    o.fwhm_m = fwhm_rows(prof, c, o.eps_far) * dx;
    out.push_back(o);
  }
  return out;
}

// Adiabatic JC by hand: tau = sigma_y / sqrt(3) at eps_target with T from Taylor-Quinney heating,
// dT/deps = beta sigma_y / (rho cp), at a constant plastic rate (midpoint rule). {tau, T}.
std::pair<double, double> adiabatic_jc(const Material& mat, double eps_target, double eps_rate_per_s) {
  const JohnsonCook& jc = mat.jc;
  const double k_heat = mat.taylor_quinney / (mat.density_kg_m3 * mat.cp_j_per_kg_k);
  const int n = 4000;
  const double de = eps_target / n;
  double t = jc.tr_k;
  for (int i = 0; i < n; ++i) {
    const double t_half = t + 0.5 * de * k_heat * jc_flow_stress_pa(jc, i * de, eps_rate_per_s, t);
    t += de * k_heat * jc_flow_stress_pa(jc, (i + 0.5) * de, eps_rate_per_s, t_half);
  }
  return {jc_flow_stress_pa(jc, eps_target, eps_rate_per_s, t) / std::sqrt(3.0), t};
}

TEST(AdiabaticShear, Ti6Al4vLayerFollowsAdiabaticJcThenAHotRowGrowsIntoABand) {
  const Material mat = find_material("Ti6Al4V");
  // Peak of the hand curve: where the softening starts.
  double eps_peak = 0, tau_peak = 0;
  for (double e = 0.05; e < 2.0; e += 0.01) {
    const double tau = adiabatic_jc(mat, e, 3e5).first;
    if (tau > tau_peak) tau_peak = tau, eps_peak = e;
  }
  std::printf("adiabatic JC (hand, 3e5/s): peak tau %.0f MPa at eps_p %.2f\n", tau_peak / 1e6, eps_peak);
  EXPECT_NEAR(eps_peak, 0.75, 0.05);

  ShearSpec sp;
  const std::vector<ShearSample> hot = shear_layer(sp);
  sp.thermal_softening = false;
  const std::vector<ShearSample> iso = shear_layer(sp);

  int checked = 0;
  double g_band = -1, ratio_band = 0, iso_ratio = 0, fwhm_band = 0;
  for (std::size_t k = 0; k < hot.size(); ++k) {
    const ShearSample& s = hot[k];
    // the outer rows' own plastic rate, from the previous sample
    const double t0 = k ? hot[k - 1].time_s : 0.0, e0 = k ? hot[k - 1].eps_outer : 0.0;
    const double rate = (s.eps_outer - e0) / (s.time_s - t0);
    const auto [tau_jc, t_jc] = adiabatic_jc(mat, s.eps_outer, std::max(rate, 1.0));
    const double ratio = s.eps_centre / s.eps_far, r_iso = iso[k].eps_centre / iso[k].eps_far;
    std::printf("gamma %.2f: outer eps_p %.3f tau %.1f MPa (hand %.1f), T %.0f K (hand %.0f); band %.2f / far %.2f = "
                "%.2f, FWHM %.0f um | isothermal %.2f / %.2f = %.2f\n",
                s.gamma, s.eps_outer, s.tau_pa / 1e6, tau_jc / 1e6, s.t_outer_k, t_jc, s.eps_centre, s.eps_far, ratio,
                s.fwhm_m * 1e6, iso[k].eps_centre, iso[k].eps_far, r_iso);
    // (a) homogeneous, before the peak (measured within 0.4 % in tau, 2 K in T)
    if (s.eps_outer > 0.05 && s.eps_outer < eps_peak) {
      EXPECT_NEAR(s.tau_pa, tau_jc, 0.02 * tau_jc) << "gamma " << s.gamma;
      EXPECT_NEAR(s.t_outer_k, t_jc, 0.02 * (t_jc - mat.jc.tr_k)) << "gamma " << s.gamma;
      ++checked;
    }
    if (g_band < 0 && ratio > 3.0) {
      g_band = s.gamma, ratio_band = ratio, iso_ratio = r_iso, fwhm_band = s.fwhm_m;
    }
  }
  EXPECT_GE(checked, 3);
  // (b) past the peak the hot rows become a band (measured: 3.15x at nominal gamma 1.7, 4.5x at
  // 2.0, FWHM 79 um = 2.0 dx), while at that shear the isothermal layer is still uniform (1.08;
  // beyond gamma ~1.8 the finite isothermal layer starts to slip along a diagonal from its free
  // ends: 1.5 at 2.0).
  std::printf("band 3x at gamma %.2f (ratio %.2f, FWHM %.0f um = %.1f dx); isothermal ratio there %.2f\n", g_band,
              ratio_band, fwhm_band * 1e6, fwhm_band / sp.dx_m, iso_ratio);
  ASSERT_GT(g_band, 0.0) << "no band: the hot row never reached 3x the far strain";
  EXPECT_LT(iso_ratio, 1.5);
  EXPECT_GT(hot.back().eps_centre / hot.back().eps_far, 3.0);
  EXPECT_LT(fwhm_band, 4 * sp.dx_m);  // a band, not a diffuse bump
}

}  // namespace
}  // namespace sphcut::sph
