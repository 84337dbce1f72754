// Ensemble realisations: seed 0 is the unperturbed lattice, other seeds move each workpiece
// particle by at most kRealisationJitterDx dx per coordinate, reproducibly; the seed is part of
// the run's identity (canonical JSON) and is validated.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/common/error.hpp"
#include "core/sph/cutting/orthogonal_run.hpp"
#include "core/sph/cutting/realisation.hpp"
#include "core/sph/cutting/workpiece_scene.hpp"

using namespace sphcut::sph;

namespace {
ParticleSet scene_lattice(double* dx_m) {
  ToolProfile tool({0, 7, 20e-6, 0, 0});
  SceneOptions o;
  o.feed_m = 200e-6;
  o.particles_per_feed = 4;
  const auto s = plan_scene(o, tool);
  *dx_m = s.dx_m;
  return build_scene_particles(s, tool, 2810, 294, true);
}

// Largest |coordinate change| of workpiece particles, and whether any other particle moved.
double max_shift(const ParticleSet& a, const ParticleSet& b, bool* others_moved) {
  double m = 0;
  *others_moved = false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const double d = std::max(std::fabs(a.x_m[i] - b.x_m[i]), std::fabs(a.y_m[i] - b.y_m[i]));
    if (a.kind[i] == static_cast<std::uint8_t>(ParticleKind::kWorkpiece)) m = std::max(m, d);
    else if (d != 0) *others_moved = true;
  }
  return m;
}

OrthogonalSpec small_cut() {
  OrthogonalSpec s;
  s.material_name = "AA7075-T6";
  s.feed_um = 100;
  s.rake_deg = 0;
  s.clearance_deg = 7;
  s.edge_radius_um = 20;
  s.speed_m_per_s = 10;
  s.particles_per_feed = 3;
  s.cut_length_mm = 0.4;
  s.threads = 1;
  s.conduction = "off";
  return s;
}
}  // namespace

TEST(Realisation, SeedZeroLeavesTheLatticeBitIdentical) {
  double dx = 0;
  const ParticleSet ref = scene_lattice(&dx);
  ParticleSet ps = ref;
  jitter_initial_lattice(ps, 0, dx);
  EXPECT_EQ(ps.x_m, ref.x_m);
  EXPECT_EQ(ps.y_m, ref.y_m);
}

TEST(Realisation, TwoSeedsGiveDifferentLatticesWithinTheAmplitude) {
  double dx = 0;
  const ParticleSet ref = scene_lattice(&dx);
  ParticleSet a = ref, b = ref, a2 = ref;
  jitter_initial_lattice(a, 1, dx);
  jitter_initial_lattice(b, 2, dx);
  jitter_initial_lattice(a2, 1, dx);
  bool others = false;
  const double amp = kRealisationJitterDx * dx;
  const double sa = max_shift(ref, a, &others);
  EXPECT_FALSE(others);  // tool and clamped particles stay on their lattice
  EXPECT_LE(sa, amp);
  EXPECT_GT(sa, 0.9 * amp);  // thousands of uniform draws reach close to the bound
  EXPECT_LE(max_shift(ref, b, &others), amp);
  EXPECT_GT(max_shift(a, b, &others), 0.5 * amp);  // the seeds differ particle by particle
  EXPECT_EQ(a.x_m, a2.x_m);  // reproducible
  EXPECT_EQ(a.y_m, a2.y_m);
  // no net drift: the mean displacement is ~amp / sqrt(3 N), far below the amplitude
  double mean_dx = 0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a.kind[i] == static_cast<std::uint8_t>(ParticleKind::kWorkpiece)) mean_dx += a.x_m[i] - ref.x_m[i], ++n;
  EXPECT_LT(std::fabs(mean_dx / double(n)), 0.05 * amp);
}

TEST(Realisation, SeedIsPartOfTheRunIdentityAndValidated) {
  auto a = small_cut(), b = small_cut();
  b.realisation_seed = 1;
  EXPECT_NE(canonical_json(a), canonical_json(b));
  b.realisation_seed = -1;
  try {
    validate(b);
    FAIL();
  } catch (const sphcut::InvalidArgument& e) {
    EXPECT_EQ(e.field(), "realisation_seed");
    EXPECT_NE(std::string(e.what()).find("2147483647"), std::string::npos);
  }
}

// The jitter reaches the forces (a different realisation of the same cut) without changing the
// physics: a short coarse cut's cutting force stays close. Seed 0 twice is bit-identical.
TEST(Realisation, AJitteredCutIsAnotherSampleOfTheSameForce) {
  auto s = small_cut();
  const auto r0 = run_orthogonal(s);
  const auto r0b = run_orthogonal(s);
  s.realisation_seed = 7;
  const auto r7 = run_orthogonal(s);
  EXPECT_EQ(r0.fc_n_per_mm, r0b.fc_n_per_mm);
  EXPECT_EQ(r0.time_us, r0b.time_us);
  EXPECT_NE(r0.fc_series_n_per_mm, r7.fc_series_n_per_mm);
  EXPECT_NEAR(r7.fc_n_per_mm, r0.fc_n_per_mm, 0.15 * r0.fc_n_per_mm);
}

// An ensemble's last seed is the first plus realisations - 1: it may reach the largest seed, not pass it.
TEST(Realisation, EnsembleSeedsStayWithinTheSeedRange) {
  EXPECT_NO_THROW(sphcut::sph::require_ensemble_seeds("realisation_seed", sphcut::sph::kMaxRealisationSeed, 1));
  EXPECT_NO_THROW(sphcut::sph::require_ensemble_seeds("realisation_seed", sphcut::sph::kMaxRealisationSeed - 3, 4));
  try {
    sphcut::sph::require_ensemble_seeds("solver.realisation_seed", sphcut::sph::kMaxRealisationSeed - 3, 5);
    FAIL() << "seed past the range accepted";
  } catch (const sphcut::InvalidArgument& e) {
    EXPECT_EQ(e.field(), "solver.realisation_seed");
  }
}
