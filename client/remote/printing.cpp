#include "client/remote/printing.hpp"

#include <google/protobuf/util/json_util.h>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <stdexcept>

#include "core/io/progress.hpp"
#include "core/sph/cutting/chip_measurement.hpp"
#include "core/sph/cutting/steady_state.hpp"

namespace sphcut::cli {

std::string to_json_text(const google::protobuf::Message& m) {
  google::protobuf::util::JsonPrintOptions opts;
  opts.add_whitespace = true;
  opts.preserve_proto_field_names = true;
  std::string text;
  (void)google::protobuf::util::MessageToJsonString(m, &text, opts);
  return text;
}

namespace {
std::string what_of(const v1::Job& job) {
  if (job.has_orthogonal())
    return "orthogonal " + job.orthogonal().material_name() + " feed " + std::to_string(std::lround(job.orthogonal().feed_um())) + " um";
  if (job.has_characterize()) return "characterize " + job.characterize().material_name();
  return "";
}
}  // namespace

void print_job_line(const v1::Job& job) {
  std::printf("%-10s %-20s %5.1f%%  %s\n", job.name().c_str(), v1::JobState_Name(job.state()).c_str(),
              100.0 * job.progress(), what_of(job).c_str());
}

void print_job(const v1::Job& job, bool json) {
  if (json) {
    std::cout << to_json_text(job);
    return;
  }
  print_job_line(job);
  if (!job.progress_note().empty()) std::printf("  note     %s\n", job.progress_note().c_str());
  if (job.has_error()) std::printf("  error    %s\n", job.error().message().c_str());
  if (job.cache_hit()) std::printf("  served from the coefficient cache (no SPH run)\n");
  if (job.has_orthogonal_result()) {
    const auto& r = job.orthogonal_result();
    std::printf("  Fc %.2f +- %.2f N/mm, Ft %.2f +- %.2f N/mm, chip %.1f um (%s), %lld particles, %.1f s\n",
                r.fc_n_per_mm(), r.fc_stderr_n_per_mm(), r.ft_n_per_mm(), r.ft_stderr_n_per_mm(),
                r.chip_thickness_um(), r.chip_type().c_str(), static_cast<long long>(r.particles()), r.wall_s());
    std::printf("  chip evidence: thickness degree %.2f%s%s, shear-band strain contrast %.2f; forces %s\n",
                r.segmentation_degree(), r.thickness_segmented() ? " (periodic)" : "",
                r.bands_periodic() ? ", bands periodic" : "", r.shear_band_strain_contrast(),
                r.steady_found() ? "steady" : "NOT steady (last 20 % of the run)");
    std::printf(
        "  temperature max %.0f K, %.2f %% of the workpiece at or above melting; tool max %.0f K (%.1f %% of "
        "the tool's work as heat)\n",
        r.max_temperature_k(), 100 * r.molten_fraction(), r.tool_max_temperature_k(),
        100 * r.tool_heat_fraction());
    if (r.penetration_stops() > 0)
      std::printf("  penetration floor: %lld particle-steps put back\n", static_cast<long long>(r.penetration_stops()));
    if (r.tool_faces_size() > 0) {
      std::printf("  by tool face (Fc / Ft N/mm):");
      for (const auto& f : r.tool_faces()) std::printf("  %s %.1f / %.1f", f.face().c_str(), f.fc_n_per_mm(), f.ft_n_per_mm());
      std::printf("\n");
    }
    if (r.has_wall_friction())
      std::printf("  wall friction: %lld bounded tool particles, %.1f slipping and %.1f let go per step\n",
                  static_cast<long long>(r.wall_friction().bounded_particles()), r.wall_friction().slipping_per_step(),
                  r.wall_friction().released_per_step());
  }
  if (job.has_coefficient_set()) print_coefficient_set(job.coefficient_set(), false);
}

void print_coefficient_set(const v1::CoefficientSet& s, bool json) {
  if (json) {
    std::cout << to_json_text(s);
    return;
  }
  std::printf("%s  %s, rake %.3g deg, edge radius %.3g um, %.3g m/s (runner %s, %s)\n", s.name().c_str(),
              s.material_name().c_str(), s.edge().rake_deg(), s.edge().edge_radius_um(), s.speed_m_per_s(),
              s.runner().c_str(), s.solver_version().c_str());
  std::printf("  Kte %9.2f N/mm    Kre %9.2f N/mm     Kae %7.2f N/mm\n", s.kte_n_per_mm(), s.kre_n_per_mm(), s.kae_n_per_mm());
  std::printf("  Ktc %9.1f N/mm2   Kfc %9.1f N/mm2    (R2 %.4f / %.4f)\n", s.ktc_n_per_mm2(), s.kfc_n_per_mm2(),
              s.r2_cutting(), s.r2_thrust());
  std::printf("  phi_c %.2f deg   tau_s %.1f MPa   beta_a %.2f deg\n", s.shear_angle_deg(), s.shear_stress_mpa(),
              s.friction_angle_deg());
  const auto& e = s.ensemble_error();
  if (e.realisations() >= 2) {
    auto pct = [](double se, double v) { return 100 * se / std::fabs(v); };
    std::printf("  fit on the mean forces of %d realisations per feed; standard error over the per-realisation "
                "fits:\n    phi_c %.2f deg (%.1f %%)  tau_s %.1f MPa (%.1f %%)  beta_a %.2f deg (%.1f %%)  Ktc %.1f "
                "(%.1f %%)  Kfc %.1f N/mm2 (%.1f %%)\n",
                e.realisations(), e.shear_angle_deg(), pct(e.shear_angle_deg(), s.shear_angle_deg()),
                e.shear_stress_mpa(), pct(e.shear_stress_mpa(), s.shear_stress_mpa()), e.friction_angle_deg(),
                pct(e.friction_angle_deg(), s.friction_angle_deg()), e.ktc_n_per_mm2(),
                pct(e.ktc_n_per_mm2(), s.ktc_n_per_mm2()), e.kfc_n_per_mm2(), pct(e.kfc_n_per_mm2(), s.kfc_n_per_mm2()));
  }
  if (!s.fit_note().empty()) std::printf("  note: %s\n", s.fit_note().c_str());
  bool drifting = false;
  for (const auto& r : s.samples()) {
    std::printf("    feed %7.1f um: Fc %8.2f N/mm  Ft %8.2f N/mm  hc %7.1f um", r.feed_um(), r.fc_n_per_mm(),
                r.ft_n_per_mm(), r.chip_thickness_um());
    // Sets cached before session 26 carry no drift (0): nothing to say about them.
    if (r.chip_thickness_drift() != 0) std::printf(" (drift %+.0f %%)", 100 * r.chip_thickness_drift());
    // Sets cached before session 27 carry no recent chip (0).
    if (r.recent_chip_thickness_um() > 0)
      std::printf(", last %.0f feeds' chip %.1f um (drift %+.0f %%)", sph::kRecentChipFeeds,
                  r.recent_chip_thickness_um(), 100 * r.recent_chip_thickness_drift());
    std::printf("\n");
    drifting = drifting || std::fabs(r.chip_thickness_drift()) > sph::kChipDriftWarning;
  }
  if (drifting)
    std::printf(
        "  note: a chip still thickening across its steady window (drift over 5 %%) makes phi_c depend on "
        "the cut length (README, Known limitations)\n");
}

void print_remote_prediction(const v1::PredictForcesResponse& p, bool json) {
  if (json) {
    std::cout << to_json_text(p);
    return;
  }
  if (p.has_characterize_job()) {
    std::printf("no coefficients cached yet; started %s (watch it with: sphcut jobs watch %s)\n",
                p.characterize_job().name().c_str(), p.characterize_job().name().c_str());
    return;
  }
  std::printf("coefficients %s, %d angles, model time %.2f ms (forces on the tool)\n", p.coefficient_set().c_str(),
              p.angle_deg_size(), p.elapsed_ms());
  std::printf("  %-8s %10s %10s %10s\n", "series", "min", "max", "mean");
  auto row = [](const char* n, const v1::SeriesSummary& s) {
    std::printf("  %-8s %10.2f %10.2f %10.2f\n", n, s.min(), s.max(), s.mean());
  };
  row("Fx N", p.fx());
  row("Fy N", p.fy());
  row("Fz N", p.fz());
  row("T N m", p.torque());
  row("P W", p.power());
}

v1::Job watch_job(Session& session, const std::string& name) {
  grpc::ClientContext ctx;
  v1::WatchJobRequest req;
  req.set_name(name);
  auto stream = session.jobs().WatchJob(&ctx, req);
  v1::Job job;
  // A name the service refuses, or no such job, ends the stream before its first job: the error
  // alone, with no bar drawn for a job that is not there.
  if (!stream->Read(&job)) {
    check(stream->Finish());
    throw std::runtime_error("the service sent no state of " + name);
  }
  io::ProgressBar bar(name);
  do bar.update(job.progress(), job.progress_note());
  while (stream->Read(&job));
  if (job.state() == v1::JOB_STATE_SUCCEEDED)
    bar.finish();
  else
    bar.abandon(job.state() == v1::JOB_STATE_CANCELLED ? "cancelled" : "failed");
  check(stream->Finish());
  if (job.state() == v1::JOB_STATE_FAILED || job.state() == v1::JOB_STATE_CANCELLED)
    check(grpc::Status(static_cast<grpc::StatusCode>(job.error().code()), job.error().message()));
  return job;
}

}  // namespace sphcut::cli
