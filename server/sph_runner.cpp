// The real orthogonal runner: proto spec -> core OrthogonalSpec -> sph::run_orthogonal.
#include "core/common/error.hpp"
#include "server/orthogonal_runner.hpp"

#include "core/sph/cutting/orthogonal_run.hpp"
#include "server/material_convert.hpp"

namespace sphcut::server {
namespace {

double or_default(double v, double fallback) { return v != 0.0 ? v : fallback; }

sph::OrthogonalSpec to_core(const v1::OrthogonalSpec& p) {
  sph::OrthogonalSpec s{};
  s.material_name = p.material_name();
  if (p.material_name().empty()) s.custom_material = to_core_material(p.custom_material());
  s.feed_um = p.feed_um();
  s.rake_deg = p.edge().rake_deg();
  s.clearance_deg = or_default(p.edge().clearance_deg(), 7.0);
  s.edge_radius_um = p.edge().edge_radius_um();
  s.wear_land_um = p.edge().wear_land_um();
  s.wear_angle_deg = p.edge().wear_angle_deg();
  s.speed_m_per_s = p.speed_m_per_s();
  s.velocity_scale = or_default(p.solver().velocity_scale(), 1.0);
  s.mass_scale = or_default(p.solver().mass_scale(), 1.0);
  s.particles_per_feed = or_default(p.solver().particles_per_feed(), 6.0);
  s.cut_length_mm = p.solver().cut_length_mm();
  s.contact = p.solver().contact().empty() ? "particles" : p.solver().contact();
  s.friction = p.solver().friction();
  const std::string& kernel = p.solver().kernel();
  if (kernel == "cubic") s.solver.kernel = sph::KernelKind::kCubicSpline;
  else if (kernel == "wendland") s.solver.kernel = sph::KernelKind::kWendlandC2;
  else if (!kernel.empty()) throw InvalidArgument("solver.kernel", "must be 'cubic' or 'wendland'");
  return s;
}

class SphRunner final : public OrthogonalRunner {
 public:
  std::string name() const override { return "sph"; }

  void validate(const v1::OrthogonalSpec& spec) const override {
    sph::validate(to_core(spec));
  }

  std::string canonical_json(const v1::OrthogonalSpec& spec) const override {
    return sph::canonical_json(to_core(spec));  // resolved material, all solver options, version
  }

  v1::OrthogonalResult run(const v1::OrthogonalSpec& spec, const RunContext& ctx) const override {
    sph::OrthogonalSpec core = to_core(spec);
    core.threads = ctx.threads;
    sph::RunControl control;
    control.on_progress = ctx.on_progress;
    control.cancel = ctx.cancel;
    control.out_h5_path = ctx.out_h5_path;
    const sph::OrthogonalResult r = sph::run_orthogonal(core, control);
    v1::OrthogonalResult out;
    out.set_feed_um(spec.feed_um());
    out.set_fc_n_per_mm(r.fc_n_per_mm);
    out.set_fc_stderr_n_per_mm(r.fc_stderr_n_per_mm);
    out.set_ft_n_per_mm(r.ft_n_per_mm);
    out.set_ft_stderr_n_per_mm(r.ft_stderr_n_per_mm);
    out.set_chip_thickness_um(r.chip_thickness_um);
    out.set_chip_ratio(r.chip_ratio);
    out.set_chip_type(r.chip_type);
    out.set_segment_pitch_um(r.segment_pitch_um);
    out.set_steady_window_start_us(r.steady_window_start_us);
    out.set_steady_window_end_us(r.steady_window_end_us);
    out.set_energy_imbalance(r.energy_imbalance);
    out.set_particles(r.particles);
    out.set_steps(r.steps);
    out.set_wall_s(r.wall_s);
    out.set_result_file(ctx.out_h5_path);
    return out;
  }
};

}  // namespace

std::unique_ptr<OrthogonalRunner> make_sph_runner() { return std::make_unique<SphRunner>(); }

}  // namespace sphcut::server
