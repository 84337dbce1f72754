#include "core/milling/initial_stock.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace sphcut::milling {

void initialise_swept_stock(HeightField& map, const CutGeometry& g, double u0) {
  const double R0 = g.radius_mm, fx = g.feed_x, fz = g.feed_z;
  const int nx = map.nx();
  std::vector<double> x(nx), top(nx);
  for (int i = 0; i < nx; ++i) x[i] = map.center_x_mm(i), top[i] = g.stock_top_z_mm(x[i]);
  // On a level path the closest centre-line point is u* = x fx, whatever the row: the columns
  // with u* <= u0 (behind the sphere's centre) form a prefix, where the envelope is the cylinder.
  int i_star = 0;
  if (fz == 0)
    while (i_star < nx && x[i_star] * fx <= u0) ++i_star;
  for (int j = 0; j < map.ny(); ++j) {
    const double y = map.center_y_mm(j);
    if (!g.inside_wall(0.0, y)) continue;  // the wall is along x: the row stays empty
    double* z_row = &map.z(0, j);
    if (std::abs(y) >= R0) {  // beyond the ball's reach: the top plane
      for (int i = 0; i < nx; ++i) z_row[i] = top[i];
      continue;
    }
    const double half_chord = std::sqrt(R0 * R0 - y * y), y2 = y * y;
    const double z_cyl_level = R0 - half_chord / fx;  // the cylinder on a level path
    for (int i = 0; i < i_star; ++i) z_row[i] = std::min(top[i], z_cyl_level);
    if (fz == 0) {  // beyond the prefix u* = x fx > u0: the sphere, where it reaches
      for (int i = i_star; i < nx; ++i) {
        const double dx = x[i] - u0 * fx, rho2 = dx * dx + y2;
        z_row[i] = rho2 < R0 * R0 ? std::min(top[i], u0 * fz + R0 - std::sqrt(R0 * R0 - rho2)) : top[i];
      }
      continue;
    }
    for (int i = i_star; i < nx; ++i) {
      const double z_cyl = R0 + (x[i] * fz - half_chord) / fx;  // fz != 0 here
      const double u_star = x[i] * fx + (z_cyl - R0) * fz;  // closest centre-line point
      double env = 1e300;
      if (u_star <= u0) {
        env = z_cyl;
      } else {
        const double dx = x[i] - u0 * fx, rho2 = dx * dx + y2;
        if (rho2 < R0 * R0) env = u0 * fz + R0 - std::sqrt(R0 * R0 - rho2);
      }
      z_row[i] = std::min(top[i], env);
    }
  }
}

}  // namespace sphcut::milling
