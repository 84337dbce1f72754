#include "core/sph/leapfrog_estimates.hpp"

#include <omp.h>

#include <algorithm>
#include <bit>
#include <cmath>

#include "core/sph/artificial_stress.hpp"
#include "core/sph/particles.hpp"
#include "core/sph/simd_level.hpp"
#include "core/sph/thread_blocks.hpp"

namespace sphcut::sph {

namespace {

constexpr std::uint8_t kRigid = static_cast<std::uint8_t>(ParticleKind::kTool);
constexpr std::uint8_t kFix = static_cast<std::uint8_t>(ParticleKind::kFixed);

// Particles [a0, a1). Local restrict pointers: through the SolverState's vectors every byte store
// (the rigid mask) made the compiler reload every array pointer, and the loop stayed scalar.
// kF32: write the float copies; kAs: artificial stress on; kTerms: write the stress terms.
template <bool kF32, bool kAs, bool kTerms>
[[gnu::always_inline]] inline double range_body(std::size_t a0, std::size_t a1, const EstimateInputs& in,
                                                const EstimateOutputs& out, const EstimateParams& p) {
  const std::uint8_t* __restrict kind = in.kind;
  const double* __restrict rho_s = in.rho;
  const double* __restrict t_s = in.temperature;
  const double* __restrict vx_s = in.vx;
  const double* __restrict vy_s = in.vy;
  const double* __restrict sxx_s = in.sxx;
  const double* __restrict syy_s = in.syy;
  const double* __restrict sxy_s = in.sxy;
  const double* __restrict szz_s = in.szz;
  const double* __restrict drho = in.drho;
  const double* __restrict dtemp = in.dtemp;
  const double* __restrict ax = in.ax;
  const double* __restrict ay = in.ay;
  const double* __restrict dsxx = in.dsxx;
  const double* __restrict dsyy = in.dsyy;
  const double* __restrict dsxy = in.dsxy;
  const double* __restrict dszz = in.dszz;
  const double* __restrict mass = in.mass;
  const double* __restrict xs = in.x;
  const double* __restrict ys = in.y;
  std::uint8_t* __restrict rigid = out.rigid;
  std::int64_t* __restrict kind_wide = out.kind_wide;
  double* __restrict rho_e = out.rho;
  double* __restrict t_e = out.temperature;
  double* __restrict vx_e = out.vx;
  double* __restrict vy_e = out.vy;
  double* __restrict sxx_e = out.sxx;
  double* __restrict syy_e = out.syy;
  double* __restrict sxy_e = out.sxy;
  double* __restrict szz_e = out.szz;
  double* __restrict txx = out.txx;
  double* __restrict txy = out.txy;
  double* __restrict tyy = out.tyy;
  double* __restrict rxx = out.rxx;
  double* __restrict ryy = out.ryy;
  double* __restrict rxy = out.rxy;
  double* __restrict vol = out.volume;
  double* __restrict inv_rho = out.inv_rho;
  float* __restrict x_f = out.x_f;
  float* __restrict y_f = out.y_f;
  float* __restrict vx_f = out.vx_f;
  float* __restrict vy_f = out.vy_f;
  float* __restrict mass_f = out.mass_f;
  float* __restrict inv_rho_f = out.inv_rho_f;
  float* __restrict vol_f = out.volume_f;
  float* __restrict t_f = out.t_f;
  const double* __restrict bxx = out.terms.bxx;
  const double* __restrict bxy = out.terms.bxy;
  const double* __restrict byy = out.terms.byy;
  double* __restrict cxx = out.terms.cxx;
  double* __restrict cxy = out.terms.cxy;
  double* __restrict cyx = out.terms.cyx;
  double* __restrict cyy = out.terms.cyy;
  float* __restrict cxx_f = out.terms.cxx_f;
  float* __restrict cxy_f = out.terms.cxy_f;
  float* __restrict cyx_f = out.terms.cyx_f;
  float* __restrict cyy_f = out.terms.cyy_f;
  float* __restrict rxx_f = out.terms.rxx_f;
  float* __restrict rxy_f = out.terms.rxy_f;
  float* __restrict ryy_f = out.terms.ryy_f;
  const double half = p.half_dt_s, as_eps = p.artificial_stress_eps, x0 = p.x0, y0 = p.y0;
  const double tool_vx = p.tool_vx, tool_vy = p.tool_vy;
  const EquationOfState eos = p.eos;
  const StressTermForm form = p.form;
  const bool corrected = form == StressTermForm::kCorrected;  // B is only read (and only sized) then
  // The largest v^2 as the largest bit pattern: for doubles >= 0 the order of their bits as
  // integers is theirs, and an integer maximum vectorises (a double one kept the loop scalar).
  std::int64_t v2max_bits = 0;
  // The byte arrays in a loop of their own: in the main loop byte lanes made GCC run 64 particles
  // per AVX-512 iteration (8 registers per double value, most of them spilled) or, as masks, left
  // it scalar; widened, the main loop runs 8 doubles per iteration.
  for (std::size_t a = a0; a < a1; ++a) {
    rigid[a] = kind[a] == kRigid;
    kind_wide[a] = kind[a];
  }
#pragma GCC ivdep  // (omp simd with the max reduction left the AVX-512 clones scalar)
  for (std::size_t a = a0; a < a1; ++a) {
    const std::int64_t k = kind_wide[a];
    const bool tool = k == kRigid, fixed = k == kFix;
    const double rho = rho_s[a] + half * drho[a];
    const double t = t_s[a] + half * dtemp[a];
    rho_e[a] = rho;
    t_e[a] = t;
    // the tool moves rigidly and carries no deviatoric stress; the fixed base does not move
    const double vxa = tool ? tool_vx : fixed ? 0.0 : vx_s[a] + half * ax[a];
    const double vya = tool ? tool_vy : fixed ? 0.0 : vy_s[a] + half * ay[a];
    const double sxx = tool ? 0.0 : sxx_s[a] + half * dsxx[a];
    const double syy = tool ? 0.0 : syy_s[a] + half * dsyy[a];
    const double sxy = tool ? 0.0 : sxy_s[a] + half * dsxy[a];
    const double szz = tool ? 0.0 : szz_s[a] + half * dszz[a];
    vx_e[a] = vxa;
    vy_e[a] = vya;
    sxx_e[a] = sxx;
    syy_e[a] = syy;
    sxy_e[a] = sxy;
    szz_e[a] = szz;
    v2max_bits = std::max(v2max_bits, std::bit_cast<std::int64_t>(vxa * vxa + vya * vya));
    const double pres = eos.pressure_pa(rho, t);
    const double inv_rho_a = 1.0 / rho;  // one division for 1/rho, 1/rho^2 and the volume
    const double inv_rho2 = inv_rho_a * inv_rho_a;
    const double sig_xx = sxx - pres, sig_yy = syy - pres, sig_xy = sxy;
    const double txx_a = sig_xx * inv_rho2, txy_a = sig_xy * inv_rho2, tyy_a = sig_yy * inv_rho2;
    txx[a] = txx_a;
    txy[a] = txy_a;
    tyy[a] = tyy_a;
    double rxx_a = 0.0, ryy_a = 0.0, rxy_a = 0.0;
    if constexpr (kAs) artificial_stress(sig_xx, sig_yy, sig_xy, rho, as_eps, rxx_a, ryy_a, rxy_a);
    rxx[a] = rxx_a;
    ryy[a] = ryy_a;
    rxy[a] = rxy_a;
    const double vol_a = mass[a] * inv_rho_a;
    vol[a] = vol_a;
    inv_rho[a] = inv_rho_a;
    if constexpr (kF32) {
      x_f[a] = float(xs[a] - x0);
      y_f[a] = float(ys[a] - y0);
      vx_f[a] = float(vxa);
      vy_f[a] = float(vya);
      mass_f[a] = float(mass[a]);
      inv_rho_f[a] = float(inv_rho_a);
      vol_f[a] = float(vol_a);
      t_f[a] = float(t);
    }
    if constexpr (kTerms) {
      double c[4];
      if (corrected)
        stress_terms_of(txx_a, txy_a, tyy_a, bxx[a], bxy[a], byy[a], form, c);
      else
        stress_terms_of(txx_a, txy_a, tyy_a, 1.0, 0.0, 1.0, form, c);
      cxx[a] = c[0];
      cxy[a] = c[1];
      cyx[a] = c[2];
      cyy[a] = c[3];
      if constexpr (kF32) {
        cxx_f[a] = float(c[0]);
        cxy_f[a] = float(c[1]);
        cyx_f[a] = float(c[2]);
        cyy_f[a] = float(c[3]);
        rxx_f[a] = float(rxx_a);
        rxy_f[a] = float(rxy_a);
        ryy_f[a] = float(ryy_a);
      }
    }
  }
  return std::bit_cast<double>(v2max_bits);
}

using RangeFn = double (*)(std::size_t, std::size_t, const EstimateInputs&, const EstimateOutputs&,
                           const EstimateParams&);

template <bool kF32, bool kAs, bool kTerms>
double range_generic(std::size_t a0, std::size_t a1, const EstimateInputs& in, const EstimateOutputs& out,
                     const EstimateParams& p) {
  return range_body<kF32, kAs, kTerms>(a0, a1, in, out, p);
}
#if defined(__x86_64__)
// AVX-512F brings FMA: -ffp-contract=off for this file (core/CMakeLists.txt) keeps the paths' bits equal.
template <bool kF32, bool kAs, bool kTerms>
[[gnu::target("avx2")]] double range_avx2(std::size_t a0, std::size_t a1, const EstimateInputs& in,
                                          const EstimateOutputs& out, const EstimateParams& p) {
  return range_body<kF32, kAs, kTerms>(a0, a1, in, out, p);
}
template <bool kF32, bool kAs, bool kTerms>
[[gnu::target("avx512f,avx512dq,avx512vl,avx512bw,avx2")]] double range_avx512(std::size_t a0, std::size_t a1,
                                                                           const EstimateInputs& in,
                                                                           const EstimateOutputs& out,
                                                                           const EstimateParams& p) {
  return range_body<kF32, kAs, kTerms>(a0, a1, in, out, p);
}
#endif

template <bool kF32, bool kAs, bool kTerms>
RangeFn pick_isa() {
#if defined(__x86_64__)
  switch (simd_level()) {
    case SimdLevel::kAvx512: return &range_avx512<kF32, kAs, kTerms>;
    case SimdLevel::kAvx2: return &range_avx2<kF32, kAs, kTerms>;
    default: break;
  }
#endif
  return &range_generic<kF32, kAs, kTerms>;
}

template <bool kF32, bool kAs>
RangeFn pick_terms(bool terms) {
  return terms ? pick_isa<kF32, kAs, true>() : pick_isa<kF32, kAs, false>();
}

RangeFn pick(bool f32, bool as, bool terms) {
  if (f32) return as ? pick_terms<true, true>(terms) : pick_terms<true, false>(terms);
  return as ? pick_terms<false, true>(terms) : pick_terms<false, false>(terms);
}

}  // namespace

double leapfrog_estimates(std::size_t n, const EstimateInputs& in, const EstimateOutputs& out,
                          const EstimateParams& p) {
  const RangeFn fn = pick(out.x_f != nullptr, p.artificial_stress_eps > 0, p.stress_terms);
  double v2max = p.tool_vx * p.tool_vx + p.tool_vy * p.tool_vy;
  // The split of the step's other schedule(static) loops (thread_blocks.hpp).
#pragma omp parallel num_threads(p.threads) reduction(max : v2max)
  {
    const auto [a0, a1] = thread_block(n, omp_get_thread_num(), omp_get_num_threads());
    v2max = std::max(v2max, fn(a0, a1, in, out, p));
  }
  return v2max;
}

}  // namespace sphcut::sph
