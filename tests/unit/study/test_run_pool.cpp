// Concurrent real SPH runs (each on its own thread, one OpenMP thread) give bit for bit the
// numbers of the same runs one after another: no state is shared between runs.
#include <gtest/gtest.h>

#include "core/common/error.hpp"
#include "core/study/characterisation.hpp"
#include "core/study/run_pool.hpp"

using namespace sphcut;
using namespace sphcut::study;

namespace {
sph::OrthogonalSpec tiny_cut(double feed_um, int seed) {
  auto s = seed_characterisation_spec();
  s.feed_um = feed_um;
  s.edge_radius_um = 10;
  s.velocity_scale = 10;
  s.particles_per_feed = 3;
  s.cut_length_mm = 0.06;
  s.realisation_seed = seed;
  return s;
}
}  // namespace

TEST(RunPool, ConcurrentSphRunsMatchSequentialBitForBit) {
  const std::vector<sph::OrthogonalSpec> specs = {tiny_cut(100, 0), tiny_cut(100, 1), tiny_cut(120, 0),
                                                  tiny_cut(120, 2)};
  const auto seq = run_concurrently(specs, 1);
  const auto par = run_concurrently(specs, 4);
  ASSERT_EQ(seq.size(), 4u);
  for (std::size_t i = 0; i < specs.size(); ++i) {
    EXPECT_EQ(seq[i].result.fc_series_n_per_mm, par[i].result.fc_series_n_per_mm) << i;
    EXPECT_EQ(seq[i].result.ft_series_n_per_mm, par[i].result.ft_series_n_per_mm) << i;
    EXPECT_EQ(seq[i].result.steps, par[i].result.steps) << i;
    EXPECT_GT(seq[i].cpu_s, 0);
  }
  // The seed reaches the run (and the feed the scene).
  EXPECT_NE(seq[0].result.fc_series_n_per_mm, seq[1].result.fc_series_n_per_mm);
}

TEST(RunPool, BadThreadCountIsRejectedByName) {
  try {
    run_concurrently({}, 300);
    FAIL();
  } catch (const InvalidArgument& e) {
    EXPECT_EQ(e.field(), "threads");
  }
}
