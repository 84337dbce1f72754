#include "core/sph/cutting/workpiece_scene.hpp"

#include <algorithm>
#include <cmath>

#include "core/common/error.hpp"

namespace sphcut::sph {
namespace {
void push_particle(ParticleSet& ps, double x, double y, double vx, double mass, double rho, double t_k,
                   ParticleKind kind) {
  ps.x_m.push_back(x);
  ps.y_m.push_back(y);
  ps.vx_m_per_s.push_back(vx);
  ps.vy_m_per_s.push_back(0);
  ps.mass_kg_per_m.push_back(mass);
  ps.rho_kg_per_m3.push_back(rho);
  ps.p_pa.push_back(0);
  ps.sxx_pa.push_back(0);
  ps.sxy_pa.push_back(0);
  ps.syy_pa.push_back(0);
  ps.szz_pa.push_back(0);
  ps.eps_p.push_back(0);
  ps.eps_p_rate_per_s.push_back(0);
  ps.temperature_k.push_back(t_k);
  ps.kind.push_back(static_cast<std::uint8_t>(kind));
  ps.id.push_back(static_cast<std::int32_t>(ps.id.size()));
}
}  // namespace

SceneLayout plan_scene(const SceneOptions& o, const ToolProfile& tool) {
  require_in_range("feed_um", o.feed_m * 1e6, 1, 5000);
  require_in_range("particles_per_feed", o.particles_per_feed, 2, 40);
  require_in_range("cut_length_mm", o.cut_length_m * 1e3, 0, 50);
  require_non_negative("depth_below_cut_um", o.depth_below_cut_m * 1e6);
  require_non_negative("margin_um", o.margin_m * 1e6);
  require_in_range("fixed_layers", o.fixed_layers, 1, 10);
  require_in_range("tool_layers", o.tool_layers, 1, 40);  // 40: a warming tool (orthogonal_spec.hpp)
  const ToolGeometry& g = tool.geometry();
  SceneLayout s{};
  s.feed_m = o.feed_m;
  s.dx_m = o.feed_m / o.particles_per_feed;
  s.cut_length_m = o.cut_length_m > 0 ? o.cut_length_m : std::max(10 * o.feed_m, 40 * s.dx_m);
  const double below = o.depth_below_cut_m > 0 ? o.depth_below_cut_m
                                                : std::max({2 * o.feed_m, 3 * g.edge_radius_m, 10 * s.dx_m});
  s.margin_m = o.margin_m > 0 ? o.margin_m : std::max(3 * o.feed_m, 15 * s.dx_m);
  // Whole lattice cells so the machined surface (y = -feed) falls between particle rows.
  const auto cells = [&](double len) { return std::ceil(len / s.dx_m - 1e-9) * s.dx_m; };
  s.workpiece_length_m = cells(s.cut_length_m + s.margin_m);
  s.workpiece_height_m = cells(o.feed_m + below + o.fixed_layers * s.dx_m);
  s.fixed_layers = o.fixed_layers;
  s.tool_layers = o.tool_layers;
  s.tool_fill_radius_m = 3 * o.feed_m + 2 * g.edge_radius_m + 1.2 * g.wear_land_m + 6 * s.dx_m;
  // Place the tool so its foremost surface point facing the workpiece (tool-frame heights
  // 0..feed, i.e. world -feed..0) lies half a spacing behind the workpiece end face.
  double min_x = 0;
  for (const auto& q : tool.sample_offset_curve(0, 0.25 * s.dx_m, 2 * o.feed_m + s.tool_fill_radius_m))
    if (q.y() <= o.feed_m + 0.5 * s.dx_m) min_x = std::min(min_x, q.x());
  const double gap = 0.5 * s.dx_m;
  s.tool_start_m = Eigen::Vector2d(s.workpiece_length_m + gap - min_x, -o.feed_m);
  s.tool_travel_m = gap + s.cut_length_m;
  return s;
}

ParticleSet build_scene_particles(const SceneLayout& s, const ToolProfile& tool, double rho0, double t0_k,
                                  bool with_tool_particles) {
  require_positive("density_kg_m3", rho0);
  const double dx = s.dx_m, mass = rho0 * dx * dx;
  const int nx = static_cast<int>(std::lround(s.workpiece_length_m / dx));
  const int ny = static_cast<int>(std::lround(s.workpiece_height_m / dx));
  ParticleSet ps;
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      const bool fixed = j >= ny - s.fixed_layers || i < s.fixed_layers;
      push_particle(ps, (i + 0.5) * dx, -(j + 0.5) * dx, 0, mass, rho0, t0_k,
                    fixed ? ParticleKind::kFixed : ParticleKind::kWorkpiece);
    }
  }
  if (with_tool_particles) {
    for (int k = 0; k < s.tool_layers; ++k)
      for (const auto& q : tool.sample_offset_curve((k + 0.5) * dx, dx, s.tool_fill_radius_m)) {
        const Eigen::Vector2d w = q + s.tool_start_m;
        push_particle(ps, w.x(), w.y(), 0, mass, rho0, t0_k, ParticleKind::kTool);
      }
  }
  return ps;
}

}  // namespace sphcut::sph
