#include "core/sph/cutting/tool_face_forces.hpp"

namespace sphcut::sph {

ToolFaceForce face_force(const std::vector<ToolFaceForce>& faces, ToolFace face) {
  for (const auto& f : faces)
    if (f.face == tool_face_name(face)) return f;
  return {tool_face_name(face), 0, 0};
}

ToolFaceForces::ToolFaceForces(Solver& solver, const ToolProfile& tool, const Eigen::Vector2d& tool_origin_m,
                               const PenaltyContact* contact)
    : contact_(contact), has_land_(tool.geometry().wear_land_m > 0) {
  for (auto& i : impulse_) i.setZero();  // Eigen's default constructor (and so impulse_{}) leaves them undefined
  const ParticleSet& ps = solver.particles();
  std::int32_t max_id = -1;
  for (std::size_t i = 0; i < ps.size(); ++i)
    if (ps.kind[i] == static_cast<std::uint8_t>(ParticleKind::kTool)) max_id = std::max(max_id, ps.id[i]);
  if (max_id < 0) return;  // no tool particles: only the contact's force is split
  std::vector<std::uint8_t> group(std::size_t(max_id) + 1, 0);
  for (std::size_t i = 0; i < ps.size(); ++i)
    if (ps.kind[i] == static_cast<std::uint8_t>(ParticleKind::kTool)) {
      const Eigen::Vector2d q(ps.x_m[i] - tool_origin_m.x(), ps.y_m[i] - tool_origin_m.y());
      group[std::size_t(ps.id[i])] = static_cast<std::uint8_t>(tool.face_of(q));
    }
  solver.set_tool_force_groups(std::move(group), kToolFaces);
}

void ToolFaceForces::add_step(const Solver& solver, double dt_s) {
  const auto& groups = solver.tool_force_by_group_n_per_m();
  for (std::size_t g = 0; g < groups.size(); ++g) impulse_[g] += groups[g] * dt_s;
  if (contact_)
    for (std::size_t g = 0; g < impulse_.size(); ++g) impulse_[g] += contact_->face_forces_n_per_m()[g] * dt_s;
}

void ToolFaceForces::add_impulse(const std::array<Eigen::Vector2d, kToolFaces>& impulse_by_face) {
  for (std::size_t g = 0; g < impulse_.size(); ++g) impulse_[g] += impulse_by_face[g];
}

void ToolFaceForces::close_bin(double bin_s) {
  for (std::size_t g = 0; g < impulse_.size(); ++g) {
    fc_[g].push_back(impulse_[g].x() / bin_s * 1e-3);  // N/m -> N/mm
    ft_[g].push_back(impulse_[g].y() / bin_s * 1e-3);
    impulse_[g].setZero();
  }
}

std::vector<ToolFace> ToolFaceForces::faces() const {
  std::vector<ToolFace> out{ToolFace::kRakeFace, ToolFace::kCuttingEdge};
  if (has_land_) out.push_back(ToolFace::kWearLand);
  out.push_back(ToolFace::kClearanceFace);
  // The far faces only when something reached them (never in a sized scene).
  for (double f : fc_[index(ToolFace::kBack)])
    if (f != 0) {
      out.push_back(ToolFace::kBack);
      break;
    }
  return out;
}

std::string ToolFaceForces::fc_column(ToolFace f) { return std::string("fc_") + tool_face_name(f) + "_n_per_mm"; }
std::string ToolFaceForces::ft_column(ToolFace f) { return std::string("ft_") + tool_face_name(f) + "_n_per_mm"; }

void ToolFaceForces::restore(ToolFace f, std::vector<double> fc_n_per_mm, std::vector<double> ft_n_per_mm) {
  fc_[index(f)] = std::move(fc_n_per_mm);
  ft_[index(f)] = std::move(ft_n_per_mm);
}

std::vector<ToolFaceForce> ToolFaceForces::window_means(const SteadyWindow& window, std::size_t bins) const {
  std::vector<ToolFaceForce> out;
  for (ToolFace f : faces()) {
    if (fc_[index(f)].size() != bins || ft_[index(f)].size() != bins) return {};
    out.push_back({tool_face_name(f), window_stats(fc_[index(f)], window).mean, window_stats(ft_[index(f)], window).mean});
  }
  return out;
}

}  // namespace sphcut::sph
