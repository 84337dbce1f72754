#include "core/sph/cutting/penetration_stop.hpp"

#include <cmath>

#include "core/common/error.hpp"

namespace sphcut::sph {

PenetrationStop::PenetrationStop(ToolProfile tool, double depth_m, Eigen::Vector2d tool_velocity_m_per_s)
    : tool_(std::move(tool)), depth_m_(depth_m), v_tool_(tool_velocity_m_per_s) {
  if (!(depth_m > 0) || !std::isfinite(depth_m)) throw InvalidArgument("penetration_stop_depth_m", "must be > 0");
}

Eigen::Vector2d PenetrationStop::velocity_change(const ToolDistance& q, const Eigen::Vector2d& v) const {
  if (!(q.distance_m < -depth_m_)) return {0, 0};
  const double u = (v - v_tool_).dot(q.normal);  // < 0: moving further into the tool
  if (!(u < 0)) return {0, 0};
  return -u * q.normal;
}

PenetrationStopStep PenetrationStop::apply(ParticleSet& ps, const Eigen::Vector2d& origin) const {
  PenetrationStopStep out;
  for (auto& f : out.impulse_by_face) f.setZero();  // Eigen's default constructor leaves them undefined
  const std::size_t n = ps.size();
  // Serial: a cheap cull leaves a handful of particles; the SPH pass dominates the step.
  for (std::size_t i = 0; i < n; ++i) {
    if (ps.kind[i] != static_cast<std::uint8_t>(ParticleKind::kWorkpiece)) continue;
    const Eigen::Vector2d p(ps.x_m[i] - origin.x(), ps.y_m[i] - origin.y());
    // Inside the tool means above its lowest point (y = 0) and behind its rake plane.
    if (p.y() < depth_m_ || tool_.rake_plane_distance_m(p) > -depth_m_) continue;
    const ToolDistance q = tool_.query(p);
    if (!(q.distance_m < -depth_m_)) continue;
    // Back onto the floor along the normal: a force that keeps pulling the particle in (the tool
    // particles carry the material's tension) moves it by a dt^2 per step before its velocity is
    // stopped, and that creep would go on. The move changes no stored energy (density and stress
    // evolve from the velocity field); the work against that force is the velocity stop's.
    const Eigen::Vector2d back = (-q.distance_m - depth_m_) * q.normal;
    ps.x_m[i] += back.x();
    ps.y_m[i] += back.y();
    ++out.moved;
    const Eigen::Vector2d v(ps.vx_m_per_s[i], ps.vy_m_per_s[i]);
    const Eigen::Vector2d dv = velocity_change(q, v);
    if (dv.x() == 0 && dv.y() == 0) continue;
    const double m = ps.mass_kg_per_m[i];
    ps.vx_m_per_s[i] += dv.x();
    ps.vy_m_per_s[i] += dv.y();
    ++out.stopped;
    out.impulse_on_tool_n_s_per_m -= m * dv;
    out.impulse_by_face[static_cast<std::size_t>(tool_.face_of_normal(q.normal))] -= m * dv;
    out.tool_work_j_per_m += m * dv.dot(v_tool_);
    out.dissipated_j_per_m += 0.5 * m * dv.squaredNorm();
  }
  return out;
}

PenetrationStopStep PenetrationStop::apply(Solver& solver, const Eigen::Vector2d& origin) const {
  const PenetrationStopStep out = apply(solver.particles(), origin);
  if (out.stopped) solver.book_contact_impulse(out.tool_work_j_per_m, out.dissipated_j_per_m);
  return out;
}

}  // namespace sphcut::sph
