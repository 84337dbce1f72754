#pragma once
// Orthogonal cutting scene layout: workpiece block sized from feed and cut length, clamped at its
// base and far end, and the tool placed just behind the workpiece edge with its lowest point at
// depth = feed. World frame: x along the cut, y up; uncut surface at y = 0, machined surface at
// y = -feed; workpiece occupies [0, length] x [-height, 0]; the tool moves along -x.
#include <Eigen/Core>

#include "core/sph/cutting/tool_profile.hpp"
#include "core/sph/particles.hpp"

namespace sphcut::sph {

/// What sizes the scene. Zero means "choose automatically" where noted.
struct SceneOptions {
  double feed_m = 0;               ///< uncut chip thickness h, > 0
  double particles_per_feed = 6;   ///< dx = feed / particles_per_feed, [2, 40]
  double cut_length_m = 0;         ///< tool travel in the material; 0 = auto (10 feeds, >= 40 dx)
  double depth_below_cut_m = 0;    ///< material under the machined surface; 0 = auto (max(2 feed, 3 r, 10 dx))
  double margin_m = 0;             ///< material left ahead of the tool at the end; 0 = auto (max(3 feed, 15 dx))
  int fixed_layers = 3;            ///< rows (base) and columns (far end) of kFixed particles, >= kernel support
  int tool_layers = 3;             ///< layers of kTool particles (contact model "particles"), [1, 40]
};

/// The planned scene (all metres; positions in the world frame).
struct SceneLayout {
  double dx_m, feed_m, cut_length_m, workpiece_length_m, workpiece_height_m;
  double margin_m;
  Eigen::Vector2d tool_start_m;   ///< world position of the tool-frame origin at t = 0
  double tool_travel_m;           ///< distance the tool moves in the run (gap + cut length)
  double tool_fill_radius_m;      ///< kTool particles are placed within this distance of the edge
  int fixed_layers, tool_layers;
};

/// Plans the scene; throws InvalidArgument ("feed_um", "particles_per_feed", "cut_length_mm").
SceneLayout plan_scene(const SceneOptions& options, const ToolProfile& tool);

/// Workpiece particles on a square lattice (kFixed at base and far end) plus, when
/// `with_tool_particles`, `tool_layers` layers of kTool particles following the tool surface.
/// Each particle gets mass rho0 dx^2 per unit width, temperature `t0_k`, zero velocity/stress.
ParticleSet build_scene_particles(const SceneLayout& layout, const ToolProfile& tool, double rho0_kg_per_m3,
                                  double t0_k, bool with_tool_particles);

/// Tool-frame origin in the world frame at time t for tool speed v (moving along -x).
inline Eigen::Vector2d tool_position_m(const SceneLayout& layout, double speed_m_per_s, double t_s) {
  return layout.tool_start_m - Eigen::Vector2d(speed_m_per_s * t_s, 0.0);
}

}  // namespace sphcut::sph
