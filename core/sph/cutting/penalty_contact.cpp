#include "core/sph/cutting/penalty_contact.hpp"

#include <cmath>

#include "core/common/error.hpp"

namespace sphcut::sph {

PenaltyContact::PenaltyContact(ToolProfile tool, SceneLayout layout, double speed, double youngs_pa,
                               PenaltyOptions o)
    : tool_(std::move(tool)), layout_(layout), speed_(speed), options_(o) {
  for (auto& f : face_force_) f.setZero();  // read before the first call by a face split
  require_in_left_open_range("penalty.stiffness_factor", o.stiffness_factor, 0, 100);
  require_in_range("penalty.damping_ratio", o.damping_ratio, 0, 1);
  require_in_range("friction", o.friction, 0, 2);
  require_in_range("penalty.standoff_fraction", o.standoff_fraction, -1, 2);
  require_positive("youngs_gpa", youngs_pa);
  stiffness_ = o.stiffness_factor * youngs_pa;
  standoff_m_ = o.standoff_fraction * layout.dx_m;
}

Eigen::Vector2d PenaltyContact::particle_force(const Eigen::Vector2d& p, const Eigen::Vector2d& v_rel,
                                               double mass) const {
  return contact_force(tool_.query(p), v_rel, mass);
}

Eigen::Vector2d PenaltyContact::contact_force(const ToolDistance& q, const Eigen::Vector2d& v_rel,
                                              double mass) const {
  const double gap = standoff_m_ - q.distance_m;
  if (gap <= 0) return Eigen::Vector2d::Zero();
  const double vn = v_rel.dot(q.normal);
  const double damping = 2 * options_.damping_ratio * std::sqrt(stiffness_ * mass);
  const double fn = std::max(0.0, stiffness_ * gap - damping * vn);  // never pulls
  Eigen::Vector2d f = fn * q.normal;
  if (options_.friction > 0 && fn > 0) {
    const Eigen::Vector2d vt = v_rel - vn * q.normal;
    const double reg = options_.stick_fraction * std::max(speed_, 1e-6);
    f -= options_.friction * fn * vt / std::sqrt(vt.squaredNorm() + reg * reg);
  }
  return f;
}

Eigen::Vector2d PenaltyContact::operator()(const ParticleSet& ps, std::vector<double>& ax, std::vector<double>& ay,
                                           double t_s) const {
  const Eigen::Vector2d origin = tool_position_m(layout_, speed_, t_s);
  const Eigen::Vector2d v_tool(-speed_, 0);
  double fx = 0, fy = 0;
  for (auto& f : face_force_) f.setZero();
  const long n = long(ps.size());
  // Serial: cheap next to the SPH pass, and a parallel region here would not follow the
  // solver's thread setting.
  for (long i = 0; i < n; ++i) {
    if (ps.kind[i] != static_cast<std::uint8_t>(ParticleKind::kWorkpiece)) continue;
    const Eigen::Vector2d p(ps.x_m[i] - origin.x(), ps.y_m[i] - origin.y());
    // Quick cull: the tool lies above its lowest point (y = 0) and behind its rake plane.
    if (p.y() < -standoff_m_ || tool_.rake_plane_distance_m(p) > standoff_m_) continue;
    const Eigen::Vector2d v(ps.vx_m_per_s[i] - v_tool.x(), ps.vy_m_per_s[i] - v_tool.y());
    const ToolDistance q = tool_.query(p);
    const Eigen::Vector2d f = contact_force(q, v, ps.mass_kg_per_m[i]);
    if (f.x() == 0 && f.y() == 0) continue;
    ax[i] += f.x() / ps.mass_kg_per_m[i];
    ay[i] += f.y() / ps.mass_kg_per_m[i];
    fx -= f.x();
    fy -= f.y();
    face_force_[static_cast<std::size_t>(tool_.face_of_normal(q.normal))] -= f;
  }
  return {fx, fy};
}

}  // namespace sphcut::sph
