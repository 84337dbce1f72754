#pragma once
// The seed's Table 3 cut (AA7075-T6, rake 0, clearance 7°, edge radius 20 µm, 10 m/s) at a given
// feed and resolution: the spec the cutting tests start from.
#include "core/sph/cutting/orthogonal_spec.hpp"

namespace sphcut::sph::test {

inline OrthogonalSpec seed_cut_spec(double feed_um, double particles_per_feed) {
  OrthogonalSpec s = seed_table3_spec();
  s.feed_um = feed_um;
  s.particles_per_feed = particles_per_feed;
  return s;
}

}  // namespace sphcut::sph::test
