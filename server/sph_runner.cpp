// The real orthogonal runner: proto spec -> core OrthogonalSpec -> sph::run_orthogonal.
#include <algorithm>
#include <cstdint>

#include "core/common/error.hpp"
#include "server/orthogonal_runner.hpp"

#include "core/sph/cutting/orthogonal_run.hpp"
#include "server/cutting_convert.hpp"

namespace sphcut::server {
namespace {

class SphRunner final : public OrthogonalRunner {
 public:
  std::string name() const override { return "sph"; }

  void validate(const v1::OrthogonalSpec& spec) const override {
    validate_spec(spec);
  }

  std::string canonical_json(const v1::OrthogonalSpec& spec) const override {
    return sph::canonical_json(to_core_spec(spec));  // resolved material, all solver options, version
  }

  v1::OrthogonalResult run(const v1::OrthogonalSpec& spec, const RunContext& ctx) const override {
    sph::OrthogonalSpec core = to_core_spec(spec);
    // The request may ask for fewer threads than the server's per-job budget, never more.
    if (ctx.threads > 0) core.threads = core.threads > 0 ? std::min(core.threads, ctx.threads) : ctx.threads;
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
    out.set_chip_thickness_drift(r.chip_thickness_drift);
    out.set_recent_chip_thickness_um(r.recent_chip_thickness_um);
    out.set_recent_chip_thickness_drift(r.recent_chip_thickness_drift);
    out.set_chip_type(r.chip_type);
    out.set_segment_pitch_um(r.segment_pitch_um);
    out.set_steady_window_start_us(r.steady_window_start_us);
    out.set_steady_window_end_us(r.steady_window_end_us);
    out.set_energy_imbalance(r.energy_imbalance);
    out.set_particles(r.particles);
    out.set_steps(r.steps);
    out.set_wall_s(r.wall_s);
    out.set_result_file(ctx.out_h5_path);
    out.set_settings_json(r.settings_json);
    out.set_steady_found(r.steady_found);
    out.set_segmentation_degree(r.segmentation_degree);
    out.set_thickness_segmented(r.thickness_segmented);
    out.set_bands_periodic(r.bands_periodic);
    out.set_penetration_stops(r.penetration_stops);
    out.set_shear_band_strain_contrast(r.shear_band_strain_contrast);
    out.set_max_temperature_k(r.max_temperature_k);
    out.set_tool_max_temperature_k(r.tool_max_temperature_k);
    out.set_tool_heat_fraction(r.tool_heat_fraction);
    out.set_molten_fraction(r.molten_fraction);
    for (const auto& f : r.tool_faces) {
      auto* face = out.add_tool_faces();
      face->set_face(f.face);
      face->set_fc_n_per_mm(f.fc_n_per_mm);
      face->set_ft_n_per_mm(f.ft_n_per_mm);
    }
    auto* layer = out.mutable_rake_layer();
    layer->set_band_from_um(r.rake_layer.band_from_um);
    layer->set_band_to_um(r.rake_layer.band_to_um);
    layer->set_bin_width_um(r.rake_layer.bin_width_um);
    layer->set_states(static_cast<std::int64_t>(r.rake_layer.states));
    for (std::size_t k = 0; k < r.rake_layer.distance_um.size(); ++k) {
      auto* bin = layer->add_bins();
      bin->set_distance_um(r.rake_layer.distance_um[k]);
      bin->set_particles(r.rake_layer.particles[k]);
      bin->set_eps_p(r.rake_layer.eps_p[k]);
      bin->set_temperature_k(r.rake_layer.temperature_k[k]);
      bin->set_shear_stress_mpa(r.rake_layer.shear_stress_mpa[k]);
      bin->set_slip_speed_m_per_s(r.rake_layer.slip_speed_m_per_s[k]);
    }
    layer->set_along_bin_um(r.rake_layer.along_bin_um);
    layer->set_contact_height_um(r.rake_layer.contact_height_um);
    for (std::size_t k = 0; k < r.rake_layer.along_height_um.size(); ++k) {
      auto* bin = layer->add_along();
      bin->set_height_um(r.rake_layer.along_height_um[k]);
      bin->set_particles(r.rake_layer.along_particles[k]);
      bin->set_pressure_mpa(r.rake_layer.along_pressure_mpa[k]);
      bin->set_shear_stress_mpa(r.rake_layer.along_shear_stress_mpa[k]);
      bin->set_temperature_k(r.rake_layer.along_temperature_k[k]);
      bin->set_eps_p(r.rake_layer.along_eps_p[k]);
    }
    if (sph::wall_friction_in_effect(core)) {
      auto* wall = out.mutable_wall_friction();
      wall->set_bounded_particles(static_cast<std::int64_t>(r.wall_bounded_particles));
      wall->set_slipping_per_step(r.wall_slipping_per_step);
      wall->set_released_per_step(r.wall_released_per_step);
    }
    return out;
  }
};

}  // namespace

std::unique_ptr<OrthogonalRunner> make_sph_runner() { return std::make_unique<SphRunner>(); }

}  // namespace sphcut::server
