// The leapfrog estimates and update loops are compiled per instruction set (SSE2, AVX2, AVX-512)
// without FMA contraction: every path must give the bits of the scalar one, since they are
// elementwise. Besides that, what each loop must do: the leapfrog formulas, the tool moving
// rigidly with zero deviatoric stress, held particles kept, plastic trials returned to the yield
// surface with their work booked.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include "core/sph/leapfrog_estimates.hpp"
#include "core/sph/leapfrog_update.hpp"
#include "core/sph/material.hpp"
#include "core/sph/particles.hpp"
#include "core/sph/simd_level.hpp"

using namespace sphcut::sph;

namespace {

constexpr auto kWorkK = static_cast<std::uint8_t>(ParticleKind::kWorkpiece);
constexpr auto kFixK = static_cast<std::uint8_t>(ParticleKind::kFixed);
constexpr auto kToolK = static_cast<std::uint8_t>(ParticleKind::kTool);

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}
bool same_bits(const std::vector<float>& a, const std::vector<float>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0;
}

// Restores the process's instruction-set level after a test that switches it.
struct SimdLevelGuard {
  SimdLevel saved = simd_level();
  ~SimdLevelGuard() { use_simd_level(saved); }
};

std::vector<SimdLevel> available_levels() {
  std::vector<SimdLevel> out;
  for (SimdLevel l : {SimdLevel::kGeneric, SimdLevel::kAvx2, SimdLevel::kAvx512})
    if (use_simd_level(l) == l) out.push_back(l);
  return out;
}

// A random particle state of AA7075-like scale: kinds mixed, stresses up to ~1 GPa, rates large
// enough that many trials yield.
struct Scene {
  std::size_t n;
  std::vector<std::uint8_t> kind, held;
  std::vector<double> x, y, mass, rho, temp, vx, vy, sxx, syy, sxy, szz, eps_p, eps_rate, pres;
  std::vector<double> drho, dtemp, ax, ay, dsxx, dsyy, dsxy, dszz;
  std::vector<double> bxx, bxy, byy;
  explicit Scene(std::size_t count, unsigned seed) : n(count) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    auto fill = [&](std::vector<double>& v, double centre, double spread) {
      v.resize(n);
      for (double& e : v) e = centre + spread * u(rng);
    };
    kind.resize(n);
    held.resize(n);
    for (std::size_t a = 0; a < n; ++a) {
      const int r = int(rng() % 10);
      kind[a] = r < 7 ? kWorkK : r < 8 ? kFixK : kToolK;
      held[a] = kind[a] != kToolK && rng() % 7 == 0;
    }
    fill(x, 1e-3, 1e-3);
    fill(y, 0.5e-3, 0.5e-3);
    fill(mass, 2.8e-6, 0.1e-6);
    fill(rho, 2810, 60);
    fill(temp, 500, 200);
    fill(vx, 0, 10);
    fill(vy, 0, 10);
    fill(sxx, 0, 4e8);
    fill(syy, 0, 4e8);
    fill(sxy, 0, 3e8);
    fill(szz, 0, 2e8);
    fill(eps_p, 0.5, 0.5);
    fill(eps_rate, 1e5, 1e5);
    fill(pres, 0, 1e8);
    fill(drho, 0, 1e8);
    fill(dtemp, 0, 1e8);
    fill(ax, 0, 1e8);
    fill(ay, 0, 1e8);
    fill(dsxx, 0, 1e16);
    fill(dsyy, 0, 1e16);
    fill(dsxy, 0, 1e16);
    fill(dszz, 0, 1e16);
    fill(bxx, 1, 0.3);
    fill(bxy, 0, 0.3);
    fill(byy, 1, 0.3);
  }
};

struct EstimateResult {
  std::vector<std::uint8_t> rigid;
  std::vector<double> rho, temp, vx, vy, sxx, syy, sxy, szz, txx, txy, tyy, rxx, ryy, rxy, vol, inv_rho, cxx, cxy, cyx,
      cyy;
  std::vector<float> x_f, y_f, vx_f, vy_f, mass_f, inv_rho_f, vol_f, t_f, cxx_f, cxy_f, cyx_f, cyy_f, rxx_f, rxy_f,
      ryy_f;
  double v2max = 0;
  std::vector<std::vector<double>*> doubles() {
    return {&rho, &temp, &vx, &vy, &sxx, &syy, &sxy, &szz, &txx, &txy, &tyy, &rxx, &ryy, &rxy, &vol, &inv_rho, &cxx, &cxy, &cyx, &cyy};
  }
  std::vector<std::vector<float>*> floats() {
    return {&x_f, &y_f, &vx_f, &vy_f, &mass_f, &inv_rho_f, &vol_f, &t_f, &cxx_f, &cxy_f, &cyx_f, &cyy_f, &rxx_f, &rxy_f, &ryy_f};
  }
};

EstimateResult run_estimates(const Scene& s, const Material& mat, StressTermForm form, int threads) {
  EstimateResult r;
  r.rigid.resize(s.n);
  std::vector<std::int64_t> kind_wide(s.n, -1);
  for (auto* v : r.doubles()) v->assign(s.n, -7.0);
  for (auto* v : r.floats()) v->assign(s.n, -7.0f);
  const EstimateInputs in{s.kind.data(), s.x.data(),    s.y.data(),    s.mass.data(), s.rho.data(),  s.temp.data(),
                          s.vx.data(),   s.vy.data(),   s.sxx.data(),  s.syy.data(),  s.sxy.data(),  s.szz.data(),
                          s.drho.data(), s.dtemp.data(), s.ax.data(),  s.ay.data(),   s.dsxx.data(), s.dsyy.data(),
                          s.dsxy.data(), s.dszz.data()};
  const StressTermArrays terms{r.txx.data(),   r.txy.data(),   r.tyy.data(),   s.bxx.data(),   s.bxy.data(),
                               s.byy.data(),   r.rxx.data(),   r.rxy.data(),   r.ryy.data(),   r.cxx.data(),
                               r.cxy.data(),   r.cyx.data(),   r.cyy.data(),   r.cxx_f.data(), r.cxy_f.data(),
                               r.cyx_f.data(), r.cyy_f.data(), r.rxx_f.data(), r.rxy_f.data(), r.ryy_f.data()};
  const EstimateOutputs out{r.rigid.data(), kind_wide.data(), r.rho.data(),  r.temp.data(),   r.vx.data(),     r.vy.data(),
                            r.sxx.data(),   r.syy.data(),  r.sxy.data(),    r.szz.data(),    r.txx.data(),
                            r.txy.data(),   r.tyy.data(),  r.rxx.data(),    r.ryy.data(),    r.rxy.data(),
                            r.vol.data(),   r.inv_rho.data(), r.x_f.data(), r.y_f.data(),    r.vx_f.data(),
                            r.vy_f.data(),  r.mass_f.data(), r.inv_rho_f.data(), r.vol_f.data(), r.t_f.data(), terms};
  EstimateParams p;
  p.half_dt_s = 0.5e-9;
  p.tool_vx = -10;
  p.tool_vy = 0.5;
  p.artificial_stress_eps = 0.3;
  p.x0 = 1e-3;
  p.y0 = 0.5e-3;
  p.eos = EquationOfState::from(mat);
  p.stress_terms = true;
  p.form = form;
  p.threads = threads;
  r.v2max = leapfrog_estimates(s.n, in, out, p);
  return r;
}

struct UpdateResult {
  Scene s;
  double sums[4] = {0, 0, 0, 0};
};

UpdateResult run_update(const Scene& start, const Material& mat, bool with_held, bool av_heating,
                        double tension_cutoff_pa = 0) {
  UpdateResult r{start};
  Scene& s = r.s;
  const std::size_t n = s.n;
  // estimates and pass sums of this evaluation: random, of the size a cut sees
  Scene e(n, 99);
  std::vector<double> lxx(n), lxy(n), lyx(n), lyy(n), qav(n), cond(n), xsx(n), xsy(n), vol(n);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (std::size_t a = 0; a < n; ++a) {
    lxx[a] = 1e6 * u(rng);
    lxy[a] = 1e6 * u(rng);
    lyx[a] = 1e6 * u(rng);
    lyy[a] = 1e6 * u(rng);
    qav[a] = 1e9 * std::abs(u(rng));
    cond[a] = 1e5 * u(rng);
    xsx[a] = 0.1 * u(rng);
    xsy[a] = 0.1 * u(rng);
    vol[a] = s.mass[a] / e.rho[a];
  }
  std::vector<double> lag(n, -1.0), void_work(n, -1.0);
  std::vector<std::int64_t> needs(n, 2), held_wide(n, -1), kind_wide(s.kind.begin(), s.kind.end());
  UpdateParams p;
  p.dt_s = 1.1e-9;
  p.dt_avg_s = 1.0e-9;
  p.tool_vx = -10;
  p.tool_vy = 0.5;
  p.shear_modulus_pa = mat.youngs_pa / (2.0 * (1.0 + mat.poisson));
  p.cp_j_per_kg_k = mat.cp_j_per_kg_k;
  p.conduction_factor = 2.0 * mat.conductivity_w_per_m_k / mat.cp_j_per_kg_k;
  p.av_heating = av_heating;
  p.taylor_quinney = mat.taylor_quinney;
  p.jc = mat.jc;
  p.eos = EquationOfState::from(mat, tension_cutoff_pa);
  const LeapfrogUpdate update(p);
  const UpdateState st{kind_wide.data(),  with_held ? s.held.data() : nullptr,
                       s.mass.data(),     s.x.data(),
                       s.y.data(),        s.vx.data(),
                       s.vy.data(),       s.rho.data(),
                       s.pres.data(),     s.sxx.data(),
                       s.syy.data(),      s.sxy.data(),
                       s.szz.data(),      s.eps_p.data(),
                       s.eps_rate.data(), s.temp.data()};
  const UpdateRates rt{s.drho.data(), s.ax.data(), s.ay.data(), s.dsxx.data(),
                       s.dsyy.data(), s.dsxy.data(), s.dszz.data(), s.dtemp.data()};
  const UpdateInputs in{e.rho.data(), e.sxx.data(), e.syy.data(), e.sxy.data(), e.szz.data(), vol.data(),
                        e.ax.data(),  e.ay.data(),  lxx.data(),   lxy.data(),   lyx.data(),   lyy.data(),
                        qav.data(),   cond.data(),  xsx.data(),   xsy.data()};
  const UpdateScratch sc{lag.data(), void_work.data(), needs.data(), held_wide.data()};
  for (std::size_t a0 = 0; a0 < n; a0 += 128) update(a0, std::min(n, a0 + 128), st, rt, in, sc, r.sums);
  return r;
}

std::vector<std::vector<double>*> state_fields(Scene& s) {
  return {&s.x,  &s.y,    &s.vx,   &s.vy,   &s.rho,  &s.temp, &s.sxx, &s.syy,  &s.sxy,  &s.szz, &s.eps_p,
          &s.eps_rate, &s.pres, &s.drho, &s.dtemp, &s.ax, &s.ay, &s.dsxx, &s.dsyy, &s.dsxy, &s.dszz};
}

}  // namespace

TEST(LeapfrogLoops, EstimatesGiveTheSameBitsOnEveryInstructionSetAndThreadCount) {
  SimdLevelGuard guard;
  const Scene s(1003, 1);  // not a multiple of any vector width: the remainders run too
  const Material mat = find_material("AA7075-T6");
  for (StressTermForm form : {StressTermForm::kCorrected, StressTermForm::kPlain, StressTermForm::kZero}) {
    use_simd_level(SimdLevel::kGeneric);
    EstimateResult ref = run_estimates(s, mat, form, 1);
    for (SimdLevel level : available_levels()) {
      use_simd_level(level);
      for (int threads : {1, 2}) {
        EstimateResult r = run_estimates(s, mat, form, threads);
        const auto rd = r.doubles(), refd = ref.doubles();
        for (std::size_t k = 0; k < rd.size(); ++k)
          EXPECT_TRUE(same_bits(*rd[k], *refd[k])) << "double field " << k << ", " << simd_level_name(level);
        const auto rf = r.floats(), reff = ref.floats();
        for (std::size_t k = 0; k < rf.size(); ++k)
          EXPECT_TRUE(same_bits(*rf[k], *reff[k])) << "float field " << k << ", " << simd_level_name(level);
        EXPECT_EQ(r.rigid, ref.rigid);
        EXPECT_EQ(r.v2max, ref.v2max);
      }
    }
  }
}

TEST(LeapfrogLoops, EstimatesFollowTheLeapfrogFormulas) {
  const Scene s(257, 2);
  const Material mat = find_material("AA7075-T6");
  const EquationOfState eos = EquationOfState::from(mat);
  const EstimateResult r = run_estimates(s, mat, StressTermForm::kCorrected, 1);
  const double half = 0.5e-9;
  double v2max = 10.0 * 10.0 + 0.5 * 0.5;  // the tool's speed is the floor
  for (std::size_t a = 0; a < s.n; ++a) {
    EXPECT_EQ(r.rho[a], s.rho[a] + half * s.drho[a]);
    EXPECT_EQ(r.temp[a], s.temp[a] + half * s.dtemp[a]);
    EXPECT_EQ(r.rigid[a], s.kind[a] == kToolK);
    if (s.kind[a] == kToolK) {
      EXPECT_EQ(r.vx[a], -10.0);
      EXPECT_EQ(r.vy[a], 0.5);
      EXPECT_EQ(r.sxx[a], 0.0);
      EXPECT_EQ(r.sxy[a], 0.0);
    } else if (s.kind[a] == kFixK) {
      EXPECT_EQ(r.vx[a], 0.0);
      EXPECT_EQ(r.vy[a], 0.0);
    } else {
      EXPECT_EQ(r.vx[a], s.vx[a] + half * s.ax[a]);
      EXPECT_EQ(r.sxy[a], s.sxy[a] + half * s.dsxy[a]);
    }
    v2max = std::max(v2max, r.vx[a] * r.vx[a] + r.vy[a] * r.vy[a]);
    const double pres = eos.pressure_pa(r.rho[a], r.temp[a]);
    EXPECT_DOUBLE_EQ(r.txx[a], (r.sxx[a] - pres) / (r.rho[a] * r.rho[a]));
    EXPECT_DOUBLE_EQ(r.vol[a], s.mass[a] / r.rho[a]);
    EXPECT_DOUBLE_EQ(r.cxy[a], r.txx[a] * s.bxy[a] + r.txy[a] * s.byy[a]);
    EXPECT_EQ(r.cxy_f[a], float(r.cxy[a]));
    EXPECT_EQ(r.x_f[a], float(s.x[a] - 1e-3));
  }
  EXPECT_EQ(r.v2max, v2max);
}

TEST(LeapfrogLoops, UpdateGivesTheSameBitsOnEveryInstructionSet) {
  SimdLevelGuard guard;
  const Scene s(1003, 3);
  const Material mat = find_material("AA7075-T6");
  for (bool held : {false, true})
    for (bool av : {false, true})
      for (double cutoff : {0.0, 1.5e9}) {  // with a tension cutoff, some particles reach the void floor
        use_simd_level(SimdLevel::kGeneric);
        UpdateResult ref = run_update(s, mat, held, av, cutoff);
        for (SimdLevel level : available_levels()) {
          use_simd_level(level);
          UpdateResult r = run_update(s, mat, held, av, cutoff);
          const auto f = state_fields(r.s), fref = state_fields(ref.s);
          for (std::size_t k = 0; k < f.size(); ++k)
            EXPECT_TRUE(same_bits(*f[k], *fref[k])) << "field " << k << ", " << simd_level_name(level);
          for (int k = 0; k < 4; ++k) EXPECT_EQ(r.sums[k], ref.sums[k]) << "sum " << k;
        }
      }
}

// Under a tension cutoff a dilating particle stops at the void floor (where the linear pressure is
// -cutoff), and the cutoff's work on the rest of its dilation is booked: m p_c (1/rho - 1/rho_floor)
// with rho the density the continuity equation gave. Without a cutoff nothing is floored or booked.
TEST(LeapfrogLoops, UpdateStopsDilationAtTheVoidFloorAndBooksTheOpeningWork) {
  const Scene s(1003, 6);
  const Material mat = find_material("AA7075-T6");
  const double cutoff = 0.8e9;  // floor 0.989 rho0: inside the scene's density spread
  const double floor = mat.density_kg_m3 * (1 - cutoff / mat.bulk_modulus_pa());
  const UpdateResult free = run_update(s, mat, false, false), cut = run_update(s, mat, false, false, cutoff);
  EXPECT_EQ(free.sums[3], 0.0);
  double opening = 0;
  int floored = 0;
  for (std::size_t a = 0; a < s.n; ++a) {
    const double rho_free = free.s.rho[a];  // the same rates: the density without the floor
    if (rho_free < floor && s.kind[a] != kToolK) {  // the rigid tool keeps its density
      ++floored;
      EXPECT_DOUBLE_EQ(cut.s.rho[a], floor);
      opening += s.mass[a] * cutoff * (1 / rho_free - 1 / floor);
    } else {
      EXPECT_EQ(cut.s.rho[a], rho_free);
    }
  }
  EXPECT_GT(floored, 20);
  EXPECT_NEAR(cut.sums[3], opening, 1e-9 * opening);
  EXPECT_GT(cut.sums[3], 0.0);
}

TEST(LeapfrogLoops, UpdateKeepsHeldParticlesMovesTheToolAndReturnsPlasticTrials) {
  const Scene s(1003, 4);
  const Material mat = find_material("AA7075-T6");
  const UpdateResult r = run_update(s, mat, true, true);
  const double g = mat.youngs_pa / (2.0 * (1.0 + mat.poisson));
  int returned = 0;
  for (std::size_t a = 0; a < s.n; ++a) {
    if (s.held[a]) {  // the state as it was, zero rates
      EXPECT_EQ(r.s.x[a], s.x[a]);
      EXPECT_EQ(r.s.sxx[a], s.sxx[a]);
      EXPECT_EQ(r.s.temp[a], s.temp[a]);
      EXPECT_EQ(r.s.drho[a], 0.0);
      EXPECT_EQ(r.s.dsxy[a], 0.0);
      EXPECT_EQ(r.s.eps_rate[a], 0.0);
    } else if (s.kind[a] == kToolK) {  // rigid motion, no deviatoric stress, density kept
      EXPECT_EQ(r.s.vx[a], -10.0);
      EXPECT_DOUBLE_EQ(r.s.x[a], s.x[a] + 1.1e-9 * -10.0);
      EXPECT_EQ(r.s.sxx[a], 0.0);
      EXPECT_EQ(r.s.rho[a], s.rho[a]);
      EXPECT_EQ(r.s.temp[a], s.temp[a]);
    } else {
      if (s.kind[a] == kFixK) {
        EXPECT_EQ(r.s.vx[a], 0.0);
      }
      if (r.s.eps_p[a] > s.eps_p[a]) {  // returned: on the yield surface, strain rate = increment / dt
        ++returned;
        const Deviatoric d{r.s.sxx[a], r.s.syy[a], r.s.szz[a], r.s.sxy[a]};
        const double de = r.s.eps_p[a] - s.eps_p[a];
        EXPECT_NEAR(r.s.eps_rate[a], de / 1.0e-9, 1e-9 * r.s.eps_rate[a]);
        // yield at the end of the increment, from the stored temperature (rate factor: C = 0 here)
        const double t_star = (s.temp[a] - mat.jc.tr_k) / (mat.jc.tm_k - mat.jc.tr_k);
        const double thermal = t_star <= 0 ? 1.0 : t_star >= 1 ? 0.0 : 1.0 - std::pow(t_star, mat.jc.m);
        const double yield = (mat.jc.a_pa + mat.jc.b_pa * std::pow(r.s.eps_p[a], mat.jc.n)) * thermal;
        EXPECT_NEAR(von_mises_pa(d), yield, 1e-6 * yield + 1e-3 * g * 1e-9);
        EXPECT_GT(r.s.temp[a], s.temp[a] + 1.0e-9 * r.s.dtemp[a]);  // plastic heat on top of the rate
      }
    }
  }
  EXPECT_GT(returned, 50);  // the random rates make many trials yield: the return path ran
  EXPECT_GT(r.sums[0], 0.0);  // plastic work booked
}
