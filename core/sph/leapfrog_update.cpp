#include "core/sph/leapfrog_update.hpp"

#include "core/sph/heat.hpp"
#include "core/sph/particles.hpp"
#include "core/sph/simd_level.hpp"

namespace sphcut::sph {

namespace {

constexpr std::uint8_t kWork = static_cast<std::uint8_t>(ParticleKind::kWorkpiece);
constexpr std::uint8_t kRigid = static_cast<std::uint8_t>(ParticleKind::kTool);

// Everything but the radial return, as selects so that it vectorises. A held particle (active
// zone) keeps its state and gets zero rates, so the next estimates equal it. A tool particle moves
// with the tool and keeps zero deviatoric stress and its temperature. A particle the return must
// see keeps its stored s, T and pressure here (the return reads them; its rates are written).
// kHeld: an active zone is set; kAvHeat: SolverOptions::av_heating (a template argument: a select on
// a loop-invariant bool kept the loop scalar).
template <bool kHeld, bool kAvHeat>
[[gnu::always_inline]] inline void elementwise_body(std::size_t a0, std::size_t a1, const UpdateState& st,
                                                    const UpdateRates& rt, const UpdateInputs& in,
                                                    const UpdateScratch& sc, const UpdateParams& p,
                                                    const ElasticScreen& screen) {
  const std::int64_t* __restrict kind = st.kind;
  const std::uint8_t* __restrict held = st.held;
  const double* __restrict mass = st.mass;
  double* __restrict x = st.x;
  double* __restrict y = st.y;
  double* __restrict vx = st.vx;
  double* __restrict vy = st.vy;
  double* __restrict rho = st.rho;
  double* __restrict pres = st.pressure;
  double* __restrict sxx = st.sxx;
  double* __restrict syy = st.syy;
  double* __restrict sxy = st.sxy;
  double* __restrict szz = st.szz;
  double* __restrict eps_rate = st.eps_p_rate;
  double* __restrict temp = st.temperature;
  double* __restrict drho_p = rt.drho;
  double* __restrict ax_p = rt.ax;
  double* __restrict ay_p = rt.ay;
  double* __restrict dsxx_p = rt.dsxx;
  double* __restrict dsyy_p = rt.dsyy;
  double* __restrict dsxy_p = rt.dsxy;
  double* __restrict dszz_p = rt.dszz;
  double* __restrict dt_p = rt.dtemp;
  const double* __restrict rho_e = in.rho;
  const double* __restrict sxx_e = in.sxx;
  const double* __restrict syy_e = in.syy;
  const double* __restrict sxy_e = in.sxy;
  const double* __restrict szz_e = in.szz;
  const double* __restrict vol = in.volume;
  const double* __restrict ax = in.ax;
  const double* __restrict ay = in.ay;
  const double* __restrict lxx = in.lxx;
  const double* __restrict lxy = in.lxy;
  const double* __restrict lyx = in.lyx;
  const double* __restrict lyy = in.lyy;
  const double* __restrict qav = in.av_heating;
  const double* __restrict cond = in.conduction;
  const double* __restrict xsx = in.xsph_vx;
  const double* __restrict xsy = in.xsph_vy;
  double* __restrict lag = sc.estimate_lag;
  double* __restrict void_work = sc.void_work;
  std::int64_t* __restrict needs_return = sc.needs_return;
  std::int64_t* __restrict held_wide = sc.held_wide;
  const double dt = p.dt_s, dt_avg = p.dt_avg_s, tool_vx = p.tool_vx, tool_vy = p.tool_vy;
  const double two_g = 2.0 * p.shear_modulus_pa, cp = p.cp_j_per_kg_k, cond_factor = p.conduction_factor;
  const double av_share = p.av_heating_fraction;
  // A warming tool: its particles' rho c_p is this many times the material's (0: they keep their T).
  const double tool_inv_heat_capacity =
      p.tool_heat_capacity_ratio > 0 ? 1.0 / p.tool_heat_capacity_ratio : 0.0;
  const double inv_4g = 1.0 / (4.0 * p.shear_modulus_pa);
  const double inv_2g = 2.0 * inv_4g;
  const bool tool_fixed_density = p.tool_fixed_density;
  const bool may_return = p.plastic && dt_avg > 0;
  const EquationOfState eos = p.eos;
  const double rho_floor = eos.void_floor_kg_m3();  // 0 without a cutoff: nothing opens
  const double cutoff_pa = rho_floor > 0 ? eos.tension_cutoff_pa : 0.0;
  const ElasticScreen scr = screen;
  // The held bytes widened in a loop of their own: byte lanes in the main loop made GCC run 64
  // particles per AVX-512 iteration and spill most of their values to the stack.
  if constexpr (kHeld)
    for (std::size_t a = a0; a < a1; ++a) held_wide[a] = held[a];
#pragma GCC ivdep
  for (std::size_t a = a0; a < a1; ++a) {
    const std::int64_t k = kind[a];
    const bool hold = kHeld && held_wide[a] != 0;
    const bool tool = k == kRigid, work = k == kWork;
    const double rho_e_a = rho_e[a];
    // A rigid tool has no volumetric strain: its particles keep their initial density (their
    // pressure comes from the material, tool_boundary.hpp).
    const double div = lxx[a] + lyy[a];
    const double drho = (tool & tool_fixed_density) ? 0.0 : -rho_e_a * div;
    const double rho_free = hold ? rho[a] : rho[a] + dt_avg * drho;
    // Past the void floor (0 without a cutoff: never) a material particle keeps the floor's
    // density, and the cutoff tension's work on the rest, m p_c (1/rho_free - 1/rho_floor), opens voids.
    const bool opens = !hold & !tool & (rho_free < rho_floor);
    const double rho_new = opens ? rho_floor : rho_free;
    void_work[a] = opens ? mass[a] * cutoff_pa * (rho_floor - rho_free) / (rho_free * rho_floor) : 0.0;
    // Jaumann rate of the deviatoric stress, evaluated with the estimated stress at this time.
    const double tr3 = div / 3.0;
    const double spin = 0.5 * (lxy[a] - lyx[a]);
    const double dxy = 0.5 * (lxy[a] + lyx[a]);
    const double ds_xx = two_g * (lxx[a] - tr3) + 2.0 * sxy_e[a] * spin;
    const double ds_yy = two_g * (lyy[a] - tr3) - 2.0 * sxy_e[a] * spin;
    const double ds_xy = two_g * dxy + spin * (syy_e[a] - sxx_e[a]);
    const double ds_zz = -two_g * tr3;
    const double s_xx = sxx[a] + dt_avg * ds_xx, s_yy = syy[a] + dt_avg * ds_yy;
    const double s_zz = szz[a] + dt_avg * ds_zz, s_xy = sxy[a] + dt_avg * ds_xy;
    // The trial stores V (s^{n-1/2} + s_tr):ds dt / 4G of elastic energy; the force pass supplied
    // V s_e:ds dt / 2G (the spin terms do no work on s_e). The difference is the estimate's lag
    // behind the trial midpoint (SolverState::w_estimate).
    const double h_dt = 0.5 * dt_avg;
    const double mxx = sxx[a] + h_dt * ds_xx - sxx_e[a], myy = syy[a] + h_dt * ds_yy - syy_e[a];
    const double mzz = szz[a] + h_dt * ds_zz - szz_e[a], mxy = sxy[a] + h_dt * ds_xy - sxy_e[a];
    const double lag_a = vol[a] * dt_avg * inv_2g * (mxx * ds_xx + myy * ds_yy + mzz * ds_zz + 2.0 * mxy * ds_xy);
    const double conducted = cond_factor * cond[a] / rho_e_a;
    const double dtemp = (kAvHeat ? qav[a] / cp * av_share : 0.0) + conducted;
    const double dtemp_tool = conducted * tool_inv_heat_capacity;  // only conduction heats the rigid tool
    const double t_new = temp[a] + dt_avg * dtemp;
    const bool material = !hold & !tool;
    const Deviatoric trial{s_xx, s_yy, s_zz, s_xy};
    const bool elastic = !may_return | scr.surely_elastic(von_mises_pa(trial), temp[a]);
    const bool ret = material & !elastic;
    lag[a] = material ? lag_a : 0.0;
    needs_return[a] = ret;
    // the rates the next estimates take
    drho_p[a] = hold ? 0.0 : drho;
    ax_p[a] = (hold | (!tool & !work)) ? 0.0 : ax[a];
    ay_p[a] = (hold | (!tool & !work)) ? 0.0 : ay[a];
    dsxx_p[a] = material ? ds_xx : 0.0;
    dsyy_p[a] = material ? ds_yy : 0.0;
    dsxy_p[a] = material ? ds_xy : 0.0;
    dszz_p[a] = material ? ds_zz : 0.0;
    dt_p[a] = material ? dtemp : (tool & !hold) ? dtemp_tool : 0.0;
    // zero what radial_return gives an elastic trial; the tool's and a pure elastic material's stay
    eps_rate[a] = (hold | (may_return & material & elastic)) ? 0.0 : eps_rate[a];
    // state: kept where held; where returned, s, T and p follow in the scalar loop
    rho[a] = rho_new;
    const bool keep_s = hold | ret;
    sxx[a] = tool ? 0.0 : keep_s ? sxx[a] : s_xx;
    syy[a] = tool ? 0.0 : keep_s ? syy[a] : s_yy;
    szz[a] = tool ? 0.0 : keep_s ? szz[a] : s_zz;
    sxy[a] = tool ? 0.0 : keep_s ? sxy[a] : s_xy;
    const double t_out = (tool & !hold) ? temp[a] + dt_avg * dtemp_tool : keep_s ? temp[a] : t_new;
    temp[a] = t_out;
    pres[a] = keep_s ? pres[a] : eos.pressure_pa(rho_new, t_out);
    const double vx_new = vx[a] + dt_avg * ax[a], vy_new = vy[a] + dt_avg * ay[a];
    const double vx_out = hold ? vx[a] : tool ? tool_vx : work ? vx_new : 0.0;
    const double vy_out = hold ? vy[a] : tool ? tool_vy : work ? vy_new : 0.0;
    x[a] = hold ? x[a] : tool ? x[a] + dt * tool_vx : work ? x[a] + dt * (vx_new + xsx[a]) : x[a];
    y[a] = hold ? y[a] : tool ? y[a] + dt * tool_vy : work ? y[a] + dt * (vy_new + xsy[a]) : y[a];
    vx[a] = vx_out;
    vy[a] = vy_out;
  }
}

template <bool kHeld, bool kAvHeat>
void elementwise_generic(std::size_t a0, std::size_t a1, const UpdateState& st, const UpdateRates& rt,
                         const UpdateInputs& in, const UpdateScratch& sc, const UpdateParams& p,
                         const ElasticScreen& screen) {
  elementwise_body<kHeld, kAvHeat>(a0, a1, st, rt, in, sc, p, screen);
}
#if defined(__x86_64__)
// AVX-512F brings FMA: -ffp-contract=off for this file (core/CMakeLists.txt) keeps the paths' bits equal.
template <bool kHeld, bool kAvHeat>
[[gnu::target("avx2")]] void elementwise_avx2(std::size_t a0, std::size_t a1, const UpdateState& st,
                                              const UpdateRates& rt, const UpdateInputs& in, const UpdateScratch& sc,
                                              const UpdateParams& p, const ElasticScreen& screen) {
  elementwise_body<kHeld, kAvHeat>(a0, a1, st, rt, in, sc, p, screen);
}
template <bool kHeld, bool kAvHeat>
[[gnu::target("avx512f,avx512dq,avx512vl,avx512bw,avx2")]] void elementwise_avx512(
    std::size_t a0, std::size_t a1, const UpdateState& st, const UpdateRates& rt, const UpdateInputs& in,
    const UpdateScratch& sc, const UpdateParams& p, const ElasticScreen& screen) {
  elementwise_body<kHeld, kAvHeat>(a0, a1, st, rt, in, sc, p, screen);
}
#endif

}  // namespace

LeapfrogUpdate::LeapfrogUpdate(const UpdateParams& p) : prm_(p), screen_(p.jc, p.thermal_softening) {
  const int av = p.av_heating ? 1 : 0;
  static constexpr ElementwiseFn kGeneric[4] = {&elementwise_generic<false, false>, &elementwise_generic<false, true>,
                                                &elementwise_generic<true, false>, &elementwise_generic<true, true>};
  const ElementwiseFn* table = kGeneric;
#if defined(__x86_64__)
  static constexpr ElementwiseFn kAvx2[4] = {&elementwise_avx2<false, false>, &elementwise_avx2<false, true>,
                                             &elementwise_avx2<true, false>, &elementwise_avx2<true, true>};
  static constexpr ElementwiseFn kAvx512[4] = {&elementwise_avx512<false, false>, &elementwise_avx512<false, true>,
                                               &elementwise_avx512<true, false>, &elementwise_avx512<true, true>};
  switch (simd_level()) {
    case SimdLevel::kAvx512: table = kAvx512; break;
    case SimdLevel::kAvx2: table = kAvx2; break;
    default: break;
  }
#endif
  elementwise_[0] = table[av];
  elementwise_[1] = table[2 + av];
}

void LeapfrogUpdate::operator()(std::size_t a0, std::size_t a1, const UpdateState& s, const UpdateRates& r,
                                const UpdateInputs& in, const UpdateScratch& sc, double* sums) const {
  const ElementwiseFn fn = elementwise_[s.held != nullptr ? 1 : 0];
  fn(a0, a1, s, r, in, sc, prm_, screen_);
  const double dt_avg = prm_.dt_avg_s, cp = prm_.cp_j_per_kg_k;
  const double inv_4g = 1.0 / (4.0 * prm_.shear_modulus_pa);
  double wp = 0, wr = 0, we = 0, wv = 0;
  for (std::size_t a = a0; a < a1; ++a) {
    we += sc.estimate_lag[a];  // zero where no term was booked: the sum's bits are the per-particle order's
    wv += sc.void_work[a];
    if (!sc.needs_return[a]) continue;
    // the trial again from the stored rates (the same operations as the elementwise loop)
    Deviatoric st{s.sxx[a] + dt_avg * r.dsxx[a], s.syy[a] + dt_avg * r.dsyy[a], s.szz[a] + dt_avg * r.dszz[a],
                  s.sxy[a] + dt_avg * r.dsxy[a]};
    double t_new = s.temperature[a] + dt_avg * r.dtemp[a];
    const double trial_ss = deviatoric_square(st);
    const ReturnResult ret = radial_return(st, prm_.jc, prm_.shear_modulus_pa, s.eps_p[a], s.temperature[a], dt_avg,
                                           prm_.rate_hardening, prm_.thermal_softening);
    if (ret.d_eps_p > 0) {
      s.eps_p[a] += ret.d_eps_p;
      t_new += plastic_heating_k(prm_.taylor_quinney, ret.flow_stress_pa, ret.d_eps_p, s.rho[a], cp);
      // The return lowers the stored elastic energy V s:s/4G (at the new density) by more than
      // sigma_y d_eps_p; the rest is the return's own dissipation, booked apart.
      const double vol_new = s.mass[a] / s.rho[a];
      const double plastic_work = vol_new * ret.flow_stress_pa * ret.d_eps_p;
      wp += plastic_work;
      wr += vol_new * (trial_ss - deviatoric_square(st)) * inv_4g - plastic_work;
      // The next estimates take the actual rates, return and plastic heat included: the trial
      // rate overshoots the yield surface by O(dt), and with it the next step's forces.
      if (prm_.actual_rate_estimate) {
        const double inv_dt = 1.0 / dt_avg;
        r.dsxx[a] = (st.sxx - s.sxx[a]) * inv_dt;
        r.dsyy[a] = (st.syy - s.syy[a]) * inv_dt;
        r.dsxy[a] = (st.sxy - s.sxy[a]) * inv_dt;
        r.dszz[a] = (st.szz - s.szz[a]) * inv_dt;
        r.dtemp[a] = (t_new - s.temperature[a]) * inv_dt;
      }
    }
    s.eps_p_rate[a] = ret.d_eps_p / dt_avg;
    s.sxx[a] = st.sxx;
    s.syy[a] = st.syy;
    s.szz[a] = st.szz;
    s.sxy[a] = st.sxy;
    s.temperature[a] = t_new;
    s.pressure[a] = prm_.eos.pressure_pa(s.rho[a], t_new);
  }
  sums[0] += wp;
  sums[1] += wr;
  sums[2] += we;
  sums[3] += wv;
}

}  // namespace sphcut::sph
