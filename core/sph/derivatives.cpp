#include "core/sph/derivatives.hpp"

#include <algorithm>
#include <cmath>

#include "core/sph/artificial_stress.hpp"
#include "core/sph/artificial_viscosity.hpp"
#include "core/sph/heat.hpp"
#include "core/sph/kernel.hpp"
#include "core/sph/simd_level.hpp"

namespace sphcut::sph {

namespace {

// The pass over the sorted particles [a0, a1). Always inlined into the per-ISA entry points below,
// so that the same source is compiled once per instruction set.
// kN > 0: artificial-stress exponent fixed at compile time (the common n = 4); 0: off; -1: runtime;
// -2: runtime, ArtificialStressForm::kClosingPairs.
template <class Kernel, bool kHeat, int kN>
[[gnu::always_inline]] inline void pass_body(const NeighbourGrid& grid, std::size_t a0, std::size_t a1,
                                             const PassInputs& in, const PassOutputs& out, const PassParams& prm,
                                             const Kernel& kern) {
  const double h = prm.h_m, eta2 = 0.01 * h * h, c0 = prm.c0_m_per_s, support = 2.0 * h;
  const double alpha = prm.av_alpha, beta = prm.av_beta, inv_wdx = prm.inv_w_dx;
  const int n_runtime = prm.artificial_stress_n;
  const double* __restrict x = in.x_m;
  const double* __restrict y = in.y_m;
  const double* __restrict vx = in.vx;
  const double* __restrict vy = in.vy;
  const double* __restrict mass = in.mass;
  const double* __restrict inv_rho = in.inv_rho;
  const double* __restrict vol = in.volume;
  const double* __restrict cxx = in.cxx;
  const double* __restrict cxy = in.cxy;
  const double* __restrict cyx = in.cyx;
  const double* __restrict cyy = in.cyy;
  const double* __restrict rxx = in.rxx;
  const double* __restrict rxy = in.rxy;
  const double* __restrict ryy = in.ryy;
  const double* __restrict temp = in.temperature_k;

  for (std::size_t a = a0; a < a1; ++a) {
    if (in.skip && in.skip[a]) {  // held by the active zone: no rates
      out.ax[a] = out.ay[a] = out.lxx[a] = out.lxy[a] = out.lyx[a] = out.lyy[a] = 0.0;
      out.av_heating[a] = out.as_power[a] = out.xsph_vx[a] = out.xsph_vy[a] = out.conduction[a] = 0.0;
      continue;
    }
    IndexRange rows[3];
    grid.padded_rows(a, rows, kPairRowMultiple, x, support);
    const double xa = x[a], ya = y[a], vxa = vx[a], vya = vy[a], inv_rhoa = inv_rho[a];
    const double cxxa = cxx[a], cxya = cxy[a], cyxa = cyx[a], cyya = cyy[a];
    const double rxxa = rxx[a], rxya = rxy[a], ryya = ryy[a];
    const double ta = kHeat ? temp[a] : 0.0;
    // The terms of one pair (a, b), added to the given sums.
    auto pair = [&](std::int32_t b, double& sax, double& say, double& lxx, double& lxy, double& lyx, double& lyy,
                    double& sq, double& sas, double& sxs, double& sys, double& scond) __attribute__((always_inline)) {
      const double dx = xa - x[b], dy = ya - y[b];
      const double r2 = dx * dx + dy * dy;
      double w, f;
      kern.eval(std::sqrt(r2), w, f);
      const double gx = f * dx, gy = f * dy;  // grad_a W_ab
      const double dvx = vxa - vx[b], dvy = vya - vy[b];
      const double mb = mass[b], vb = vol[b];
      // 1/rho_bar as the mean of reciprocals: equal to 2/(rho_a + rho_b) to second order, no division
      const double inv_rho_bar = 0.5 * (inv_rhoa + inv_rho[b]);
      const double inv_r2e = 1.0 / (r2 + eta2);
      const double pi_ab = artificial_viscosity(dvx * dx + dvy * dy, inv_r2e, h, c0, inv_rho_bar, alpha, beta);
      // stress part (sigma_a/rho_a^2 B_a + sigma_b/rho_b^2 B_b): momentum-conserving corrected form
      double pxx = cxxa + cxx[b] - pi_ab, pxy = cxya + cxy[b], pyx = cyxa + cyx[b], pyy = cyya + cyy[b] - pi_ab;
      if constexpr (kN != 0) {
        const double fw = w * inv_wdx;
        double fn;
        if constexpr (kN == 4) {
          const double f2 = fw * fw;
          fn = f2 * f2;
        } else if constexpr (kN == -2) {
          fn = artificial_stress_closing_factor(fw, n_runtime);
        } else {
          fn = artificial_stress_factor(fw, n_runtime);
        }
        const double qxx = fn * (rxxa + rxx[b]), qxy = fn * (rxya + rxy[b]), qyy = fn * (ryya + ryy[b]);
        pxx += qxx;
        pxy += qxy;
        pyx += qxy;
        pyy += qyy;
        // power of the artificial-stress pair force, for the energy ledger
        sas += mb * (dvx * (qxx * gx + qxy * gy) + dvy * (qxy * gx + qyy * gy));
      }
      sax += mb * (pxx * gx + pxy * gy);
      say += mb * (pyx * gx + pyy * gy);
      // raw velocity gradient sum_b V_b (v_b - v_a)_i g_j
      lxx -= vb * dvx * gx;
      lxy -= vb * dvx * gy;
      lyx -= vb * dvy * gx;
      lyy -= vb * dvy * gy;
      sq += mb * pi_ab * (dvx * gx + dvy * gy);
      const double xw = mb * inv_rho_bar * w;
      sxs -= xw * dvx;
      sys -= xw * dvy;
      if constexpr (kHeat) scond += conduction_pair(vb, ta - temp[b], f, r2, inv_r2e);
    };
    // One vector of partial sums per term across all rows, reduced once per particle: per-row
    // omp-simd reductions cost ~15 % of the pass (rows are only ~3 vectors long).
    constexpr int kL = kPairRowMultiple;
    double vsax[kL] = {}, vsay[kL] = {}, vlxx[kL] = {}, vlxy[kL] = {}, vlyx[kL] = {}, vlyy[kL] = {}, vsq[kL] = {},
           vsas[kL] = {}, vsxs[kL] = {}, vsys[kL] = {}, vscond[kL] = {};
    for (const IndexRange& row : rows) {
      const std::int32_t whole_end = row.begin + (row.end - row.begin) / kL * kL;
      for (std::int32_t b0 = row.begin; b0 < whole_end; b0 += kL) {
#pragma omp simd
        for (int l = 0; l < kL; ++l)
          pair(b0 + l, vsax[l], vsay[l], vlxx[l], vlxy[l], vlyx[l], vlyy[l], vsq[l], vsas[l], vsxs[l], vsys[l], vscond[l]);
      }
      // rare: no room to pad the row to whole vectors (ends of the particle array)
      for (std::int32_t b = whole_end; b < row.end; ++b)
        pair(b, vsax[0], vsay[0], vlxx[0], vlxy[0], vlyx[0], vlyy[0], vsq[0], vsas[0], vsxs[0], vsys[0], vscond[0]);
    }
    double sax = 0, say = 0, lxx = 0, lxy = 0, lyx = 0, lyy = 0, sq = 0, sas = 0, sxs = 0, sys = 0, scond = 0;
    for (int l = 0; l < kL; ++l) {
      sax += vsax[l];
      say += vsay[l];
      lxx += vlxx[l];
      lxy += vlxy[l];
      lyx += vlyx[l];
      lyy += vlyy[l];
      sq += vsq[l];
      sas += vsas[l];
      sxs += vsxs[l];
      sys += vsys[l];
      scond += vscond[l];
    }
    out.ax[a] = sax;
    out.ay[a] = say;
    const double bxx = in.bxx[a], bxy = in.bxy[a], byy = in.byy[a];
    out.lxx[a] = lxx * bxx + lxy * bxy;
    out.lxy[a] = lxx * bxy + lxy * byy;
    out.lyx[a] = lyx * bxx + lyy * bxy;
    out.lyy[a] = lyx * bxy + lyy * byy;
    out.av_heating[a] = 0.5 * sq;
    out.as_power[a] = 0.5 * sas;
    out.xsph_vx[a] = prm.xsph_eps * sxs;
    out.xsph_vy[a] = prm.xsph_eps * sys;
    out.conduction[a] = scond;
  }
}

template <class Kernel>
using RangeFn = void (*)(const NeighbourGrid&, std::size_t, std::size_t, const PassInputs&, const PassOutputs&,
                         const PassParams&, const Kernel&);

// One entry point per instruction set (different names: same-named functions with different
// target attributes would be GCC function multiversions).
template <class Kernel, bool kHeat, int kN>
void range_generic(const NeighbourGrid& g, std::size_t a0, std::size_t a1, const PassInputs& in,
                   const PassOutputs& out, const PassParams& prm, const Kernel& k) {
  pass_body<Kernel, kHeat, kN>(g, a0, a1, in, out, prm, k);
}
#if defined(__x86_64__)
template <class Kernel, bool kHeat, int kN>
[[gnu::target("avx2,fma")]] void range_avx2(const NeighbourGrid& g, std::size_t a0, std::size_t a1,
                                            const PassInputs& in, const PassOutputs& out, const PassParams& prm,
                                            const Kernel& k) {
  pass_body<Kernel, kHeat, kN>(g, a0, a1, in, out, prm, k);
}
template <class Kernel, bool kHeat, int kN>
[[gnu::target("avx512f,avx512dq,avx512vl,avx2,fma")]] void range_avx512(
    const NeighbourGrid& g, std::size_t a0, std::size_t a1, const PassInputs& in, const PassOutputs& out,
    const PassParams& prm, const Kernel& k) {
  pass_body<Kernel, kHeat, kN>(g, a0, a1, in, out, prm, k);
}
#endif

template <class Kernel, bool kHeat, int kN>
RangeFn<Kernel> pick_isa() {
#if defined(__x86_64__)
  switch (simd_level()) {
    case SimdLevel::kAvx512: return &range_avx512<Kernel, kHeat, kN>;
    case SimdLevel::kAvx2: return &range_avx2<Kernel, kHeat, kN>;
    default: break;
  }
#endif
  return &range_generic<Kernel, kHeat, kN>;
}

template <class Kernel>
RangeFn<Kernel> pick(const PassParams& prm) {
  const int mode = !prm.artificial_stress          ? 0
                   : prm.artificial_stress_closing ? -2
                   : prm.artificial_stress_n == 4  ? 4
                                                   : -1;
  if (prm.conduction) {
    if (mode == 0) return pick_isa<Kernel, true, 0>();
    if (mode == 4) return pick_isa<Kernel, true, 4>();
    if (mode == -2) return pick_isa<Kernel, true, -2>();
    return pick_isa<Kernel, true, -1>();
  }
  if (mode == 0) return pick_isa<Kernel, false, 0>();
  if (mode == 4) return pick_isa<Kernel, false, 4>();
  if (mode == -2) return pick_isa<Kernel, false, -2>();
  return pick_isa<Kernel, false, -1>();
}

template <class Kernel>
void dispatch(const NeighbourGrid& grid, std::size_t n, const PassInputs& in, const PassOutputs& out,
              const PassParams& prm) {
  const Kernel kern(prm.h_m);
  const RangeFn<Kernel> fn = pick<Kernel>(prm);
  // Chunks of kChunk particles handed out dynamically: the cost per particle varies (surface,
  // chip, tool), and a chunk is long enough that the call through fn costs nothing.
  constexpr std::size_t kChunk = 256;
  const std::size_t chunks = (n + kChunk - 1) / kChunk;
#pragma omp parallel for schedule(dynamic, 1) num_threads(prm.threads)
  for (std::size_t c = 0; c < chunks; ++c) fn(grid, c * kChunk, std::min(n, (c + 1) * kChunk), in, out, prm, kern);
}

}  // namespace

void fused_pass(const NeighbourGrid& grid, std::size_t n, const PassInputs& in, const PassOutputs& out,
                const PassParams& params) {
  if (params.kernel == KernelKind::kWendlandC2)
    dispatch<WendlandC2Kernel>(grid, n, in, out, params);
  else
    dispatch<CubicSplineKernel>(grid, n, in, out, params);
}

}  // namespace sphcut::sph
