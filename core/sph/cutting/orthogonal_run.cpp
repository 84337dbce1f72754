#include "core/sph/cutting/orthogonal_run.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>

#include "core/common/error.hpp"
#include "core/io/output_path.hpp"
#include "core/io/plot.hpp"
#include "core/io/result_file.hpp"
#include "core/sph/cutting/chip_measurement.hpp"
#include "core/sph/cutting/particle_snapshot.hpp"
#include "core/sph/cutting/penalty_contact.hpp"
#include "core/sph/cutting/penetration_stop.hpp"
#include "core/sph/cutting/realisation.hpp"
#include "core/sph/cutting/steady_state.hpp"
#include "core/sph/cutting/stray_particles.hpp"
#include "core/sph/cutting/tool_face_forces.hpp"
#include "core/sph/cutting/workpiece_scene.hpp"
#include "core/sph/solver.hpp"

namespace sphcut::sph {
namespace {
constexpr int kForceSamples = 1000;  // force history resolution over the whole run
constexpr double kSteadyStopWindowFeeds = 4;  // shortest steady window a steady-stop accepts

// The chip picture: particles near the tool, coloured by the chosen field; tool particles grey.
void write_chip_png(const std::string& path, const ParticleSet& ps, const SceneLayout& s,
                    const ToolProfile& tool, const Eigen::Vector2d& origin, const std::string& field,
                    const JohnsonCook& jc) {
  std::vector<double> x, y, v;
  const double h = s.feed_m;
  // Retired strays are parked below the workpiece (stray_particles.cpp): not part of the picture.
  const double y_floor = std::max(-4 * h, -s.workpiece_height_m - s.dx_m);
  auto inside = [&](double px, double py) {
    return px > origin.x() - 10 * h && px < origin.x() + 5 * h && py > y_floor && py < 9 * h;
  };
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (!inside(ps.x_m[i], ps.y_m[i])) continue;
    x.push_back(ps.x_m[i]);
    y.push_back(ps.y_m[i]);
    if (ps.kind[i] == static_cast<std::uint8_t>(ParticleKind::kTool)) v.push_back(NAN);
    else if (field == "eps_p") v.push_back(ps.eps_p[i]);
    else if (field == "temperature") v.push_back(ps.temperature_k[i]);
    else v.push_back(von_mises_pa(ps.sxx_pa[i], ps.syy_pa[i], ps.szz_pa[i], ps.sxy_pa[i]) * 1e-6);
  }
  for (const auto& q : tool.sample_offset_curve(0, 0.5 * s.dx_m, 12 * h)) {  // tool outline
    const Eigen::Vector2d w = q + origin;
    if (!inside(w.x(), w.y())) continue;
    x.push_back(w.x()), y.push_back(w.y()), v.push_back(NAN);
  }
  io::ScatterPlotOptions o;
  o.title = "orthogonal cut, feed " + std::to_string(int(std::lround(h * 1e6))) + " um";
  o.colorbar_label = field == "eps_p"         ? "plastic strain (top: 98th percentile and above)"
                     : field == "temperature" ? "temperature (K), melting and above at the top"
                                              : "von Mises stress (MPa)";
  if (field == "temperature") {  // the JC range: a few particles past melting would flatten the rest
    o.value_min = jc.tr_k;
    o.value_max = jc.tm_k;
  }
  if (field == "eps_p") {  // a few torn particles at strains of 20-50 would flatten the bands
    std::vector<double> strains;
    for (double e : v)
      if (std::isfinite(e)) strains.push_back(e);
    if (!strains.empty()) {
      const auto top = strains.begin() + std::ptrdiff_t(0.98 * double(strains.size() - 1));
      std::nth_element(strains.begin(), top, strains.end());
      o.value_min = 0;
      o.value_max = std::max(*top, 1e-6);
    }
  }
  o.x_label = "x (mm)";
  o.y_label = "y (mm)";
  o.coordinate_scale = 1e3;
  o.point_radius_px = std::max(1.5, 900.0 / (15 * h / s.dx_m) / 2);
  io::write_scatter_png(path, x, y, v, o);
}

// Active zone: workpiece particles more than `active_zone_feeds` feeds ahead of, behind or below
// the tool tip are held; the chip (above the uncut surface) is always updated.
Solver::FreezeRule active_zone_rule(const OrthogonalSpec& spec, const SceneLayout& scene, double v_sim) {
  const double reach = spec.active_zone_feeds * scene.feed_m, chip_w = scene.feed_m + scene.dx_m;
  return [scene, v_sim, reach, chip_w](const ParticleSet& ps, double t, std::vector<std::uint8_t>& frozen) {
    const Eigen::Vector2d o = tool_position_m(scene, v_sim, t);
    for (std::size_t i = 0; i < ps.size(); ++i) {
      const double u = ps.x_m[i] - o.x(), w = ps.y_m[i] - o.y();  // tool frame: w = 0 machined surface
      if (w > chip_w) continue;
      frozen[i] = u < -reach || u > reach || w < -reach;
    }
  };
}

double edge_radius_over_dx(const OrthogonalSpec& spec, const SceneLayout& s) {
  return spec.edge_radius_um * 1e-6 / s.dx_m;
}

// The edge radius the material meets: a particle tool's edge is rounded to at least dx/2.
double effective_edge_radius_um(const OrthogonalSpec& spec, const SceneLayout& s) {
  return spec.contact == "particles" ? std::max(spec.edge_radius_um, 0.5 * s.dx_m * 1e6) : spec.edge_radius_um;
}

// What holds the material at the tool, as the run has it (the spec leaves the default bound implicit).
std::string tool_wall_name(const OrthogonalSpec& spec) {
  if (spec.contact != "particles") return "analytic surface (penalty contact)";
  const std::string unbounded = spec.solver.tool_shear_from_material ? "sticking" : "slipping";
  if (spec.wall_friction_faces == "release" && wall_friction_in_effect(spec))
    return "coulomb mu " + format_number(kStickWherePressedWallFriction) +
           " on all faces: sticking where pressed, let go where it would pull (no adhesion)";
  if (const auto mu = wall_friction_in_effect(spec))
    return "coulomb mu " + format_number(*mu) +
           (spec.wall_friction_faces == "all" ? " on all faces"
            : spec.wall_friction_faces == "no_adhesion"
                ? " on the flank, mu " + format_number(kStickWherePressedWallFriction) +
                      " elsewhere: sticking where pressed, let go where it would pull (no adhesion)"
                : " on the flank, " + unbounded + " elsewhere");
  if (!spec.solver.tool_stress_from_material) return "particles without borrowed stress";
  return unbounded;
}

std::string settings_json(const OrthogonalSpec& spec, const Material& mat, const SceneLayout& s,
                          double v_sim, const Solver& solver, double end_time_s) {
  nlohmann::json j;
  j["spec"] = nlohmann::json::parse(canonical_json(spec));
  j["derived"] = {
      {"dx_um", s.dx_m * 1e6},
      {"edge_radius_over_dx", edge_radius_over_dx(spec, s)},
      {"effective_edge_radius_um", effective_edge_radius_um(spec, s)},
      {"tool_wall", tool_wall_name(spec)},
      {"tool_layers", s.tool_layers},
      {"h_um", solver.h_m() * 1e6},
      {"simulated_speed_m_per_s", v_sim},
      {"velocity_scale", spec.velocity_scale},
      {"mass_scale", spec.mass_scale},
      {"simulated_density_kg_m3", mat.density_kg_m3},
      {"simulated_cp_j_per_kg_k", mat.cp_j_per_kg_k},
      {"sound_speed_m_per_s", mat.sound_speed_m_per_s()},
      {"cut_length_mm", s.cut_length_m * 1e3},
      {"workpiece_length_mm", s.workpiece_length_m * 1e3},
      {"workpiece_height_mm", s.workpiece_height_m * 1e3},
      {"end_time_us", end_time_s * 1e6},
      {"av_heating_fraction", solver.options().av_heating_fraction},
      {"threads", spec.threads},
      {"max_steps", spec.max_steps},
      {"minimum_steps", minimum_steps(spec)},
      {"force_convention", "force on the tool; tool moves along -x; Fc = +x, Ft = +y; per mm width"}};
  return j.dump();
}

// The settings of the run file a restart continues, or why the file is not one: a missing file is
// not found, as before any check; one that is not HDF5 or holds no run's settings is bad input,
// said without the HDF5 library's text (a user gave a path, not a call stack).
nlohmann::json restart_settings(const std::string& path) {
  const std::string no_settings = "not a run file of sphcut ('" + path + "' holds no run settings)";
  nlohmann::json settings;
  try {
    settings = nlohmann::json::parse(io::read_settings_json(path));
  } catch (const NotFound&) {
    if (!std::filesystem::exists(path)) throw;
    throw InvalidArgument("restart", no_settings);
  } catch (const nlohmann::json::exception&) {
    throw InvalidArgument("restart", no_settings);
  } catch (const std::exception&) {
    throw InvalidArgument("restart", "not a run file of sphcut ('" + path + "' cannot be read as HDF5)");
  }
  if (!settings.is_object() || !settings.contains("spec")) throw InvalidArgument("restart", no_settings);
  return settings;
}

void validate_outputs(const RunControl& control) {
  if (control.snapshots < 1 || control.snapshots > 1000)
    throw InvalidArgument("snapshots", "must be in [1, 1000], got " + std::to_string(control.snapshots));
  if (control.png_field != "von_mises" && control.png_field != "eps_p" && control.png_field != "temperature")
    throw InvalidArgument("png_field", "must be von_mises, eps_p or temperature, got '" + control.png_field + "'");
}
}  // namespace

void validate(const RunControl& control) {
  validate_outputs(control);
  if (!control.restart_h5_path.empty()) (void)restart_settings(control.restart_h5_path);
}

OrthogonalResult run_orthogonal(const OrthogonalSpec& spec, const RunControl& control) {
  validate(spec);
  validate_outputs(control);  // the restart file is checked where it is read, below
  io::require_writable_output("png", control.png_path);  // before the run, not after it
  const auto wall0 = std::chrono::steady_clock::now();
  const Material mat = simulated_material(spec);
  const ToolProfile tool = tool_profile(spec);
  const SceneLayout scene = plan_scene(scene_options(spec), tool);
  const bool tool_particles = spec.contact == "particles";
  const double v_sim = spec.speed_m_per_s * spec.velocity_scale;
  const double end_time_s = scene.tool_travel_m / v_sim;

  // Initial state: a fresh scene, or the last snapshot of an earlier run of the same spec.
  ParticleSet particles;
  double t_restart = 0;
  long steps_restart = 0;
  std::vector<double> t_us, fc, ft;
  std::vector<double> flow_ratio, band_um;  // chip flow per force bin (fresh runs only)
  io::TimeSeries restart_forces;  // the force history of the restart file (empty for a fresh run)
  if (!control.restart_h5_path.empty()) {
    const auto old = restart_settings(control.restart_h5_path);
    if (old.at("spec") != nlohmann::json::parse(canonical_json(spec)))
      throw FailedPrecondition("restart file " + control.restart_h5_path + " belongs to a different spec");
    const std::size_t n = io::snapshot_count(control.restart_h5_path);
    if (n == 0) throw FailedPrecondition("restart file " + control.restart_h5_path + " has no snapshot");
    particles = particles_from_snapshot(io::read_snapshot(control.restart_h5_path, n - 1));
    t_restart = io::read_snapshot(control.restart_h5_path, n - 1).time_s;
    steps_restart = old.value("steps_at_last_snapshot", 0L);
    try {
      restart_forces = io::read_time_series(control.restart_h5_path, "forces");
      const io::TimeSeries& series = restart_forces;
      for (std::size_t i = 0; i < series.columns.at("time_us").size(); ++i) {
        if (series.columns.at("time_us")[i] > t_restart * 1e6) break;
        t_us.push_back(series.columns.at("time_us")[i]);
        fc.push_back(series.columns.at("fc_n_per_mm")[i]);
        ft.push_back(series.columns.at("ft_n_per_mm")[i]);
      }
    } catch (const NotFound&) {
    }
  } else {
    particles = build_scene_particles(scene, tool, mat.density_kg_m3, mat.jc.tr_k, tool_particles);
    jitter_initial_lattice(particles, spec.realisation_seed, scene.dx_m);
  }
  const SolverOptions opts = simulated_solver_options(spec);
  Solver solver(std::move(particles), mat, opts, scene.dx_m);
  if (t_restart > 0) solver.restore_time(t_restart, steps_restart);
  if (solver.steps() >= spec.max_steps)  // before anything is appended to the run file
    throw InvalidArgument("max_steps", "the restart file is at step " + std::to_string(solver.steps()) +
                                           ", at or past the budget of " + std::to_string(spec.max_steps) +
                                           ": raise the budget to continue it");
  solver.set_tool_velocity(-v_sim, 0);
  const auto contact = analytic_contact(spec, tool, scene, v_sim, mat.youngs_pa);
  if (contact) {
    solver.set_external_force([contact](const ParticleSet& ps, std::vector<double>& ax, std::vector<double>& ay,
                                        double t) { return (*contact)(ps, ax, ay, t); });
  }
  ToolFaceForces faces(solver, tool, tool_position_m(scene, v_sim, solver.time_s()), contact.get());
  for (ToolFace f : faces.faces()) {  // a restart: the split's bins so far, as many as the force history's
    const auto& cols = restart_forces.columns;
    const auto c = cols.find(ToolFaceForces::fc_column(f)), t = cols.find(ToolFaceForces::ft_column(f));
    if (c == cols.end() || t == cols.end()) continue;
    faces.restore(f, {c->second.begin(), c->second.begin() + std::min(c->second.size(), fc.size())},
                  {t->second.begin(), t->second.begin() + std::min(t->second.size(), fc.size())});
  }

  std::size_t wall_bounded = 0;
  const std::optional<double> wall_mu = wall_friction_in_effect(spec);
  if (wall_mu) {
    auto normals = wall_friction_normals(spec, tool, solver.particles(), tool_position_m(scene, v_sim, solver.time_s()));
    for (const auto& nrm : normals) wall_bounded += nrm.squaredNorm() > 0;
    solver.set_tool_wall_friction(std::move(normals), *wall_mu,
                                  wall_friction_coefficients(spec, tool, solver.particles(),
                                                             tool_position_m(scene, v_sim, solver.time_s())));
  }
  if (spec.active_zone_feeds > 0) solver.set_freeze_rule(active_zone_rule(spec, scene, v_sim));

  OrthogonalResult r;
  r.conduction_on = opts.heat_conduction;
  r.peclet_number = simulated_peclet_number(spec);
  r.real_peclet_number = real_peclet_number(spec);
  r.conductivity_w_per_m_k = mat.conductivity_w_per_m_k;
  r.edge_radius_over_dx = edge_radius_over_dx(spec, scene);
  r.effective_edge_radius_um = effective_edge_radius_um(spec, scene);
  r.edge_blunted = r.effective_edge_radius_um > spec.edge_radius_um;
  r.settings_json = settings_json(spec, mat, scene, v_sim, solver, end_time_s);
  std::unique_ptr<io::ResultFile> file;
  if (!control.out_h5_path.empty()) {
    const bool append = control.out_h5_path == control.restart_h5_path;
    file = std::make_unique<io::ResultFile>(control.out_h5_path, append ? io::OpenMode::kAppend
                                                                        : io::OpenMode::kTruncate);
  }
  long snapshot_step = -1;  // the step of the last snapshot written
  auto write_snapshot = [&]() {
    if (!file) return;
    snapshot_step = solver.steps();
    const ParticleSet& ps = solver.particles();
    file->append_snapshot(solver.time_s(), ps.x_m, ps.y_m, snapshot_fields(ps));
    auto j = nlohmann::json::parse(r.settings_json);
    j["steps_at_last_snapshot"] = solver.steps();
    file->write_settings_json(j.dump());
    std::vector<std::string> names{"time_us", "fc_n_per_mm", "ft_n_per_mm"};
    std::vector<std::vector<double>> columns{t_us, fc, ft};
    for (ToolFace f : faces.faces())
      if (faces.fc_series(f).size() == fc.size()) {
        names.push_back(ToolFaceForces::fc_column(f)), columns.push_back(faces.fc_series(f));
        names.push_back(ToolFaceForces::ft_column(f)), columns.push_back(faces.ft_series(f));
      }
    file->write_time_series("forces", names, columns);
    file->flush();
  };
  if (t_restart == 0) write_snapshot();

  // Time loop: forces are impulse-averaged over bins of end_time / kForceSamples.
  const double bin_s = end_time_s / kForceSamples, snap_s = end_time_s / control.snapshots;
  double bin_t0 = solver.time_s(), impulse_x = 0, impulse_y = 0;
  double next_snap = (std::floor(solver.time_s() / snap_s + 1e-9) + 1) * snap_s;
  const long steps0 = solver.steps();
  // Flow stress at unit strain (A + B) sets the stress waves' particle speed: the floor that keeps
  // a slow cut's chip (1 m/s Ti6Al4V: 30 x V = 30 m/s against ~160 m/s) from being retired.
  const double wave_floor = elastic_wave_particle_speed_m_per_s(mat.jc.a_pa + mat.jc.b_pa, mat.density_kg_m3,
                                                                mat.sound_speed_m_per_s());
  const auto floor = penetration_stop(spec, tool, scene, v_sim);
  StrayParticleGuard strays(scene, v_sim, 30.0, 2 * solver.h_m(), wave_floor);
  // Steady-stop: tested every 1 % of the run on a window of at least kSteadyStopWindowFeeds of
  // tool travel (several chip segments of a segmented chip).
  const std::size_t check_every = kForceSamples / 100;
  const auto min_window =
      std::size_t(std::ceil(kSteadyStopWindowFeeds * scene.feed_m / (scene.tool_travel_m / kForceSamples)));
  std::size_t next_check = check_every;
  // Chip thickness is sampled over the run (every 2 %, once 4 feeds are cut) and averaged over the
  // steady window: one snapshot of a coarse chip moves by 10-20 % with any perturbation.
  const std::size_t chip_every = kForceSamples / 50;
  std::size_t next_chip = chip_every;
  std::vector<double> chip_t_us, chip_hc_m, chip_recent_m;
  // Where each particle lay before the cut, from the unjittered lattice (ids are the scene's, on a
  // restart too): what the recent chip's thickness selects on.
  std::vector<double> initial_x_m_of_id;
  {
    const ParticleSet lattice =
        build_scene_particles(scene, tool, mat.density_kg_m3, mat.jc.tr_k, tool_particles);
    for (std::size_t i = 0; i < lattice.size(); ++i) {
      const auto id = std::size_t(lattice.id[i]);
      if (initial_x_m_of_id.size() <= id)
        initial_x_m_of_id.resize(id + 1, std::numeric_limits<double>::infinity());
      initial_x_m_of_id[id] = lattice.x_m[i];
    }
  }
  const RecentChip recent{&initial_x_m_of_id, kRecentChipFeeds * scene.feed_m};
  RakeLayerSampler rake_layer(tool, scene, v_sim);
  // Held across steps: the guard turns workpiece particles into fixed ones, never into or out of
  // tool ones, so the solver's tool index (which a fresh particles() call marks stale) stays right.
  ParticleSet& live = solver.particles();
  while (solver.time_s() < end_time_s && !r.stopped_early) {
    const double dt = solver.step();
    strays.retire(live);
    const Eigen::Vector2d f = solver.tool_force_n_per_m();
    impulse_x += f.x() * dt, impulse_y += f.y() * dt;
    faces.add_step(solver, dt);
    if (floor) {
      const auto stop = floor->apply(solver, tool_position_m(scene, v_sim, solver.time_s()));
      if (stop.moved) {
        impulse_x += stop.impulse_on_tool_n_s_per_m.x(), impulse_y += stop.impulse_on_tool_n_s_per_m.y();
        faces.add_impulse(stop.impulse_by_face);
        r.penetration_stops += long(stop.moved);
      }
    }
    const double t = solver.time_s();
    if (t - bin_t0 >= bin_s || t >= end_time_s) {
      t_us.push_back(0.5 * (t + bin_t0) * 1e6);
      fc.push_back(impulse_x / (t - bin_t0) * 1e-3);  // N/m -> N/mm
      ft.push_back(impulse_y / (t - bin_t0) * 1e-3);
      faces.close_bin(t - bin_t0);
      bin_t0 = t, impulse_x = impulse_y = 0;
      const ChipFlow cf = measure_chip_flow(solver.particles(), tool, scene, tool_position_m(scene, v_sim, t), v_sim,
                                            mat.density_kg_m3);
      flow_ratio.push_back(cf.speed_ratio), band_um.push_back(cf.band_thickness_m * 1e6);
      if (fc.size() >= next_chip && v_sim * t >= 4 * scene.feed_m) {
        next_chip = fc.size() + chip_every;
        const ChipMeasurement c =
            measure_chip(solver.particles(), tool, scene, tool_position_m(scene, v_sim, t), recent);
        if (c.thickness_m > 0) {
          chip_t_us.push_back(t * 1e6);
          chip_hc_m.push_back(c.thickness_m);
          chip_recent_m.push_back(c.recent_thickness_m);
        }
        rake_layer.add(solver.particles(), tool_position_m(scene, v_sim, t), t);
      }
      if (spec.steady_stop_tol > 0 && fc.size() >= next_check && t < end_time_s) {
        next_check = fc.size() + check_every;
        r.stopped_early = forces_steady(fc, ft, spec.steady_stop_tol, min_window);
      }
    }
    if (t >= next_snap && t < end_time_s) {
      write_snapshot();
      next_snap += snap_s;
    }
    if (solver.steps() >= spec.max_steps && t < end_time_s && !r.stopped_early) {
      if (snapshot_step != solver.steps()) write_snapshot();  // the state so far, for --restart
      char msg[320];
      std::snprintf(msg, sizeof msg,
                    "max_steps: the run used its budget of %ld steps at t = %.4g of %.4g us (the time step fell "
                    "below the estimate of %.3g steps)%s",
                    spec.max_steps, t * 1e6, end_time_s * 1e6, minimum_steps(spec),
                    file ? "; the run file holds its last state" : "");
      throw BudgetExhausted(msg);
    }
    if ((solver.steps() - steps0) % 16 == 0) {
      if (control.cancel && control.cancel->load())
        throw Cancelled("orthogonal run cancelled at t = " + std::to_string(t * 1e6) + " us");
      if (control.on_progress) {
        char note[96];
        std::snprintf(note, sizeof note, "t=%.1f us Fc=%.1f Ft=%.1f N/mm", t * 1e6, fc.empty() ? 0.0 : fc.back(),
                      ft.empty() ? 0.0 : ft.back());
        control.on_progress(std::min(1.0, t / end_time_s), note);
      }
    }
  }
  r.cut_length_run_mm = std::max(0.0, v_sim * solver.time_s() - (scene.tool_travel_m - scene.cut_length_m)) * 1e3;
  {
    const double all = double(solver.particles().size()) * double(solver.steps() - steps0);
    r.frozen_fraction = all > 0 ? solver.frozen_particle_steps() / all : 0.0;
    auto j = nlohmann::json::parse(r.settings_json);
    j["economy"] = {{"steady_stop_tol", spec.steady_stop_tol},
                    {"stopped_early", r.stopped_early},
                    {"cut_length_run_mm", r.cut_length_run_mm},
                    {"active_zone_feeds", spec.active_zone_feeds},
                    {"frozen_fraction", r.frozen_fraction},
                    {"conduction_mode", spec.conduction},
                    {"conduction_on", r.conduction_on},
                    {"peclet_number", r.peclet_number},
                    {"real_peclet_number", r.real_peclet_number},
                    {"velocity_scale_thermal", spec.velocity_scale_thermal},
                    {"conductivity_w_per_m_k", r.conductivity_w_per_m_k},
                    {"tool_thermal", spec.tool_thermal},
                    {"peclet_threshold", kConductionPecletThreshold}};
    r.settings_json = j.dump();
  }
  write_snapshot();

  // Measurements.
  const SteadyWindow w = find_steady_window(fc);
  const BatchMeans fts = window_stats(ft, w);
  r.steady_found = w.found;
  r.fc_n_per_mm = w.mean, r.fc_stderr_n_per_mm = w.stderr_;
  r.ft_n_per_mm = fts.mean, r.ft_stderr_n_per_mm = fts.stderr_;
  r.tool_faces = faces.window_means(w, fc.size());
  if (!t_us.empty()) {
    r.steady_window_start_us = t_us[std::min(w.begin, t_us.size() - 1)];
    r.steady_window_end_us = t_us.back();
  }
  if (flow_ratio.size() == fc.size()) {
    r.chip_flow_ratio = window_stats(flow_ratio, w).mean;
    r.chip_band_thickness_um = window_stats(band_um, w).mean;
  }
  const Eigen::Vector2d origin = tool_position_m(scene, v_sim, solver.time_s());
  const ChipMeasurement chip = measure_chip(solver.particles(), tool, scene, origin, recent);
  r.chip_thickness_final_um = chip.thickness_m * 1e6;
  const double t_last_us = solver.time_s() * 1e6;
  const WindowSamples hc =
      window_samples(chip_t_us, chip_hc_m, r.steady_window_start_us, t_last_us, chip.thickness_m);
  r.chip_thickness_um = hc.mean * 1e6, r.chip_thickness_samples = hc.count, r.chip_thickness_drift = hc.drift;
  const WindowSamples recent_hc =
      window_samples(chip_t_us, chip_recent_m, r.steady_window_start_us, t_last_us, chip.recent_thickness_m);
  r.recent_chip_thickness_um = recent_hc.mean * 1e6, r.recent_chip_thickness_drift = recent_hc.drift;
  r.chip_ratio = r.chip_thickness_um > 0 ? scene.feed_m * 1e6 / r.chip_thickness_um : 0.0;
  rake_layer.add(solver.particles(), origin, solver.time_s());
  r.rake_layer = rake_layer.profile(r.steady_window_start_us * 1e-6);
  r.chip_type = chip.chip_type;
  r.segment_pitch_um = chip.segment_pitch_m * 1e6;
  r.chip_peak_um = chip.peak_m * 1e6, r.chip_valley_um = chip.valley_m * 1e6;
  r.segmentation_degree = chip.segmentation_degree;
  r.thickness_segmented = chip.thickness_segmented;
  r.bands_periodic = chip.bands_periodic;
  r.shear_band_strain_contrast = chip.shear_band_strain_contrast;
  for (std::size_t k = 0; k < chip.profile.u_m.size(); ++k) {
    r.chip_profile_s_um.push_back(chip.profile.u_m[k] * 1e6);
    r.chip_profile_thickness_um.push_back(chip.profile.thickness_m[k] * 1e6);
    r.chip_profile_eps_p.push_back(chip.profile.eps_p[k]);
  }
  r.chip_particles = chip.chip_particles;
  r.energy = solver.energy();
  r.energy_imbalance = r.energy.imbalance;
  r.retired_particles = strays.retired();
  if (wall_mu) {
    const double steps_run = double(std::max(1L, solver.steps() - steps0));
    r.wall_bounded_particles = wall_bounded;
    r.wall_slipping_per_step = double(solver.wall_slip_particle_steps()) / steps_run;
    r.wall_released_per_step = double(solver.wall_release_particle_steps()) / steps_run;
  }
  {
    const ParticleSet& ps = solver.particles();
    std::size_t work = 0, molten = 0;
    double tool_heat_j_per_m = 0;  // m c_p (T - T_r) with the tool's own heat capacity
    for (std::size_t i = 0; i < ps.size(); ++i) {
      if (ps.kind[i] == static_cast<std::uint8_t>(ParticleKind::kTool)) {
        r.tool_max_temperature_k = std::max(r.tool_max_temperature_k, ps.temperature_k[i]);
        tool_heat_j_per_m += ps.mass_kg_per_m[i] * mat.cp_j_per_kg_k * opts.tool_heat_capacity_ratio *
                             (ps.temperature_k[i] - mat.jc.tr_k);
      }
      if (ps.kind[i] != static_cast<std::uint8_t>(ParticleKind::kWorkpiece)) continue;
      ++work;
      molten += ps.temperature_k[i] >= mat.jc.tm_k;
      r.max_temperature_k = std::max(r.max_temperature_k, ps.temperature_k[i]);
    }
    r.molten_fraction = work ? double(molten) / double(work) : 0.0;
    const double tool_work_j_per_m = solver.energy().external_work_j_per_m;
    r.tool_heat_fraction = tool_work_j_per_m > 0 ? tool_heat_j_per_m / tool_work_j_per_m : 0.0;
  }
  r.particles = long(solver.particles().size());
  r.steps = solver.steps();
  r.time_us = t_us, r.fc_series_n_per_mm = fc, r.ft_series_n_per_mm = ft;
  if (!control.png_path.empty())
    write_chip_png(control.png_path, solver.particles(), scene, tool, origin, control.png_field, mat.jc);
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  r.particle_steps_per_s = r.wall_s > 0 ? double(r.particles) * double(r.steps - steps0) / r.wall_s : 0;
  if (control.on_progress) control.on_progress(1.0, "done");
  return r;
}

}  // namespace sphcut::sph
