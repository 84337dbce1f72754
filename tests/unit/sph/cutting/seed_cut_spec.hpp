#pragma once
// The seed's Table 3 cut (AA7075-T6, rake 0, clearance 7°, edge radius 20 µm, 10 m/s) at a given
// feed and resolution: the spec the cutting tests start from.
#include "core/sph/cutting/orthogonal_spec.hpp"

namespace sphcut::sph::test {

inline OrthogonalSpec seed_cut_spec(double feed_um, double particles_per_feed) {
  OrthogonalSpec s;
  s.material_name = "AA7075-T6";
  s.feed_um = feed_um;
  s.rake_deg = 0;
  s.clearance_deg = 7;
  s.edge_radius_um = 20;
  s.speed_m_per_s = 10;
  s.particles_per_feed = particles_per_feed;
  return s;
}

}  // namespace sphcut::sph::test
