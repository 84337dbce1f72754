// The leapfrog integrator of the Solver: x at whole steps; v, rho, s, T at half steps, with
// estimates at the whole step (from the last step's rates: the elastic trial rate, or with
// stress_estimate_from_actual_rate the actual one, radial return and plastic heat included)
// feeding one fused derivative pass per step.
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "core/common/error.hpp"
#include "core/sph/artificial_stress.hpp"
#include "core/sph/chunked_sums.hpp"
#include "core/sph/derivatives.hpp"
#include "core/sph/heat.hpp"
#include "core/sph/leapfrog_estimates.hpp"
#include "core/sph/leapfrog_update.hpp"
#include "core/sph/kernel.hpp"
#include "core/sph/plasticity.hpp"
#include "core/sph/quadratic_gradient.hpp"
#include "core/sph/renormalisation.hpp"
#include "core/sph/simd_level.hpp"
#include "core/sph/solver_state.hpp"
#include "core/sph/thread_blocks.hpp"
#include "core/sph/time_step.hpp"
#include "core/sph/tool_boundary.hpp"
#include "core/sph/tool_internal_forces.hpp"

namespace sphcut::sph {

using detail::kFix;
using detail::kRigid;
using detail::kWork;

void SolverState::sort_by_cell() {
  const std::size_t n = p.size();
  // Verlet skin: cells one support + skin tall keep every pair closer than 2h in each other's 3x3
  // cells until some particle has moved skin/2 from where the last sort saw it.
  const double skin = opt.neighbour_skin * 2.0 * h;
  if (skin > 0 && x_built.size() == n) {  // a changed particle count sorts again
    const double limit2 = 0.25 * skin * skin;
    double d2max = 0;
    // Serial, like the other loops of a few microseconds per step: a parallel region's fork and
    // join cost more than they save there, and much more when the worker thread has gone to sleep
    // (OMP_WAIT_POLICY=passive: 2 threads 1.43x instead of 1.84x on the bench).
    for (std::size_t a = 0; a < n; ++a) {
      const double ddx = p.x_m[a] - x_built[a], ddy = p.y_m[a] - y_built[a];
      d2max = std::max(d2max, ddx * ddx + ddy * ddy);
    }
    if (d2max < limit2) return;  // NaN positions fail this test too: the build reports them
  }
  grid_support_m = 2.0 * h + skin;
  ++grid_builds;
  grid.build(p.x_m.data(), p.y_m.data(), n, grid_support_m, threads);
  const auto& order = grid.order();
  std::vector<double>* fields[] = {&p.x_m, &p.y_m, &p.vx_m_per_s, &p.vy_m_per_s, &p.mass_kg_per_m, &p.rho_kg_per_m3,
                                   &p.p_pa, &p.sxx_pa, &p.sxy_pa, &p.syy_pa, &p.szz_pa, &p.eps_p,
                                   &p.eps_p_rate_per_s, &p.temperature_k, &ax_p, &ay_p, &drho_p, &dsxx_p, &dsyy_p,
                                   &dsxy_p, &dszz_p, &dt_p, &bxx, &bxy, &byy};
  // B of the last evaluation only where the next one reads it (fused renormalisation)
  lagged_b = lagged_b && bxx.size() == n && bxy.size() == n && byy.size() == n;
  const int kFields = int(sizeof(fields) / sizeof(fields[0])) - (lagged_b ? 0 : 3);
  // Only the places whose particle changed (moved_range): on the bench scene half the sorts
  // change nothing and the rest ~20 % of the places. One scratch array per field so the threads
  // permute whole fields independently (the serial permutation was ~3 % of a step, so it capped
  // the 2-thread speed-up). Per-thread blocks of every field instead measured ~5 % slower on 2
  // threads (48 streams per thread at once).
  const auto [k0, k1] = grid.moved_range();
  scratch_fields.resize(kFields);
  if (k0 < k1) {
#pragma omp parallel for schedule(static) num_threads(threads)
    for (int k = 0; k < kFields + 1; ++k) {
      if (k < kFields) {
        apply_order(*fields[k], order, scratch_fields[k], k0, k1);
      } else {
        apply_order(p.kind, order, scratch_u8, k0, k1);
        apply_order(p.id, order, scratch_i32, k0, k1);
      }
    }
  }
  if (skin > 0) {
    x_built = p.x_m;
    y_built = p.y_m;
    if (opt.pair_precision == PairPrecision::kFloat) {
      xf_built.resize(n);
      const double x0 = grid.centre_x_m();
      for (std::size_t a = 0; a < n; ++a) xf_built[a] = float(p.x_m[a] - x0);
    }
  }
}

const std::vector<std::uint32_t>& SolverState::tool_particles() {
  const std::size_t n = p.size();
  if (tool_index_stale || tool_index_build != grid_builds) {
    tool_index.clear();
    for (std::size_t a = 0; a < n; ++a)
      if (p.kind[a] == kRigid) tool_index.push_back(std::uint32_t(a));
    tool_index_build = grid_builds;
    tool_index_stale = false;
  }
  return tool_index;
}

const IndexRange* SolverState::cached_pass_rows(bool f32) {
  const std::size_t n = p.size();
  if (pass_rows_build == grid_builds && pass_rows.size() == 3 * n) return pass_rows.data();
  pass_rows.resize(3 * n);
  // Each thread trims its own block in increasing order, continuing from the last particle's
  // bounds (RowTrim): the rows padded_rows gives the pass, bit for bit.
#pragma omp parallel num_threads(threads)
  {
    const auto [a0, a1] = thread_block(n, omp_get_thread_num(), omp_get_num_threads());
    NeighbourGrid::RowTrim trim;
    for (std::size_t a = a0; a < a1; ++a) {
      if (f32)
        grid.padded_rows<float>(a, pass_rows.data() + 3 * a, pair_row_multiple<float>, xf_built.data(),
                                grid_support_m, trim);
      else
        grid.padded_rows<double>(a, pass_rows.data() + 3 * a, pair_row_multiple<double>, x_built.data(),
                                 grid_support_m, trim);
    }
  }
  pass_rows_build = grid_builds;
  return pass_rows.data();
}

StressTermArrays SolverState::stress_term_arrays(bool f32) {
  StressTermArrays s{txx.data(), txy.data(), tyy.data(), bxx.data(), bxy.data(), byy.data(), rxx.data(), rxy.data(),
                     ryy.data(), cxx.data(), cxy.data(), cyx.data(), cyy.data(), nullptr, nullptr, nullptr, nullptr,
                     nullptr, nullptr, nullptr};
  if (f32) {
    s.cxx_f = cxx_f.data();
    s.cxy_f = cxy_f.data();
    s.cyx_f = cyx_f.data();
    s.cyy_f = cyy_f.data();
    s.rxx_f = rxx_f.data();
    s.rxy_f = rxy_f.data();
    s.ryy_f = ryy_f.data();
  }
  return s;
}

StressTermForm SolverState::stress_term_form(bool correct_momentum) const {
  if (opt.second_order_gradient) return StressTermForm::kZero;  // from quadratic_stress_pass
  return correct_momentum ? StressTermForm::kCorrected : StressTermForm::kPlain;
}

void SolverState::estimates_and_stress_terms(double& vmax, bool early_terms, bool correct_momentum) {
  const std::size_t n = p.size();
  for (auto* v : {&vx_e, &vy_e, &rho_e, &sxx_e, &syy_e, &sxy_e, &szz_e, &t_e, &vol, &inv_rho, &txx, &txy, &tyy, &cxx, &cxy, &cyx, &cyy, &rxx, &rxy,
                  &ryy, &ax, &ay, &lxx, &lxy, &lyx, &lyy, &qav, &qas, &xsx, &xsy, &cond})
    v->resize(n);
  rigid_mask.resize(n);
  const bool f32 = opt.pair_precision == PairPrecision::kFloat;
  if (f32)
    for (auto* v : {&x_f, &y_f, &vx_f, &vy_f, &mass_f, &inv_rho_f, &vol_f, &t_f, &cxx_f, &cxy_f, &cyx_f, &cyy_f, &rxx_f,
                    &rxy_f, &ryy_f})
      v->resize(n);
  // With early terms B must be there already (the lagged one), or be the identity.
  if (early_terms && correct_momentum && bxx.size() != n) throw std::logic_error("estimates: stress terms without B");
  const EstimateInputs in{p.kind.data(),       p.x_m.data(),         p.y_m.data(),          p.mass_kg_per_m.data(),
                          p.rho_kg_per_m3.data(), p.temperature_k.data(), p.vx_m_per_s.data(), p.vy_m_per_s.data(),
                          p.sxx_pa.data(),     p.syy_pa.data(),      p.sxy_pa.data(),       p.szz_pa.data(),
                          drho_p.data(),       dt_p.data(),          ax_p.data(),           ay_p.data(),
                          dsxx_p.data(),       dsyy_p.data(),        dsxy_p.data(),         dszz_p.data()};
  kind_wide.resize(n);
  EstimateOutputs out{rigid_mask.data(), kind_wide.data(), rho_e.data(), t_e.data(),  vx_e.data(), vy_e.data(), sxx_e.data(),
                      syy_e.data(),      sxy_e.data(), szz_e.data(), txx.data(),  txy.data(),  tyy.data(),
                      rxx.data(),        ryy.data(),   rxy.data(),   vol.data(),  inv_rho.data(),
                      nullptr,           nullptr,      nullptr,      nullptr,     nullptr,     nullptr,
                      nullptr,           nullptr,      stress_term_arrays(f32)};
  if (f32) {
    out.x_f = x_f.data();
    out.y_f = y_f.data();
    out.vx_f = vx_f.data();
    out.vy_f = vy_f.data();
    out.mass_f = mass_f.data();
    out.inv_rho_f = inv_rho_f.data();
    out.volume_f = vol_f.data();
    out.t_f = t_f.data();
  }
  EstimateParams prm;
  prm.half_dt_s = 0.5 * dt_prev;
  prm.tool_vx = v_tool.x();
  prm.tool_vy = v_tool.y();
  prm.artificial_stress_eps = opt.artificial_stress_eps;
  prm.x0 = grid.centre_x_m();
  prm.y0 = grid.centre_y_m();
  prm.eos = eos;
  // final for every particle but a tool taking the material's stress (tool_boundary_stress below;
  // the step's stress-term loop writes those again)
  prm.stress_terms = early_terms;
  prm.form = stress_term_form(correct_momentum);
  prm.threads = threads;
  const double v2max = leapfrog_estimates(n, in, out, prm);
  vmax = std::sqrt(v2max);
  if (!opt.tool_stress_from_material) return;
  // Tool particles: the pressure (and optionally the shear) of the material next to them.
  // (Their artificial stress follows in step's stress-term loop, which saves a parallel region.)
  // The same neighbour loop sums what the ledger's contact power takes (tool_contact_power).
  for (auto* v : {&tool_gxx, &tool_gxy, &tool_gyx, &tool_gyy}) v->resize(n);
  const ToolMotionSums motion = tool_motion_sums();
  tool_boundary_stress(grid, tool_particles(), p.x_m.data(), p.y_m.data(), p.kind.data(), rho_e.data(),
                       opt.kernel, h, threads, opt.tool_shear_from_material, txx.data(), tyy.data(),
                       txy.data(), &motion);
}

ToolMotionSums SolverState::tool_motion_sums() {
  return {vx_e.data(), vy_e.data(), p.mass_kg_per_m.data(), tool_gxx.data(), tool_gxy.data(), tool_gyx.data(),
          tool_gyy.data()};
}

void SolverState::stored_energies(double& kinetic, double& elastic) const {
  const std::size_t n = p.size();
  const double inv_4g = 1.0 / (4.0 * g_pa);
  std::vector<double> scratch;  // rarely called (ledger start, energy()): no member scratch
  const auto sums = chunked_sums<2>(n, threads, scratch, [&](std::size_t a0, std::size_t a1, double* sum) {
    for (std::size_t a = a0; a < a1; ++a) {
      const double m = p.mass_kg_per_m[a], rho = p.rho_kg_per_m3[a];
      if (p.kind[a] == kWork)
        sum[0] += 0.5 * m * (p.vx_m_per_s[a] * p.vx_m_per_s[a] + p.vy_m_per_s[a] * p.vy_m_per_s[a]);
      const Deviatoric s{p.sxx_pa[a], p.syy_pa[a], p.szz_pa[a], p.sxy_pa[a]};
      sum[1] += m / rho * deviatoric_square(s) * inv_4g + m * eos.volumetric_energy_j_per_kg(rho);
    }
  });
  kinetic = sums[0];
  elastic = sums[1];
}

double SolverState::step() {
  const std::size_t n = p.size();
  threads = std::max(1, std::min(max_threads, static_cast<int>(n / 2048)));
  sort_by_cell();
  // Active zone: the caller's rule marks held particles (never the rigid tool) in sorted order.
  const std::uint8_t* held = nullptr;
  if (freeze) {
    frozen.assign(n, 0);
    freeze(p, time, frozen);
    long count = 0;
    for (std::size_t a = 0; a < n; ++a) {
      frozen[a] = frozen[a] && p.kind[a] != kRigid;
      count += frozen[a];
    }
    frozen_particle_steps += double(count);
    if (count > 0) held = frozen.data();
  }
  // Fused renormalisation: the force pass computes this evaluation's B for the velocity gradient;
  // the momentum stress terms take the last evaluation's (the first step computes B first).
  const bool fuse_b = opt.renormalise && opt.fused_renormalisation && !opt.second_order_gradient;
  const bool b_in_pass = fuse_b && lagged_b;
  const bool correct_momentum = opt.renormalise && opt.renormalise_momentum;
  // The momentum stress terms in the estimates loop already (saves a loop over every particle)
  // when the B they take is known before this step's sums: the lagged one, or none at all.
  const bool early_terms = b_in_pass || !correct_momentum;
  double vmax = 0;
  estimates_and_stress_terms(vmax, early_terms, correct_momentum);
  const std::uint8_t* renorm_skip_p = rigid_mask.data();
  if (held) {
    renorm_skip.resize(n);
    for (std::size_t a = 0; a < n; ++a) renorm_skip[a] = rigid_mask[a] | held[a];
    renorm_skip_p = renorm_skip.data();
  }

  if (opt.renormalise) {  // the pass writes B of every particle (identity where skipped)
    for (auto* v : {&bxx, &bxy, &byy}) v->resize(n);
  } else {
    bxx.assign(n, 1.0);
    bxy.assign(n, 0.0);
    byy.assign(n, 1.0);
  }
  const bool f32 = opt.pair_precision == PairPrecision::kFloat;
  if (b_in_pass) {
    for (auto* v : {&bxx_new, &bxy_new, &byy_new}) v->resize(n);
  } else if (opt.renormalise && f32) {
    rows_f.resize(3 * n);
    renormalisation_matrices(grid, x_f.data(), y_f.data(), vol_f.data(), n, opt.kernel, h, opt.renormalise_min_det,
                             renorm_skip_p, bxx.data(), bxy.data(), byy.data(), threads, rows_f.data(), &renorm_split,
                             opt.neighbour_skin > 0 ? xf_built.data() : nullptr, grid_support_m);
  }
  else if (opt.renormalise)
    renormalisation_matrices(grid, p.x_m.data(), p.y_m.data(), vol.data(), n, opt.kernel, h,
                             opt.renormalise_min_det, renorm_skip_p, bxx.data(), bxy.data(), byy.data(),
                             threads, &renorm_split);
  // The stress terms are final here (tool particles included): their float copies too. Those
  // the estimates loop already wrote (early_terms) are skipped.
  const double as_eps = opt.artificial_stress_eps;
  const bool rigid_as = opt.tool_stress_from_material && as_eps > 0;
  // With early_terms only a tool taking the material's stress is left: no loop without one.
  if (!early_terms || opt.tool_stress_from_material) {
    const StressTermArrays terms = stress_term_arrays(f32);
    const StressTermForm form = stress_term_form(correct_momentum);
    auto stress_terms_of = [&](std::size_t a) {
      if (rigid_as && rigid_mask[a]) {  // tool particles: the artificial stress of their material stress
        const double rho2 = rho_e[a] * rho_e[a];
        artificial_stress(txx[a] * rho2, tyy[a] * rho2, txy[a] * rho2, rho_e[a], as_eps, rxx[a], ryy[a], rxy[a]);
      }
      write_stress_terms(a, terms, form);
    };
    if (early_terms) {  // only the tool particles are left: serial (see sort_by_cell's skin test)
      for (const std::uint32_t a : tool_particles()) stress_terms_of(a);
    } else {
#pragma omp parallel for schedule(static) num_threads(threads)
      for (std::size_t a = 0; a < n; ++a) stress_terms_of(a);
    }
  }

  PassParams prm;
  prm.kernel = opt.kernel;
  prm.h_m = h;
  prm.c0_m_per_s = c0;
  prm.av_alpha = opt.av_alpha;
  prm.av_beta = opt.av_beta;
  prm.inv_w_dx = 1.0 / kernel_value(opt.kernel, h, dx);
  prm.artificial_stress_n = opt.artificial_stress_n;
  prm.artificial_stress = opt.artificial_stress_eps > 0;
  prm.artificial_stress_closing = opt.artificial_stress_form == ArtificialStressForm::kClosingPairs;
  prm.xsph_eps = opt.xsph_eps;
  prm.conduction = conduction_on(opt, mat);
  // the harmonic mean of the material's conductivity ratio (1) and the tool's (>= 0)
  prm.mixed_pair_conductivity = 2.0 * opt.tool_conductivity_ratio / (opt.tool_conductivity_ratio + 1.0);
  prm.threads = threads;
  prm.balance = &fused_split;
  prm.renormalise = b_in_pass;
  prm.renormalise_min_det = opt.renormalise_min_det;
  prm.trim_support_m = grid_support_m;
  const bool skin = opt.neighbour_skin > 0;
  // Rows from the renormalisation pass when it ran this step, else (with a skin) from the last sort.
  const bool rows_from_renorm = f32 && opt.renormalise && !b_in_pass;
  const IndexRange* sorted_rows = !rows_from_renorm && skin ? cached_pass_rows(f32) : nullptr;
  // With conduction, each particle's conductivity over the material's, by kind: refilled each step
  // only for a tool of its own conductivity (the sort permutes the kinds); else all 1, once.
  if (prm.conduction &&
      (opt.tool_conductivity_ratio != 1.0 || k_ratio.size() != n || (f32 && k_ratio_f.size() != n))) {
    k_ratio.resize(n);
    if (f32) k_ratio_f.resize(n);
    for (std::size_t a = 0; a < n; ++a) {
      k_ratio[a] = rigid_mask[a] ? opt.tool_conductivity_ratio : 1.0;
      if (f32) k_ratio_f[a] = float(k_ratio[a]);
    }
  }
  // clang-format off
  const PassInputs in{p.x_m.data(), p.y_m.data(), vx_e.data(), vy_e.data(), p.mass_kg_per_m.data(), inv_rho.data(),
                      vol.data(), cxx.data(), cxy.data(), cyx.data(), cyy.data(), rxx.data(), rxy.data(), ryy.data(),
                      t_e.data(), bxx.data(), bxy.data(), byy.data(), held, sorted_rows, rigid_mask.data(),
                      skin ? x_built.data() : nullptr, prm.conduction ? k_ratio.data() : nullptr};
  // clang-format on
  PassOutputs out{ax.data(),  ay.data(),  lxx.data(), lxy.data(), lyx.data(), lyy.data(),
                  qav.data(), qas.data(), xsx.data(), xsy.data(), cond.data()};
  if (b_in_pass) {
    out.bxx = bxx_new.data();
    out.bxy = bxy_new.data();
    out.byy = byy_new.data();
  }
  if (f32)
    fused_pass(grid, n,
               // clang-format off
               PassInputsFloat{x_f.data(), y_f.data(), vx_f.data(), vy_f.data(), mass_f.data(), inv_rho_f.data(),
                               vol_f.data(), cxx_f.data(), cxy_f.data(), cyx_f.data(), cyy_f.data(), rxx_f.data(),
                               rxy_f.data(), ryy_f.data(), t_f.data(), bxx.data(), bxy.data(), byy.data(), held,
                               rows_from_renorm ? rows_f.data() : sorted_rows, rigid_mask.data(),
                               skin ? xf_built.data() : nullptr, prm.conduction ? k_ratio_f.data() : nullptr},
               // clang-format on
               out, prm);
  else
    fused_pass(grid, n, in, out, prm);
  if (b_in_pass) {  // this evaluation's B: the next one's momentum terms
    bxx.swap(bxx_new);
    bxy.swap(bxy_new);
    byy.swap(byy_new);
  }
  lagged_b = fuse_b;
  if (opt.second_order_gradient)
    quadratic_stress_pass(grid, n, opt.kernel, h, opt.renormalise_min_det,
                          {p.x_m.data(), p.y_m.data(), vx_e.data(), vy_e.data(), vol.data(), rho_e.data(), txx.data(),
                           txy.data(), tyy.data(), rigid_mask.data()},
                          ax.data(), ay.data(), lxx.data(), lxy.data(), lyx.data(), lyy.data(), quadratic, threads);

  // The wall's Coulomb bound corrects the pair sums before anything reads them (tool force, ledger, update).
  if (!wall_friction.normal_of_id.empty()) {
    const WallFrictionInputs wi{p.x_m.data(), p.y_m.data(), vx_e.data(), vy_e.data(), p.mass_kg_per_m.data(),
                                vol.data(),   p.kind.data(), p.id.data(), cxx.data(), cxy.data(), cyx.data(),
                                cyy.data(),   bxx.data(),    bxy.data(),  byy.data()};
    const WallFrictionOutputs wo{ax.data(),       ay.data(),       lxx.data(),      lxy.data(),      lyx.data(),
                                 lyy.data(),      tool_gxx.data(), tool_gxy.data(), tool_gyx.data(), tool_gyy.data()};
    const WallFrictionStats ws = bound_tool_wall_traction(grid, n, wi, wo, wall_friction, opt.kernel, h);
    wall_slip_particle_steps += ws.slipping_particles;
    wall_release_particle_steps += ws.released_particles;
  }

  // Tool force from the SPH sums, taken before the hook adds its accelerations.
  // With groups (Solver::set_tool_force_groups) the same sums by group, in the same loop.
  double fx = 0, fy = 0;
  for (auto& f : f_tool_groups) f.setZero();
  const bool grouped = !f_tool_groups.empty();
  for (const std::uint32_t a : tool_particles()) {  // in index order: the bits of the loop over all
    fx += p.mass_kg_per_m[a] * ax[a];
    fy += p.mass_kg_per_m[a] * ay[a];
    if (grouped) {
      const auto id = std::size_t(p.id[a]);
      const std::size_t g = id < tool_group_of_id.size() ? tool_group_of_id[id] : 0;
      f_tool_groups[g] += p.mass_kg_per_m[a] * Eigen::Vector2d(ax[a], ay[a]);
    }
  }
  if (grouped) {  // a group's force is what the material exerts on it: the tool's own pairs out
    ToolPairTerms terms{p.x_m.data(), p.y_m.data(), p.mass_kg_per_m.data(), p.kind.data(), p.id.data(),
                        cxx.data(),   cxy.data(),   cyx.data(),             cyy.data()};
    if (opt.artificial_stress_eps > 0) {
      terms.rxx = rxx.data();
      terms.rxy = rxy.data();
      terms.ryy = ryy.data();
      terms.artificial_stress_n = opt.artificial_stress_n;
      terms.artificial_stress_closing = opt.artificial_stress_form == ArtificialStressForm::kClosingPairs;
      terms.inv_w_dx = prm.inv_w_dx;
    }
    f_tool_internal.resize(f_tool_groups.size());
    cross_group_tool_forces(grid, n, terms, tool_group_of_id, opt.kernel, h, f_tool_internal);
    for (std::size_t g = 0; g < f_tool_groups.size(); ++g) f_tool_groups[g] -= f_tool_internal[g];
  }
  Eigen::Vector2d f_hook(0, 0);
  // The hook only adds to ax, ay: its power on the material is the change of sum m a.v (the sum
  // after it is taken in the loop below, which saves a parallel region).
  double power_before = 0;
  if (external) {
    power_before = chunked_sums<1>(n, threads, chunk_sums, [&](std::size_t a0, std::size_t a1, double* pw) {
      for (std::size_t a = a0; a < a1; ++a)
        if (p.kind[a] == kWork) pw[0] += p.mass_kg_per_m[a] * (ax[a] * vx_e[a] + ay[a] * vy_e[a]);
    })[0];
    // The hook sees the velocities at the evaluation time, not the stored half-step ones.
    p.vx_m_per_s.swap(vx_e);
    p.vy_m_per_s.swap(vy_e);
    try {
      f_hook = external(p, ax, ay, time);
    } catch (...) {
      p.vx_m_per_s.swap(vx_e);
      p.vy_m_per_s.swap(vy_e);
      throw;
    }
    p.vx_m_per_s.swap(vx_e);
    p.vy_m_per_s.swap(vy_e);
  }
  f_tool = Eigen::Vector2d(fx, fy) + f_hook;

  // Time step: sound crossing plus an acceleration bound (contact impacts).
  // One loop for the largest acceleration, the artificial terms' power (ledger: AV dissipation +
  // work absorbed by the artificial stress) and the material power after the hook. Max is exact
  // in any order; the sums go by chunks (chunked_sums.hpp), slot 1 holds each chunk's max.
  const bool hooked = bool(external);
  const auto sums = chunked_sums<3>(n, threads, chunk_sums, [&](std::size_t a0, std::size_t a1, double* sum) {
    double a2 = 0;
    for (std::size_t a = a0; a < a1; ++a) {
      if (p.kind[a] == kWork) {
        a2 = std::max(a2, ax[a] * ax[a] + ay[a] * ay[a]);
        if (hooked) sum[2] += p.mass_kg_per_m[a] * (ax[a] * vx_e[a] + ay[a] * vy_e[a]);
      }
      sum[0] += p.mass_kg_per_m[a] * (qav[a] - qas[a]);
    }
    sum[1] = a2;
  });
  const double q_sum = sums[0];
  double a2max = 0;
  for (std::size_t c = 0; c < chunk_sums.size() / 3; ++c) a2max = std::max(a2max, chunk_sums[3 * c + 1]);
  // what the hook's interface absorbs: tool power minus the material's gain
  const double hook_contact_power = hooked ? -f_hook.dot(v_tool) - (sums[2] - power_before) : 0.0;
  if (!std::isfinite(a2max) || !std::isfinite(vmax))
    throw NumericalFailure("non-finite acceleration or velocity at step " + std::to_string(steps));
  double dt = time_step_limit_s(opt, mat, h, c0, vmax);
  if (a2max > 0) dt = std::min(dt, 0.25 * std::sqrt(h / std::sqrt(a2max)));
  const double dt_avg = 0.5 * (dt_prev + dt);

  // Energy ledger: the powers of this evaluation act over the interval its kick covers (dt_avg:
  // v goes from n-1/2 to n+1/2), the energies are those of the stored half-step state.
  {
    if (!ledger_started) {
      stored_energies(ke0, eel0);
      ledger_started = true;
    }
    // Tool stress from the material: the tool stores nothing, so what its stress terms take out
    // of the material beyond the tool's own work is dissipated at the contact.
    const double d_contact =
        opt.tool_stress_from_material
            ? -tool_contact_power(n, tool_particles(), p.mass_kg_per_m.data(), cxx.data(), cxy.data(),
                                  cyx.data(), cyy.data(), tool_motion_sums())
            : 0.0;
    w_ext += dt_avg * -f_tool.dot(v_tool);
    w_art += dt_avg * q_sum;
    w_contact += dt_avg * (d_contact + hook_contact_power);
  }

  // Leapfrog update: v, rho, s, T to the next half step; x to the next full step (leapfrog_update.hpp).
  UpdateParams up;
  up.dt_s = dt;
  up.dt_avg_s = dt_avg;
  up.tool_vx = v_tool.x();
  up.tool_vy = v_tool.y();
  up.shear_modulus_pa = g_pa;
  up.cp_j_per_kg_k = mat.cp_j_per_kg_k;
  up.conduction_factor = 2.0 * mat.conductivity_w_per_m_k / mat.cp_j_per_kg_k;
  up.tool_heat_capacity_ratio = prm.conduction ? opt.tool_heat_capacity_ratio : 0.0;
  up.plastic = mat.plastic;
  up.av_heating = opt.av_heating;
  up.av_heating_fraction = opt.av_heating_fraction;
  up.tool_fixed_density = opt.tool_stress_from_material;
  up.actual_rate_estimate = opt.stress_estimate_from_actual_rate;
  up.rate_hardening = opt.rate_hardening;
  up.thermal_softening = opt.thermal_softening;
  up.taylor_quinney = mat.taylor_quinney;
  up.jc = mat.jc;
  up.eos = eos;
  const LeapfrogUpdate update(up);
  const UpdateState state{kind_wide.data(), held, p.mass_kg_per_m.data(), p.x_m.data(), p.y_m.data(),
                          p.vx_m_per_s.data(), p.vy_m_per_s.data(), p.rho_kg_per_m3.data(), p.p_pa.data(),
                          p.sxx_pa.data(), p.syy_pa.data(), p.sxy_pa.data(), p.szz_pa.data(), p.eps_p.data(),
                          p.eps_p_rate_per_s.data(), p.temperature_k.data()};
  const UpdateRates rates{drho_p.data(), ax_p.data(), ay_p.data(), dsxx_p.data(),
                          dsyy_p.data(), dsxy_p.data(), dszz_p.data(), dt_p.data()};
  const UpdateInputs inputs{rho_e.data(), sxx_e.data(), syy_e.data(), sxy_e.data(), szz_e.data(), vol.data(),
                            ax.data(),    ay.data(),    lxx.data(),   lxy.data(),   lyx.data(),   lyy.data(),
                            qav.data(),   cond.data(),  xsx.data(),   xsy.data()};
  update_lag.resize(n);
  update_void_work.resize(n);
  update_needs_return.resize(n);
  if (held) update_held_wide.resize(n);
  const UpdateScratch scratch{update_lag.data(), update_void_work.data(), update_needs_return.data(),
                              update_held_wide.data()};
  // Balanced by time: the plastic particles (radial return, pow) gather in the shear zone, in one
  // thread's half of the sorted order. Sums: plastic work, return dissipation, estimate lag, void
  // opening (ledger).
  const auto w = chunked_sums<4>(
      n, threads, chunk_sums,
      [&](std::size_t a0, std::size_t a1, double* sum) { update(a0, a1, state, rates, inputs, scratch, sum); },
      &update_split);
  w_p += w[0];
  w_return += w[1];
  w_estimate += w[2];
  w_void += w[3];
  time += dt;
  dt_prev = dt;
  last_dt = dt;
  ++steps;
  return dt;
}

}  // namespace sphcut::sph
