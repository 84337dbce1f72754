#include "core/sph/derivatives.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/sph/artificial_stress.hpp"
#include "core/sph/artificial_viscosity.hpp"
#include "core/sph/heat.hpp"
#include "core/sph/kernel.hpp"
#include "core/sph/simd_level.hpp"
#include "core/sph/thread_blocks.hpp"

namespace sphcut::sph {

namespace {

// The pass over the sorted particles [a0, a1). Always inlined into the per-ISA entry points below,
// so that the same source is compiled once per instruction set.
// kN > 0: artificial-stress exponent fixed at compile time (the common n = 4); 0: off; -1: runtime;
// -2: runtime, ArtificialStressForm::kClosingPairs.
// Real: the pair arithmetic (double, or float with float inputs and 16-wide rows).
// kB: also sum the moment matrix M_a and apply B_a = M_a^-1 of this evaluation to the velocity
// gradient (PassParams::renormalise), instead of the given in.bxx..
template <class Real, class Kernel, bool kHeat, int kN, bool kB>
[[gnu::always_inline]] inline void pass_body(const NeighbourGrid& grid, std::size_t a0, std::size_t a1,
                                             const PassInputsT<Real>& in, const PassOutputs& out,
                                             const PassParams& prm, const Kernel& kern) {
  using T = Real;
  const T h = T(prm.h_m), eta2 = T(0.01 * prm.h_m * prm.h_m), c0 = T(prm.c0_m_per_s);
  const double support = prm.trim_support_m > 0 ? prm.trim_support_m : 2.0 * prm.h_m;
  const T alpha = T(prm.av_alpha), beta = T(prm.av_beta), inv_wdx = T(prm.inv_w_dx);
  const int n_runtime = prm.artificial_stress_n;
  const T* __restrict x = in.x_m;
  const T* __restrict y = in.y_m;
  const T* __restrict vx = in.vx;
  const T* __restrict vy = in.vy;
  const T* __restrict mass = in.mass;
  const T* __restrict inv_rho = in.inv_rho;
  const T* __restrict vol = in.volume;
  const T* __restrict cxx = in.cxx;
  const T* __restrict cxy = in.cxy;
  const T* __restrict cyx = in.cyx;
  const T* __restrict cyy = in.cyy;
  const T* __restrict rxx = in.rxx;
  const T* __restrict rxy = in.rxy;
  const T* __restrict ryy = in.ryy;
  const T* __restrict temp = in.temperature_k;
  const T* __restrict k_ratio = in.conductivity_ratio;
  const T k_mixed = T(prm.mixed_pair_conductivity);
  constexpr int kL = pair_row_multiple<T>;
  const T* __restrict trim_x = in.trim_x ? in.trim_x : x;
  NeighbourGrid::RowTrim trim;

  for (std::size_t a = a0; a < a1; ++a) {
    if (in.skip && in.skip[a]) {  // held by the active zone: no rates
      out.ax[a] = out.ay[a] = out.lxx[a] = out.lxy[a] = out.lyx[a] = out.lyy[a] = 0.0;
      out.av_heating[a] = out.as_power[a] = out.xsph_vx[a] = out.xsph_vy[a] = out.conduction[a] = 0.0;
      if constexpr (kB) {
        out.bxx[a] = out.byy[a] = 1.0;
        out.bxy[a] = 0.0;
      }
      continue;
    }
    IndexRange local[3];
    const IndexRange* rows = local;
    if (in.rows)
      rows = in.rows + 3 * a;
    else
      grid.padded_rows<T>(a, local, kL, trim_x, support, trim);
    const T xa = x[a], ya = y[a], vxa = vx[a], vya = vy[a], inv_rhoa = inv_rho[a];
    const T cxxa = cxx[a], cxya = cxy[a], cyxa = cyx[a], cyya = cyy[a];
    const T rxxa = rxx[a], rxya = rxy[a], ryya = ryy[a];
    const T ta = kHeat ? temp[a] : T(0);
    const T ka = kHeat ? k_ratio[a] : T(0);
    // The terms of one pair (a, b), added to the given sums.
    auto pair = [&](std::int32_t b, T& sax, T& say, T& lxx, T& lxy, T& lyx, T& lyy, T& sq, T& sas, T& sxs, T& sys,
                    T& scond, T& mxx, T& mxy, T& myy) __attribute__((always_inline)) {
      const T dx = xa - x[b], dy = ya - y[b];
      const T r2 = dx * dx + dy * dy;
      T w, f;
      kern.eval(std::sqrt(r2), w, f);
      const T gx = f * dx, gy = f * dy;  // grad_a W_ab
      const T dvx = vxa - vx[b], dvy = vya - vy[b];
      const T mb = mass[b], vb = vol[b];
      // 1/rho_bar as the mean of reciprocals: equal to 2/(rho_a + rho_b) to second order, no division
      const T inv_rho_bar = T(0.5) * (inv_rhoa + inv_rho[b]);
      const T inv_r2e = T(1) / (r2 + eta2);
      const T pi_ab = artificial_viscosity(dvx * dx + dvy * dy, inv_r2e, h, c0, inv_rho_bar, alpha, beta);
      // stress part (sigma_a/rho_a^2 B_a + sigma_b/rho_b^2 B_b): momentum-conserving corrected form
      T pxx = cxxa + cxx[b] - pi_ab, pxy = cxya + cxy[b], pyx = cyxa + cyx[b], pyy = cyya + cyy[b] - pi_ab;
      if constexpr (kN != 0) {
        const T fw = w * inv_wdx;
        T fn;
        if constexpr (kN == 4) {
          const T f2 = fw * fw;
          fn = f2 * f2;
        } else if constexpr (kN == -2) {
          fn = artificial_stress_closing_factor(fw, n_runtime);
        } else {
          fn = artificial_stress_factor(fw, n_runtime);
        }
        const T qxx = fn * (rxxa + rxx[b]), qxy = fn * (rxya + rxy[b]), qyy = fn * (ryya + ryy[b]);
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
      if constexpr (kB) {  // M_a = sum_b V_b (x_b - x_a) (x) grad_a W_ab
        const T vgx = vb * gx, vgy = vb * gy;
        mxx -= vgx * dx;
        mxy -= vgx * dy;
        myy -= vgy * dy;
      }
      sq += mb * pi_ab * (dvx * gx + dvy * gy);
      const T xw = mb * inv_rho_bar * w;
      sxs -= xw * dvx;
      sys -= xw * dvy;
      if constexpr (kHeat) {  // the pair's conductivity, folded into the first factor: between equals
        // it is theirs (1 in the material), so one conductivity keeps its bits (FMA contraction included)
        const T kb = k_ratio[b];
        const T k_ab = ka == kb ? ka : k_mixed;
        scond += conduction_pair(vb * k_ab, ta - temp[b], f, r2, inv_r2e);
      }
    };
    // One vector of partial sums per term across all rows, reduced once per particle: per-row
    // omp-simd reductions cost ~15 % of the pass (rows are only ~3 vectors long).
    T vsax[kL] = {}, vsay[kL] = {}, vlxx[kL] = {}, vlxy[kL] = {}, vlyx[kL] = {}, vlyy[kL] = {}, vsq[kL] = {},
           vsas[kL] = {}, vsxs[kL] = {}, vsys[kL] = {}, vscond[kL] = {}, vmxx[kL] = {}, vmxy[kL] = {}, vmyy[kL] = {};
    // The whole vectors of the three rows as one list of starts: one loop instead of three
    // short ones (a row is ~1 vector), so the loop's setup is paid once per particle. A row with a
    // scalar remainder (no room to pad it: only at the ends of the particle array) keeps the
    // row-by-row order, so the sums are the same bits either way.
    constexpr int kMaxStarts = 24;
    std::int32_t starts[kMaxStarts];
    int n_starts = 0;
    bool flat = true;
    for (int k = 0; k < 3 && flat; ++k) {
      const IndexRange row = rows[k];
      if ((row.end - row.begin) % kL != 0) flat = false;
      for (std::int32_t b0 = row.begin; flat && b0 < row.end; b0 += kL) {
        if (n_starts == kMaxStarts) flat = false;
        else starts[n_starts++] = b0;
      }
    }
    if (flat) {
      for (int j = 0; j < n_starts; ++j) {
        const std::int32_t s0 = starts[j];
#pragma omp simd
        for (int l = 0; l < kL; ++l)
          pair(s0 + l, vsax[l], vsay[l], vlxx[l], vlxy[l], vlyx[l], vlyy[l], vsq[l], vsas[l], vsxs[l], vsys[l],
               vscond[l], vmxx[l], vmxy[l], vmyy[l]);
      }
    } else {
      for (int k = 0; k < 3; ++k) {
        const IndexRange row = rows[k];
        const std::int32_t whole_end = row.begin + (row.end - row.begin) / kL * kL;
        for (std::int32_t b0 = row.begin; b0 < whole_end; b0 += kL) {
#pragma omp simd
          for (int l = 0; l < kL; ++l)
            pair(b0 + l, vsax[l], vsay[l], vlxx[l], vlxy[l], vlyx[l], vlyy[l], vsq[l], vsas[l], vsxs[l], vsys[l],
                 vscond[l], vmxx[l], vmxy[l], vmyy[l]);
        }
        for (std::int32_t b = whole_end; b < row.end; ++b)
          pair(b, vsax[0], vsay[0], vlxx[0], vlxy[0], vlyx[0], vlyy[0], vsq[0], vsas[0], vsxs[0], vsys[0], vscond[0],
               vmxx[0], vmxy[0], vmyy[0]);
      }
    }
    double sums[14];
    if constexpr (sizeof(T) == 4 && kL == 16) {  // all sums at once (simd_level.hpp), same bits
      const float* v[14] = {vsax, vsay, vlxx, vlxy, vlyx, vlyy, vsq, vsas, vsxs, vsys, vscond, vmxx, vmxy, vmyy};
      lane_sums16(v, kB ? 14 : 11, sums);
    } else {
      const T(*v[14])[kL] = {&vsax, &vsay, &vlxx, &vlxy, &vlyx, &vlyy, &vsq, &vsas, &vsxs, &vsys, &vscond, &vmxx, &vmxy, &vmyy};
      for (int k = 0; k < (kB ? 14 : 11); ++k) sums[k] = lane_sum(*v[k]);
    }
    const double sax = sums[0], say = sums[1], lxx = sums[2], lxy = sums[3], lyx = sums[4], lyy = sums[5],
                 sq = sums[6], sas = sums[7], sxs = sums[8], sys = sums[9], scond = sums[10];
    out.ax[a] = sax;
    out.ay[a] = say;
    double bxx, bxy, byy;
    if constexpr (kB) {  // as renormalisation.cpp: identity for the tool and for a near-singular M
      const double mxx = sums[11], mxy = sums[12], myy = sums[13];
      const double det = mxx * myy - mxy * mxy;
      if ((in.identity_b && in.identity_b[a]) || std::abs(det) < prm.renormalise_min_det) {
        bxx = byy = 1.0;
        bxy = 0.0;
      } else {
        const double inv = 1.0 / det;
        bxx = myy * inv;
        bxy = -mxy * inv;
        byy = mxx * inv;
      }
      out.bxx[a] = bxx;
      out.bxy[a] = bxy;
      out.byy[a] = byy;
    } else {
      bxx = in.bxx[a];
      bxy = in.bxy[a];
      byy = in.byy[a];
    }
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

template <class Real, class Kernel>
using RangeFn = void (*)(const NeighbourGrid&, std::size_t, std::size_t, const PassInputsT<Real>&, const PassOutputs&,
                         const PassParams&, const Kernel&);

// One entry point per instruction set (different names: same-named functions with different
// target attributes would be GCC function multiversions).
template <class Real, class Kernel, bool kHeat, int kN, bool kB>
void range_generic(const NeighbourGrid& g, std::size_t a0, std::size_t a1, const PassInputsT<Real>& in,
                   const PassOutputs& out, const PassParams& prm, const Kernel& k) {
  pass_body<Real, Kernel, kHeat, kN, kB>(g, a0, a1, in, out, prm, k);
}
#if defined(__x86_64__)
template <class Real, class Kernel, bool kHeat, int kN, bool kB>
[[gnu::target("avx2,fma")]] void range_avx2(const NeighbourGrid& g, std::size_t a0, std::size_t a1,
                                            const PassInputsT<Real>& in, const PassOutputs& out,
                                            const PassParams& prm, const Kernel& k) {
  pass_body<Real, Kernel, kHeat, kN, kB>(g, a0, a1, in, out, prm, k);
}
template <class Real, class Kernel, bool kHeat, int kN, bool kB>
[[gnu::target("avx512f,avx512dq,avx512vl,avx2,fma")]] void range_avx512(
    const NeighbourGrid& g, std::size_t a0, std::size_t a1, const PassInputsT<Real>& in, const PassOutputs& out,
    const PassParams& prm, const Kernel& k) {
  pass_body<Real, Kernel, kHeat, kN, kB>(g, a0, a1, in, out, prm, k);
}
#endif

template <class Real, class Kernel, bool kHeat, int kN, bool kB>
RangeFn<Real, Kernel> pick_isa() {
#if defined(__x86_64__)
  switch (simd_level()) {
    case SimdLevel::kAvx512: return &range_avx512<Real, Kernel, kHeat, kN, kB>;
    case SimdLevel::kAvx2: return &range_avx2<Real, Kernel, kHeat, kN, kB>;
    default: break;
  }
#endif
  return &range_generic<Real, Kernel, kHeat, kN, kB>;
}

template <class Real, class Kernel, bool kB>
RangeFn<Real, Kernel> pick_terms(const PassParams& prm) {
  const int mode = !prm.artificial_stress          ? 0
                   : prm.artificial_stress_closing ? -2
                   : prm.artificial_stress_n == 4  ? 4
                                                   : -1;
  if (prm.conduction) {
    if (mode == 0) return pick_isa<Real, Kernel, true, 0, kB>();
    if (mode == 4) return pick_isa<Real, Kernel, true, 4, kB>();
    if (mode == -2) return pick_isa<Real, Kernel, true, -2, kB>();
    return pick_isa<Real, Kernel, true, -1, kB>();
  }
  if (mode == 0) return pick_isa<Real, Kernel, false, 0, kB>();
  if (mode == 4) return pick_isa<Real, Kernel, false, 4, kB>();
  if (mode == -2) return pick_isa<Real, Kernel, false, -2, kB>();
  return pick_isa<Real, Kernel, false, -1, kB>();
}

template <class Real, class Kernel>
RangeFn<Real, Kernel> pick(const PassParams& prm) {
  return prm.renormalise ? pick_terms<Real, Kernel, true>(prm) : pick_terms<Real, Kernel, false>(prm);
}

template <class Real, class Kernel>
void dispatch(const NeighbourGrid& grid, std::size_t n, const PassInputsT<Real>& in, const PassOutputs& out,
              const PassParams& prm) {
  if (prm.conduction && !in.conductivity_ratio)
    throw std::logic_error("fused_pass: conduction needs the particles' conductivity ratios");
  const Kernel kern(prm.h_m);
  const RangeFn<Real, Kernel> fn = pick<Real, Kernel>(prm);
  // Contiguous blocks per thread: balanced by time when prm.balance is given (balanced_blocks.hpp),
  // else the split of the step's other loops (thread_blocks.hpp).
  if (prm.balance) {
    prm.balance->run(n, prm.threads, [&](std::size_t a0, std::size_t a1) { fn(grid, a0, a1, in, out, prm, kern); });
    return;
  }
#pragma omp parallel num_threads(prm.threads)
  {
    const auto [a0, a1] = thread_block(n, omp_get_thread_num(), omp_get_num_threads());
    fn(grid, a0, a1, in, out, prm, kern);
  }
}

}  // namespace

void fused_pass(const NeighbourGrid& grid, std::size_t n, const PassInputs& in, const PassOutputs& out,
                const PassParams& params) {
  if (params.kernel == KernelKind::kWendlandC2)
    dispatch<double, WendlandC2Kernel>(grid, n, in, out, params);
  else
    dispatch<double, CubicSplineKernel>(grid, n, in, out, params);
}

void fused_pass(const NeighbourGrid& grid, std::size_t n, const PassInputsFloat& in, const PassOutputs& out,
                const PassParams& params) {
  if (params.kernel == KernelKind::kWendlandC2)
    dispatch<float, WendlandC2KernelT<float>>(grid, n, in, out, params);
  else
    dispatch<float, CubicSplineKernelT<float>>(grid, n, in, out, params);
}

}  // namespace sphcut::sph
