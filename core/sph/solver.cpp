#include "core/sph/solver.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "core/common/error.hpp"
#include "core/sph/solver_state.hpp"

namespace sphcut::sph {

using detail::kRigid;

namespace {
void check_particles(const ParticleSet& p) {
  const std::size_t n = p.size();
  auto same = [&](std::size_t m, const char* field) {
    if (m != n) throw InvalidArgument(std::string("particles.") + field, "must have as many entries as x_m (" +
                                                                           std::to_string(n) + ")");
  };
  same(p.y_m.size(), "y_m");
  same(p.vx_m_per_s.size(), "vx_m_per_s");
  same(p.vy_m_per_s.size(), "vy_m_per_s");
  same(p.mass_kg_per_m.size(), "mass_kg_per_m");
  same(p.rho_kg_per_m3.size(), "rho_kg_per_m3");
  same(p.kind.size(), "kind");
  same(p.id.size(), "id");
  for (std::size_t i = 0; i < n; ++i) {
    if (!(p.mass_kg_per_m[i] > 0)) throw InvalidArgument("particles.mass_kg_per_m", "every mass must be > 0");
    if (!(p.rho_kg_per_m3[i] > 0)) throw InvalidArgument("particles.rho_kg_per_m3", "every density must be > 0");
    if (p.kind[i] > kRigid) throw InvalidArgument("particles.kind", "must be 0 (workpiece), 1 (fixed) or 2 (tool)");
    if (!std::isfinite(p.x_m[i]) || !std::isfinite(p.y_m[i]))
      throw InvalidArgument("particles.x_m", "positions must be finite");
  }
}
}  // namespace

Solver::Solver(ParticleSet particles, Material material, SolverOptions options, double dx_m)
    : state_(std::make_unique<SolverState>()) {
  validate(material);
  validate(options);
  require_positive("dx_m", dx_m);
  check_particles(particles);
  SolverState& s = *state_;
  const std::size_t n = particles.size();
  // Optional fields default to zero / room temperature.
  for (auto* v : {&particles.p_pa, &particles.sxx_pa, &particles.sxy_pa, &particles.syy_pa, &particles.szz_pa,
                  &particles.eps_p, &particles.eps_p_rate_per_s})
    v->resize(n, 0.0);
  particles.temperature_k.resize(n, 0.0);
  for (double& t : particles.temperature_k)
    if (t <= 0) t = material.jc.tr_k;
  s.p = std::move(particles);
  s.mat = std::move(material);
  s.opt = options;
  s.eos = EquationOfState::from(s.mat, s.opt.tension_cutoff_pa);
  s.dx = dx_m;
  s.h = options.h_over_dx * dx_m;
  s.c0 = s.mat.sound_speed_m_per_s();
  s.g_pa = s.mat.shear_modulus_pa();
  s.max_threads = options.threads > 0 ? options.threads : omp_get_max_threads();
  for (auto* v : {&s.ax_p, &s.ay_p, &s.drho_p, &s.dsxx_p, &s.dsyy_p, &s.dsxy_p, &s.dszz_p, &s.dt_p})
    v->assign(n, 0.0);
  for (std::size_t a = 0; a < n; ++a)
    s.p.p_pa[a] = s.eos.pressure_pa(s.p.rho_kg_per_m3[a], s.p.temperature_k[a]);
}

Solver::~Solver() = default;
Solver::Solver(Solver&&) noexcept = default;
Solver& Solver::operator=(Solver&&) noexcept = default;

double Solver::step() { return state_->step(); }
double Solver::time_s() const { return state_->time; }
long Solver::steps() const { return state_->steps; }
long Solver::cell_sorts() const { return state_->grid_builds; }
double Solver::dx_m() const { return state_->dx; }
double Solver::h_m() const { return state_->h; }
double Solver::last_dt_s() const { return state_->last_dt; }
const Material& Solver::material() const { return state_->mat; }
const SolverOptions& Solver::options() const { return state_->opt; }
ParticleSet& Solver::particles() {
  state_->tool_index_stale = true;  // the caller may change kinds
  return state_->p;
}
const ParticleSet& Solver::particles() const { return state_->p; }
void Solver::set_tool_velocity(double vx, double vy) { state_->v_tool = Eigen::Vector2d(vx, vy); }
Eigen::Vector2d Solver::tool_velocity_m_per_s() const { return state_->v_tool; }
Eigen::Vector2d Solver::tool_force_n_per_m() const { return state_->f_tool; }
void Solver::set_external_force(ExternalForce f) { state_->external = std::move(f); }
void Solver::set_tool_force_groups(std::vector<std::uint8_t> group_of_id, int groups) {
  require_in_range("tool_force_groups", groups, 1, 16);
  for (const std::uint8_t g : group_of_id)
    if (g >= groups) throw InvalidArgument("tool_force_groups", "each label must be in [0, groups)");
  state_->tool_group_of_id = std::move(group_of_id);
  state_->f_tool_groups.assign(std::size_t(groups), Eigen::Vector2d::Zero());
}
const std::vector<Eigen::Vector2d>& Solver::tool_force_by_group_n_per_m() const { return state_->f_tool_groups; }
void Solver::set_tool_wall_friction(std::vector<Eigen::Vector2d> normal_of_id, double mu,
                                    std::vector<double> mu_of_id) {
  if (!std::isfinite(mu) || mu < 0) throw InvalidArgument("wall_friction", "the coefficient must be finite and >= 0");
  for (double m : mu_of_id)
    if (std::isnan(m) || m < 0)
      throw InvalidArgument("wall_friction",
                            "each particle's coefficient must be >= 0 (or +infinity: no limit)");
  for (const Eigen::Vector2d& nrm : normal_of_id)
    if (nrm.squaredNorm() != 0 && std::abs(nrm.norm() - 1) > 1e-9)
      throw InvalidArgument("wall_friction", "each normal must be zero or of unit length");
  if (!state_->opt.tool_stress_from_material)
    throw InvalidArgument("wall_friction", "needs tool_stress_from_material (the wall's stress is what it bounds)");
  if (state_->opt.second_order_gradient)
    throw InvalidArgument("wall_friction", "not with second_order_gradient (its forces are not pair terms)");
  state_->wall_friction = {std::move(normal_of_id), mu, std::move(mu_of_id)};
}
long Solver::wall_slip_particle_steps() const { return state_->wall_slip_particle_steps; }
long Solver::wall_release_particle_steps() const { return state_->wall_release_particle_steps; }
void Solver::set_freeze_rule(FreezeRule f) { state_->freeze = std::move(f); }
double Solver::frozen_particle_steps() const { return state_->frozen_particle_steps; }

void Solver::book_contact_impulse(double tool_work_j_per_m, double dissipated_j_per_m) {
  state_->w_ext += tool_work_j_per_m;
  state_->w_contact += dissipated_j_per_m;
}

EnergyLedger Solver::energy() const {
  const SolverState& s = *state_;
  // Kinetic and elastic energy are functions of the state: computed when asked, not every step.
  double ke = s.ke0, eel = s.eel0;
  if (s.ledger_started) s.stored_energies(ke, eel);
  EnergyLedger e;
  e.kinetic_j_per_m = ke;
  e.elastic_j_per_m = eel;
  e.plastic_j_per_m = s.w_p;
  e.return_mapping_j_per_m = s.w_return;
  e.estimate_j_per_m = s.w_estimate;
  e.void_opening_j_per_m = s.w_void;
  e.artificial_j_per_m = s.w_art;
  e.contact_j_per_m = s.w_contact;
  e.external_work_j_per_m = s.w_ext;
  e.initial_kinetic_j_per_m = s.ke0;
  e.initial_elastic_j_per_m = s.eel0;
  const double change = (ke - s.ke0) + (eel - s.eel0) + s.w_p + s.w_return - s.w_estimate + s.w_void + s.w_art +
                        s.w_contact;
  const double scale = std::max({std::abs(s.w_ext), s.ke0 + s.eel0, 1e-300});
  e.imbalance = std::abs(s.w_ext - change) / scale;
  return e;
}

void Solver::restore_time(double time_s, long steps) {
  SolverState& s = *state_;
  s.time = time_s;
  s.steps = steps;
  s.dt_prev = 0;  // the stored state is taken as an integer-step state: the leapfrog restarts
  for (auto* v : {&s.ax_p, &s.ay_p, &s.drho_p, &s.dsxx_p, &s.dsyy_p, &s.dsxy_p, &s.dszz_p, &s.dt_p})
    std::fill(v->begin(), v->end(), 0.0);
  s.ledger_started = false;
  s.w_ext = s.w_p = s.w_return = s.w_estimate = s.w_void = s.w_art = s.w_contact = 0;
}

}  // namespace sphcut::sph
