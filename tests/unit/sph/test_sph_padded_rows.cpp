// NeighbourGrid::padded_rows trims the candidate rows to the support in x and widens them for the
// vector pair loops. Its promise: every particle closer than the support exactly once, any other
// particle it holds at least the support away (its pair terms are exactly zero), and (where room
// allows) lengths that are multiples of 8; continued trimming (RowTrim) changes nothing.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/sph/neighbour_grid.hpp"
#include "sph_test_blocks.hpp"

using namespace sphcut::sph;

TEST(NeighbourGrid, PaddedRowsAddOnlyParticlesBeyondTheSupportAndNoneTwice) {
  // A plate with a chip-like raised strip and holes: many empty cells, so the next particle in
  // sorted order after a row is often in another row, where a blind widening would double count.
  ParticleSet p;
  sphcut::sph::testing::add_block(p, 60, 8, 1.0, 0.0, 0.0, 1.0, ParticleKind::kWorkpiece);
  sphcut::sph::testing::add_block(p, 6, 20, 1.0, 40.0, 8.0, 1.0, ParticleKind::kWorkpiece);
  sphcut::sph::testing::add_block(p, 3, 3, 1.0, 10.0, 20.0, 1.0, ParticleKind::kWorkpiece);
  for (std::size_t i = 0; i < p.size(); ++i) p.y_m[i] += 0.2 * std::sin(7.0 * double(i));
  const double support = 2.6;
  NeighbourGrid grid;
  grid.build(p.x_m.data(), p.y_m.data(), p.size(), support);
  const auto& order = grid.order();
  const int n = static_cast<int>(p.size());
  std::vector<double> x(n), y(n);
  for (int k = 0; k < n; ++k) {
    x[k] = p.x_m[order[k]];
    y[k] = p.y_m[order[k]];
  }
  long ranges = 0, multiples = 0, added = 0, trimmed = 0;
  for (int a = 0; a < n; ++a) {
    IndexRange rows[3], padded[3];
    grid.rows(a, rows);
    grid.padded_rows(a, padded, 8, x.data(), support);
    std::vector<int> in_rows(n, 0), in_padded(n, 0);
    for (const auto& r : rows)
      for (int b = r.begin; b < r.end; ++b) ++in_rows[b];
    for (const auto& r : padded) {
      ASSERT_GE(r.begin, 0);
      ASSERT_LE(r.end, n);
      ASSERT_LE(r.begin, r.end);
      if (r.end > r.begin) {
        ++ranges;
        multiples += (r.end - r.begin) % 8 == 0;
      }
      for (int b = r.begin; b < r.end; ++b) ++in_padded[b];
    }
    for (int b = 0; b < n; ++b) {
      ASSERT_LE(in_padded[b], 1) << "candidate " << b << " of " << a << " counted twice";
      const bool near = std::hypot(x[a] - x[b], y[a] - y[b]) < support;
      if (near) {
        EXPECT_EQ(in_padded[b], 1) << "neighbour " << b << " of " << a << " lost";
      }
      if (in_padded[b] && !in_rows[b]) {
        ++added;
        EXPECT_FALSE(near) << "added " << b << " is inside the support of " << a;
      }
      if (in_rows[b] && !in_padded[b]) ++trimmed;
    }
  }
  EXPECT_GT(added, 0);                    // the widening happened
  EXPECT_GT(trimmed, 0);                  // and the trimming
  EXPECT_GT(multiples, 0.95 * ranges);    // and nearly every range is whole vectors
}

// The loops over particles continue the x trimming from the last particle of the same cell
// (NeighbourGrid::RowTrim): the same ranges as trimming each particle afresh, in double and in
// float positions, for 8- and 16-wide rows, whatever order of cells the loop meets.
TEST(NeighbourGrid, ContinuedTrimmingGivesTheSameRowsAsAFreshOne) {
  ParticleSet p;
  sphcut::sph::testing::add_block(p, 60, 8, 1.0, 0.0, 0.0, 1.0, ParticleKind::kWorkpiece);
  sphcut::sph::testing::add_block(p, 6, 20, 1.0, 40.0, 8.0, 1.0, ParticleKind::kWorkpiece);
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.x_m[i] += 0.3 * std::cos(5.0 * double(i));
    p.y_m[i] += 0.2 * std::sin(7.0 * double(i));
  }
  const double support = 2.6;
  NeighbourGrid grid;
  grid.build(p.x_m.data(), p.y_m.data(), p.size(), support);
  const auto& order = grid.order();
  const int n = static_cast<int>(p.size());
  std::vector<double> x(n);
  std::vector<float> xf(n);
  for (int k = 0; k < n; ++k) {
    x[k] = p.x_m[order[k]];
    xf[k] = float(x[k] - grid.centre_x_m());
  }
  long continued = 0;
  for (const int multiple : {8, 16}) {
    NeighbourGrid::RowTrim trim_d, trim_f;
    std::int32_t last_cell = -1;
    for (int a = 0; a < n; a += 1 + a % 3) {  // skips some particles, as held ones are skipped
      IndexRange fresh[3], cont[3], fresh_f[3], cont_f[3];
      grid.padded_rows(a, fresh, multiple, x.data(), support);
      grid.padded_rows(a, cont, multiple, x.data(), support, trim_d);
      grid.padded_rows(a, fresh_f, multiple, xf.data(), support);
      grid.padded_rows(a, cont_f, multiple, xf.data(), support, trim_f);
      for (int k = 0; k < 3; ++k) {
        EXPECT_EQ(cont[k].begin, fresh[k].begin) << "particle " << a << " row " << k;
        EXPECT_EQ(cont[k].end, fresh[k].end) << "particle " << a << " row " << k;
        EXPECT_EQ(cont_f[k].begin, fresh_f[k].begin) << "particle " << a << " row " << k;
        EXPECT_EQ(cont_f[k].end, fresh_f[k].end) << "particle " << a << " row " << k;
      }
      continued += trim_d.cell == last_cell;
      last_cell = trim_d.cell;
    }
  }
  EXPECT_GT(continued, n / 4);  // most calls continued from the last particle of their cell
}
