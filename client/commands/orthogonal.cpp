// `sphcut orthogonal run`: one virtual orthogonal cutting test (2D SPH) in-process, printing
// forces per mm width, chip thickness and type, the steady window and run statistics; with
// --server, the same run as a job on a sphcutd.
//   sphcut orthogonal run --material Al6061-T6 --feed-um 250 --rake-deg 5 --clearance-deg 7
//     --edge-radius-um 25 --speed-m-per-s 10 --out run.h5 --png chip.png --format json
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>

#include "client/cli_support.hpp"
#include "client/command_registry.hpp"
#include "client/commands/milling_flag_errors.hpp"
#include "client/commands/orthogonal_remote.hpp"
#include "client/commands/solver_flag.hpp"
#include "client/flag_name.hpp"
#include "core/common/error.hpp"
#include "core/io/output_path.hpp"
#include "core/io/progress.hpp"
#include "core/sph/cutting/chip_measurement.hpp"
#include "core/sph/cutting/orthogonal_run.hpp"
#include "core/sph/cutting/steady_state.hpp"

namespace sphcut::cli {
namespace {

struct OrthogonalOptions {
  std::string material, jc;
  std::optional<double> youngs_gpa, poisson, density_kg_m3;  // --jc: required
  std::optional<double> cp, conductivity;                     // --jc: 500 J/kg K and 50 W/m K unless given
  std::optional<double> hugoniot_s, gruneisen_gamma0;  // a --jc law's Mie-Grueneisen constants
  sph::OrthogonalSpec spec;
  std::string out, png, png_field = "von_mises", restart, format = "table", solver;
  int snapshots = 20;
  RemoteRunOptions remote;  // remote.server set: run as a job on that sphcutd
};

// Core field names ("feed_um", "jc.tanh_c") as the flags a user typed ("--feed-um", "--jc tanh_c";
// "jc.a_pa" is the key a_mpa).
std::string flag_for(const std::string& field) {
  if (field.rfind("jc.", 0) == 0) {
    std::string key = field.substr(3);
    if (key.size() > 3 && key.compare(key.size() - 3, 3, "_pa") == 0) key.insert(key.size() - 2, "m");
    return "--jc " + key;
  }
  if (field.rfind("jc", 0) == 0) return "--jc";
  if (field.rfind("solver.", 0) == 0) return "--solver " + field.substr(7);
  if (field == "youngs_pa") return "--youngs-gpa";
  if (field == "cp_j_per_kg_k") return "--cp";
  if (field == "conductivity_w_per_m_k") return "--conductivity";
  if (field == "material") return "--material";
  if (field == "sticking_wall") return "--wall-friction";  // its word 'sticking'
  if (field == "mg_s") return "--hugoniot-s";
  if (field == "mg_gamma0") return "--gruneisen-gamma0";
  if (field.rfind("--", 0) == 0) return field;
  return dashed_flag(field);
}

// The --solver keys (solver_flag_help() says what each does).
const char* const kSolverKeys =
    "kernel_wendland,h_over_dx,renormalise,renormalise_momentum,renormalise_min_det,"
    "av_alpha,av_beta,av_heating,artificial_stress_eps,artificial_stress_n,artificial_stress_closing,"
    "second_order_gradient,xsph_eps,cfl,heat_conduction,thermal_softening,rate_hardening,"
    "tool_stress_from_material,tool_shear_from_material,stress_estimate_from_actual_rate,float_pairs,"
    "fused_renormalisation,neighbour_skin,tension_cutoff_mpa";
// The keys among them that are switches: each takes what a switch flag takes (0/1, true/false,
// on/off, yes/no), so the help's one rule holds for all of them.
const char* const kSolverSwitches =
    "kernel_wendland,renormalise,renormalise_momentum,av_heating,artificial_stress_closing,"
    "second_order_gradient,heat_conduction,thermal_softening,rate_hardening,tool_stress_from_material,"
    "tool_shear_from_material,stress_estimate_from_actual_rate,float_pairs,fused_renormalisation";

sph::OrthogonalSpec build_spec(const OrthogonalOptions& o) {
  sph::OrthogonalSpec s = o.spec;
  if (!o.material.empty() && !o.jc.empty())
    throw InvalidArgument("--material", "give --material NAME or --jc \"...\", not both");
  if (!o.jc.empty()) {
    const auto kv = parse_key_values("--jc", o.jc, "a_mpa,b_mpa,n,c,m,tm_k,tr_k,tanh_a,tanh_b,tanh_c,tanh_d");
    sph::Material m;
    m.name = "custom";
    // Ranges in the units typed (the core checks Pa, and A only from below).
    const double a_mpa = require_key(kv, "--jc", "a_mpa"), b_mpa = require_key(kv, "--jc", "b_mpa");
    require_in_left_open_range("--jc a_mpa", a_mpa, 0, 1e5);
    require_in_range("--jc b_mpa", b_mpa, 0, 1e5);
    m.jc.a_pa = a_mpa * 1e6;
    m.jc.b_pa = b_mpa * 1e6;
    m.jc.n = require_key(kv, "--jc", "n");
    m.jc.c = require_key(kv, "--jc", "c");
    m.jc.m = require_key(kv, "--jc", "m");
    m.jc.tm_k = require_key(kv, "--jc", "tm_k");
    m.jc.tr_k = require_key(kv, "--jc", "tr_k");
    // Bounded above where a metal's law is (the core leaves them open for its verification laws).
    require_in_left_open_range("--jc m", m.jc.m, 0, 10);
    require_in_left_open_range("--jc tm_k", m.jc.tm_k, 0, 1e4);  // tungsten melts at 3695 K
    require_in_left_open_range("--jc tr_k", m.jc.tr_k, 0, 1e4);
    // The TANH softening: all four constants or none.
    const int tanh_keys = int(kv.count("tanh_a") + kv.count("tanh_b") + kv.count("tanh_c") + kv.count("tanh_d"));
    if (tanh_keys > 0) {
      for (const char* k : {"tanh_a", "tanh_b", "tanh_c", "tanh_d"})
        if (!kv.count(k))
          throw InvalidArgument(std::string("--jc ") + k, "is required: the TANH softening takes tanh_a, tanh_b, "
                                                          "tanh_c and tanh_d together");
      m.jc.tanh = sph::TanhSoftening{true, kv.at("tanh_a"), kv.at("tanh_b"), kv.at("tanh_c"), kv.at("tanh_d")};
    }
    for (const auto& [flag, value] : {std::pair{"--youngs-gpa", &o.youngs_gpa}, {"--poisson", &o.poisson},
                                      {"--density-kg-m3", &o.density_kg_m3}})
      if (!*value) throw InvalidArgument(flag, "is required with --jc");
    require_in_left_open_range("--youngs-gpa", *o.youngs_gpa, 0, 2000);
    require_in_open_range("--poisson", *o.poisson, 0, 0.5);
    require_in_range("--density-kg-m3", *o.density_kg_m3, 1e-3, 1e5);  // osmium is 22 600
    if (o.cp) require_in_left_open_range("--cp", *o.cp, 0, 1e5);
    if (o.conductivity) require_in_range("--conductivity", *o.conductivity, 0, 1e4);
    m.youngs_pa = *o.youngs_gpa * 1e9;
    m.poisson = *o.poisson;
    m.density_kg_m3 = *o.density_kg_m3;
    m.cp_j_per_kg_k = o.cp.value_or(500);
    m.conductivity_w_per_m_k = o.conductivity.value_or(50);
    if (o.hugoniot_s.has_value() != o.gruneisen_gamma0.has_value())
      throw InvalidArgument(o.hugoniot_s ? "--gruneisen-gamma0" : "--hugoniot-s",
                            "is required: a law's Mie-Grueneisen constants are --hugoniot-s and --gruneisen-gamma0 "
                            "together");
    if (o.hugoniot_s) {
      m.mg_s = *o.hugoniot_s;
      m.mg_gamma0 = *o.gruneisen_gamma0;
      m.hugoniot_given = true;
    }
    s.custom_material = m;
    s.material_name.clear();
  } else {
    if (o.hugoniot_s || o.gruneisen_gamma0)
      throw InvalidArgument(o.hugoniot_s ? "--hugoniot-s" : "--gruneisen-gamma0",
                            "applies to a --jc law (a library material carries its own Hugoniot constants)");
    const std::pair<const char*, bool> law_flags[] = {{"--youngs-gpa", o.youngs_gpa.has_value()},
                                                      {"--poisson", o.poisson.has_value()},
                                                      {"--density-kg-m3", o.density_kg_m3.has_value()},
                                                      {"--cp", o.cp.has_value()},
                                                      {"--conductivity", o.conductivity.has_value()}};
    for (const auto& [flag, given] : law_flags)
      if (given) throw InvalidArgument(flag, "applies to a --jc law (a library material carries its own constants)");
    s.material_name = o.material;
  }
  if (!o.solver.empty()) {
    const auto kv = parse_key_values("--solver", o.solver, kSolverKeys, kSolverSwitches);
    auto flag = [](const std::string&, double v) { return v == 1; };  // a switch key, read as 0 or 1
    for (const auto& [k, v] : kv) {
      if (k == "kernel_wendland") s.solver.kernel = flag(k, v) ? sph::KernelKind::kWendlandC2 : sph::KernelKind::kCubicSpline;
      else if (k == "h_over_dx") s.solver.h_over_dx = v;
      else if (k == "renormalise") s.solver.renormalise = flag(k, v);
      else if (k == "renormalise_momentum") s.solver.renormalise_momentum = flag(k, v);
      else if (k == "renormalise_min_det") s.solver.renormalise_min_det = v;
      else if (k == "av_alpha") s.solver.av_alpha = v;
      else if (k == "av_beta") s.solver.av_beta = v;
      else if (k == "av_heating") s.solver.av_heating = flag(k, v);
      else if (k == "artificial_stress_eps") s.solver.artificial_stress_eps = v;
      else if (k == "artificial_stress_n") {
        if (v != std::floor(v) || !(v >= 1 && v <= 8))  // an exponent: not truncated, not wrapped
          throw InvalidArgument("--solver " + k, "must be an integer in [1, 8], got " + format_number(v));
        s.solver.artificial_stress_n = int(v);
      }
      else if (k == "artificial_stress_closing")
        s.solver.artificial_stress_form =
            flag(k, v) ? sph::ArtificialStressForm::kClosingPairs : sph::ArtificialStressForm::kGrayMonaghan;
      else if (k == "second_order_gradient") s.solver.second_order_gradient = flag(k, v);
      else if (k == "xsph_eps") s.solver.xsph_eps = v;
      else if (k == "cfl") s.solver.cfl = v;
      else if (k == "heat_conduction") {  // the same as --conduction: one may not undo the other
        const std::string conduction = flag(k, v) ? "on" : "off";
        if (s.conduction != "auto" && s.conduction != conduction)
          throw InvalidArgument("--solver " + k, "contradicts --conduction " + s.conduction);
        s.conduction = conduction;
      } else if (k == "thermal_softening")
        s.solver.thermal_softening = flag(k, v);
      else if (k == "rate_hardening") s.solver.rate_hardening = flag(k, v);
      else if (k == "tool_stress_from_material") s.solver.tool_stress_from_material = flag(k, v);
      else if (k == "tool_shear_from_material") s.solver.tool_shear_from_material = flag(k, v);
      else if (k == "stress_estimate_from_actual_rate") s.solver.stress_estimate_from_actual_rate = flag(k, v);
      else if (k == "fused_renormalisation") s.solver.fused_renormalisation = flag(k, v);
      else if (k == "neighbour_skin") s.solver.neighbour_skin = v;
      else if (k == "tension_cutoff_mpa") s.solver.tension_cutoff_pa = v * 1e6;
      else if (k == "float_pairs")
        s.solver.pair_precision = flag(k, v) ? sph::PairPrecision::kFloat : sph::PairPrecision::kDouble;
    }
  }
  return s;
}

// The solver's energy ledger per mm of width (1 J/m = 1 mJ/mm): where the tool's work went.
nlohmann::json energy_ledger_json(const sph::EnergyLedger& e) {
  return {{"tool_work", e.external_work_j_per_m},
          {"kinetic_change", e.kinetic_j_per_m - e.initial_kinetic_j_per_m},
          {"elastic_change", e.elastic_j_per_m - e.initial_elastic_j_per_m},
          {"plastic_dissipation", e.plastic_j_per_m},
          {"return_mapping", e.return_mapping_j_per_m},
          {"trial_estimate", e.estimate_j_per_m},
          {"artificial_dissipation", e.artificial_j_per_m},
          {"contact_dissipation", e.contact_j_per_m},
          {"void_opening", e.void_opening_j_per_m}};
}

// The steady forces by tool face: {"rake_face": {"fc_n_per_mm": .., "ft_n_per_mm": ..}, ..}.
nlohmann::json tool_faces_json(const std::vector<sph::ToolFaceForce>& faces) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& f : faces) j[f.face] = {{"fc_n_per_mm", f.fc_n_per_mm}, {"ft_n_per_mm", f.ft_n_per_mm}};
  return j;
}

// The secondary shear zone along the rake face, one array entry per distance bin.
nlohmann::json rake_layer_json(const sph::RakeLayerProfile& l) {
  return {{"band_from_um", l.band_from_um},
          {"band_to_um", l.band_to_um},
          {"bin_width_um", l.bin_width_um},
          {"states", l.states},
          {"distance_um", l.distance_um},
          {"particles", l.particles},
          {"eps_p", l.eps_p},
          {"temperature_k", l.temperature_k},
          {"shear_stress_mpa", l.shear_stress_mpa},
          {"slip_speed_m_per_s", l.slip_speed_m_per_s},
          {"contact_height_um", l.contact_height_um},
          {"along",
           {{"bin_um", l.along_bin_um},
            {"height_um", l.along_height_um},
            {"particles", l.along_particles},
            {"pressure_mpa", l.along_pressure_mpa},
            {"shear_stress_mpa", l.along_shear_stress_mpa},
            {"temperature_k", l.along_temperature_k},
            {"eps_p", l.along_eps_p}}}};
}

// The wall-friction counts, only for a run that had it (its settings say so).
void add_wall_friction(nlohmann::json& j, const sph::OrthogonalResult& r) {
  if (r.wall_bounded_particles == 0) return;
  j["wall_friction"] = {{"bounded_particles", r.wall_bounded_particles},
                        {"slipping_per_step", r.wall_slipping_per_step},
                        {"released_per_step", r.wall_released_per_step}};
}

nlohmann::json result_json(const sph::OrthogonalResult& r) {
  nlohmann::json j = {{"fc_n_per_mm", r.fc_n_per_mm},
                      {"fc_stderr_n_per_mm", r.fc_stderr_n_per_mm},
                      {"ft_n_per_mm", r.ft_n_per_mm},
                      {"ft_stderr_n_per_mm", r.ft_stderr_n_per_mm},
                      {"tool_faces", tool_faces_json(r.tool_faces)},
                      {"chip_thickness_um", r.chip_thickness_um},
                      {"chip_thickness_final_um", r.chip_thickness_final_um},
                      {"chip_thickness_samples", r.chip_thickness_samples},
                      {"chip_thickness_drift", r.chip_thickness_drift},
                      {"recent_chip_thickness_um", r.recent_chip_thickness_um},
                      {"recent_chip_thickness_drift", r.recent_chip_thickness_drift},
                      {"chip_peak_um", r.chip_peak_um},
                      {"chip_valley_um", r.chip_valley_um},
                      {"chip_ratio", r.chip_ratio},
                      {"chip_flow_ratio", r.chip_flow_ratio},
                      {"chip_band_thickness_um", r.chip_band_thickness_um},
                      {"chip_type", r.chip_type},
                      {"segment_pitch_um", r.segment_pitch_um},
                      {"segmentation_degree", r.segmentation_degree},
                      {"thickness_segmented", r.thickness_segmented},
                      {"bands_periodic", r.bands_periodic},
                      {"shear_band_strain_contrast", r.shear_band_strain_contrast},
                      {"chip_profile",
                       {{"s_um", r.chip_profile_s_um},
                        {"thickness_um", r.chip_profile_thickness_um},
                        {"eps_p", r.chip_profile_eps_p}}},
                      {"steady_window_us", {r.steady_window_start_us, r.steady_window_end_us}},
                      {"steady_found", r.steady_found},
                      {"energy_imbalance", r.energy_imbalance},
                      {"energy_ledger_mj_per_mm", energy_ledger_json(r.energy)},
                      {"retired_particles", r.retired_particles},
                      {"penetration_stops", r.penetration_stops},
                      {"max_temperature_k", r.max_temperature_k},
                      {"tool_max_temperature_k", r.tool_max_temperature_k},
                      {"tool_heat_fraction", r.tool_heat_fraction},
                      {"molten_fraction", r.molten_fraction},
                      {"effective_edge_radius_um", r.effective_edge_radius_um},
                      {"particles", r.particles},
                      {"steps", r.steps},
                      {"wall_s", r.wall_s},
                      {"particle_steps_per_s", r.particle_steps_per_s},
                      {"stopped_early", r.stopped_early},
                      {"cut_length_run_mm", r.cut_length_run_mm},
                      {"frozen_fraction", r.frozen_fraction},
                      {"conduction_on", r.conduction_on},
                      {"peclet_number", r.peclet_number},
                      {"real_peclet_number", r.real_peclet_number},
                      {"conductivity_w_per_m_k", r.conductivity_w_per_m_k},
                      {"settings", nlohmann::json::parse(r.settings_json)}};
  j["rake_layer"] = rake_layer_json(r.rake_layer);
  add_wall_friction(j, r);
  return j;
}

// The run file, its picture and restarts live where the run does.
void run_remote(const OrthogonalOptions& o, const sph::OrthogonalSpec& spec) {
#ifdef SPHCUT_HAVE_REMOTE
  for (const auto& [flag, value] : {std::pair{"--out", &o.out}, {"--png", &o.png}, {"--restart", &o.restart}})
    if (!value->empty())
      throw InvalidArgument(flag, "not available with --server: the run's HDF5 file stays on the server "
                                  "(the job's result_file)");
  if (o.snapshots != OrthogonalOptions{}.snapshots)  // the server's run file has its own
    throw InvalidArgument("--snapshots", "not available with --server: the job's run file is the server's");
  if (o.png_field != OrthogonalOptions{}.png_field)
    throw InvalidArgument("--png-field", "not available with --server: it colours a --png picture");
  RemoteRunOptions remote = o.remote;
  remote.format = o.format;
  run_orthogonal_remote(spec, remote);
#else
  (void)o, (void)spec;
  throw InvalidArgument("--server", "this sphcut was built without the service (-DSPHCUT_BUILD_SERVER=ON)");
#endif
}

void run_orthogonal_command(const OrthogonalOptions& o) {
  const OutputFormat format = parse_format(o.format);
  sph::OrthogonalResult r;
  try {
    const sph::OrthogonalSpec spec = build_spec(o);
    sph::validate(spec);
    (void)sph::resolve_material(spec);  // NotFound before any progress is drawn
    if (!o.remote.server.empty()) return run_remote(o, spec);
    io::require_writable_output("--out", o.out);  // outputs that cannot be written, before any step
    io::require_writable_output("--png", o.png);
    sph::RunControl control;
    control.out_h5_path = o.out;
    control.png_path = o.png;
    control.png_field = o.png_field;
    control.restart_h5_path = o.restart;
    control.snapshots = o.snapshots;
    sph::validate(control);  // before the progress bar is drawn
    if (o.png.empty() && o.png_field != OrthogonalOptions{}.png_field)
      throw InvalidArgument("--png-field", "colours the --png picture: give --png too");
    auto bar = std::make_shared<io::ProgressBar>("orthogonal");
    control.on_progress = [bar](double f, const std::string& note) { bar->update(f, note); };
    try {
      r = sph::run_orthogonal(spec, control);
    } catch (const BudgetExhausted& e) {
      bar->abandon("stopped");
      if (o.out.empty()) throw;
      throw BudgetExhausted(std::string(e.what()) + ": continue it with --restart " + o.out +
                            " and a larger --max-steps");
    } catch (...) {
      bar->abandon("stopped");  // a run that failed must not read "100% done"
      throw;
    }
    bar->finish();
  } catch (const InvalidArgument& e) {
    throw InvalidArgument(flag_for(e.field()), run_fields_to_flags(e.message()));
  }
  if (format == OutputFormat::kJson) {
    std::cout << result_json(r).dump(2) << "\n";
    return;
  }
  const auto j = result_json(r);
  if (format == OutputFormat::kCsv) {
    std::cout << "key,value\n";
    for (auto it = j.begin(); it != j.end(); ++it)
      if (it.key() == "tool_faces") {  // one row per face and component
        for (const auto& f : r.tool_faces)
          std::cout << "tool_faces." << f.face << ".fc_n_per_mm," << nlohmann::json(f.fc_n_per_mm).dump() << "\n"
                    << "tool_faces." << f.face << ".ft_n_per_mm," << nlohmann::json(f.ft_n_per_mm).dump() << "\n";
      } else if (it.key() != "settings" && it.key() != "chip_profile" && it.key() != "rake_layer") {
        std::cout << it.key() << "," << it.value().dump() << "\n";
      }
    return;
  }
  std::printf("Fc  %9.2f +- %.2f N/mm   (cutting: force on the tool against its motion)\n", r.fc_n_per_mm,
              r.fc_stderr_n_per_mm);
  std::printf("Ft  %9.2f +- %.2f N/mm   (thrust: normal to the machined surface)\n", r.ft_n_per_mm,
              r.ft_stderr_n_per_mm);
  if (!r.tool_faces.empty()) {
    std::printf("by tool face (Fc / Ft N/mm):");
    for (const auto& f : r.tool_faces) std::printf("  %s %.1f / %.1f", f.face.c_str(), f.fc_n_per_mm, f.ft_n_per_mm);
    std::printf("\n");
  }
  if (!r.rake_layer.distance_um.empty()) {
    const auto& l = r.rake_layer;
    std::printf(
        "rake-face layer (%.0f-%.0f um up the face): first row %.1f um off it at %.0f K, strain %.2f, "
        "shear %.0f MPa, slip %.2f m/s; at %.1f um: %.0f K, strain %.2f, shear %.0f MPa, slip %.2f m/s\n",
        l.band_from_um, l.band_to_um, l.distance_um.front(), l.temperature_k.front(), l.eps_p.front(),
        l.shear_stress_mpa.front(), l.slip_speed_m_per_s.front(), l.distance_um.back(),
        l.temperature_k.back(), l.eps_p.back(), l.shear_stress_mpa.back(), l.slip_speed_m_per_s.back());
    if (l.contact_height_um > 0)
      std::printf("chip contact on the rake face up to %.0f um\n", l.contact_height_um);
  }
  if (r.edge_blunted)
    std::printf("note: the edge radius is %.2f particle spacings, so the particle tool's edge meets the material "
                "as a %.1f um radius (half a spacing); raise --particles-per-feed to resolve it\n",
                r.edge_radius_over_dx, r.effective_edge_radius_um);
  std::printf("chip %s, thickness %.1f um (peak %.1f, valley %.1f), ratio h/hc %.3f, pitch %.1f um\n",
              r.chip_type.c_str(), r.chip_thickness_um, r.chip_peak_um, r.chip_valley_um, r.chip_ratio,
              r.segment_pitch_um);
  if (r.recent_chip_thickness_um > 0)
    std::printf("chip cut in the last %.0f feeds: thickness %.1f um (drift %+.0f %%)\n",
                sph::kRecentChipFeeds, r.recent_chip_thickness_um, 100 * r.recent_chip_thickness_drift);
  if (std::abs(r.chip_thickness_drift) > sph::kChipDriftWarning)
    std::printf(
        "note: the chip thickness drifts %+.0f %% across the steady window: the chip is not steady "
        "yet (a longer --cut-length-mm shows where it goes)\n",
        100 * r.chip_thickness_drift);
  std::printf("chip evidence: thickness degree %.2f (%s), bands %s, shear-band strain contrast %.2f\n",
              r.segmentation_degree, r.thickness_segmented ? "periodic" : "not periodic",
              r.bands_periodic ? "periodic" : "not periodic", r.shear_band_strain_contrast);
  std::printf("steady window %.2f..%.2f us%s, energy imbalance %.3f\n", r.steady_window_start_us,
              r.steady_window_end_us, r.steady_found ? "" : " (NOT steady)", r.energy_imbalance);
  std::printf("%ld particles (%zu runaway retired), %ld steps, %.1f s wall, %.3g particle-steps/s\n", r.particles,
              r.retired_particles, r.steps, r.wall_s, r.particle_steps_per_s);
  if (r.penetration_stops > 0)
    std::printf("penetration floor: %ld particle-steps stopped moving into the tool\n", r.penetration_stops);
  if (r.wall_bounded_particles > 0)
    std::printf("wall friction: %zu tool particles bounded, per step %.1f slipping (%.1f let go)\n",
                r.wall_bounded_particles, r.wall_slipping_per_step, r.wall_released_per_step);
  std::printf(
      "temperature: max %.0f K, %.2f %% of the workpiece at or above melting%s; tool max %.0f K, "
      "holding %.1f %% of the tool's work as heat\n",
      r.max_temperature_k, 100 * r.molten_fraction,
      r.molten_fraction > 0 ? " (zero strength there: check the contact layer)" : "",
      r.tool_max_temperature_k, 100 * r.tool_heat_fraction);
  std::printf("economy: cut %.3f mm%s, %.1f %% of particle-steps held (active zone), conduction %s "
              "(Pe real %.3g, simulated %.3g, k %.4g W/m K)\n",
              r.cut_length_run_mm, r.stopped_early ? " (stopped early: forces steady)" : "",
              100 * r.frozen_fraction, r.conduction_on ? "on" : "off", r.real_peclet_number, r.peclet_number,
              r.conductivity_w_per_m_k);
}

void setup_orthogonal(CLI::App& app) {
  auto* group = app.add_subcommand("orthogonal", "2D SPH orthogonal cutting tests");
  group->require_subcommand(1);
  auto* run = group->add_subcommand("run", "run one virtual orthogonal cutting test in-process");
  auto o = std::make_shared<OrthogonalOptions>();
  auto& s = o->spec;
  run->add_option("--material", o->material, "library material (see: sphcut materials list)");
  run->add_option("--jc", o->jc,
                  "custom Johnson-Cook law: a_mpa=..,b_mpa=..,n=..,c=..,m=..,tm_k=..,tr_k=.. "
                  "[,tanh_a=..,tanh_b=..,tanh_c=..,tanh_d=..: the TANH flow softening]; a_mpa "
                  "(0, 100000], b_mpa [0, 100000], n [1e-06, 2], c [0, 1], m (0, 10], tm_k and "
                  "tr_k (0, 10000] K with tm_k > tr_k");
  run->add_option("--youngs-gpa", o->youngs_gpa, "Young's modulus with --jc (GPa), (0, 2000]");
  run->add_option("--poisson", o->poisson, "Poisson ratio with --jc, (0, 0.5)");
  run->add_option("--density-kg-m3", o->density_kg_m3, "density with --jc (kg/m3), [0.001, 100000]");
  run->add_option("--cp", o->cp, "specific heat with --jc (J/kg K), (0, 100000] (default 500)");
  run->add_option("--conductivity", o->conductivity,
                  "thermal conductivity with --jc (W/m K), [0, 10000] (default 50)");
  run->add_option("--hugoniot-s", o->hugoniot_s,
                  "with --jc: Hugoniot slope s of the Mie-Grueneisen EOS (Us = c0 + s up), [0, 5]; with "
                  "--gruneisen-gamma0, what --eos mie_gruneisen needs");
  run->add_option("--gruneisen-gamma0", o->gruneisen_gamma0,
                  "with --jc: Grueneisen coefficient gamma0 of the Mie-Grueneisen EOS, [0, 5]");
  run->add_option("--feed-um", s.feed_um, "uncut chip thickness h (um)")->required();
  run->add_option("--rake-deg", s.rake_deg, "rake angle (deg)")->required();
  run->add_option("--clearance-deg", s.clearance_deg, "clearance angle (deg)")->required();
  run->add_option("--edge-radius-um", s.edge_radius_um, "cutting-edge radius (um, 0 = sharp)")->required();
  run->add_option("--wear-land-um", s.wear_land_um, "flank wear land VB (um)")->capture_default_str();
  run->add_option("--wear-angle-deg", s.wear_angle_deg, "wear-land angle to the cut direction (deg)")->capture_default_str();
  run->add_option("--speed-m-per-s", s.speed_m_per_s, "cutting speed (m/s)")->required();
  run->add_option("--velocity-scale", s.velocity_scale, "simulated speed = speed x K (seed: 10)")->capture_default_str();
  run->add_option("--mass-scale", s.mass_scale,
                  "mass scaling M: density x M, specific heat / M (rho c_p and the heat of the plastic work "
                  "kept), AV heat / sqrt(M); dt x sqrt(M), [1, 10000]")
      ->capture_default_str();
  run->add_option("--particles-per-feed", s.particles_per_feed, "resolution: particles across the feed")->capture_default_str();
  run->add_option("--cut-length-mm", s.cut_length_mm, "tool travel (mm), 0 = auto")->capture_default_str();
  run->add_option("--workpiece-margin-um", s.workpiece_margin_um,
                  "material left ahead of the tool at the end of the cut (um), 0 = auto (3 feeds, >= 15 dx)")
      ->capture_default_str();
  run->add_option("--workpiece-depth-um", s.workpiece_depth_um,
                  "material under the machined surface (um), 0 = auto (2 feeds, >= 3 edge radii, >= 10 dx)")
      ->capture_default_str();
  run->add_option("--contact", s.contact, "particles | penalty")->capture_default_str();
  run->add_option("--friction", s.friction, "Coulomb mu (penalty contact only)")->capture_default_str();
  run->add_option("--tool-backstop-dx", s.tool_backstop_dx,
                  "particle contact: a penalty spring pushes out particles deeper than this many dx inside the tool, "
                  "[0, 1] (0 = off)")
      ->capture_default_str();
  add_wall_friction_flags(run, s);
  add_eos_and_penetration_flags(run, s);
  run->add_option("--threads", s.threads, "OpenMP threads, [0, 256] (0 = default)")->capture_default_str();
  add_max_steps_flag(run, [&s](long n) { s.max_steps = n; });
  run->add_option("--realisation-seed", s.realisation_seed, "ensemble member: seeded 1e-6 dx jitter of the "
                  "initial lattice, [0, 2147483647] (0 = unperturbed)")->capture_default_str();
  run->add_option("--steady-stop-tol", s.steady_stop_tol, "stop once Fc, Ft are steady to this relative "
                  "tolerance (0 = full cut length)")->capture_default_str();
  run->add_option("--active-zone-feeds", s.active_zone_feeds, "update only particles within this many feeds "
                  "of the tool (0 = all)")->capture_default_str();
  run->add_option("--conduction", s.conduction, "auto (by the real Peclet number) | on | off")->capture_default_str();
  run->add_option("--tool-thermal", s.tool_thermal, kToolThermalHelp)->capture_default_str();
  add_tool_property_flags(run, s.tool_conductivity_w_per_m_k, s.tool_density_kg_m3, s.tool_cp_j_per_kg_k);
  run->add_option("--velocity-scale-thermal", s.velocity_scale_thermal,
                  "consistent (conductivity x velocity scale, so the scaled run keeps the real Peclet number, and "
                  "AV heat / velocity scale, since it grows with the simulated speed) | none")
      ->capture_default_str();
  run->add_option("--out", o->out, "HDF5 run file (+ .xmf sidecar for ParaView)");
  run->add_option("--png", o->png, "PNG of the chip");
  run->add_option("--png-field", o->png_field, "von_mises | eps_p | temperature")->capture_default_str();
  run->add_option("--snapshots", o->snapshots, "snapshots over the run, [1, 1000]")->capture_default_str();
  run->add_option("--restart", o->restart, "continue from the last snapshot of this run file");
  run->add_option("--solver", o->solver, solver_flag_help());
  run->add_option("--format", o->format, "table | json | csv")->capture_default_str();
  auto* server = run->add_option("--server", o->remote.server, "HOST:PORT of a sphcutd: run there as a job (table | json)");
  run->add_option("--request-id", o->remote.request_id, "with --server: idempotency key of the job")->needs(server);
  run->callback([o]() { run_orthogonal_command(*o); });
}

CommandRegistrar reg{"orthogonal", setup_orthogonal};

}  // namespace

void add_whole_number_flag(CLI::App* cmd, const std::string& flag, double lo, double hi, const std::string& help,
                           std::function<void(long)> set) {
  cmd->add_option_function<double>(
      flag,
      [flag, lo, hi, set](double v) {
        if (!(v >= lo && v <= hi) || v != std::floor(v)) {
          std::string text = "must be an integer in [" + format_number(lo) + ", " + format_number(hi) + "], got " +
                             format_number(v);
          for (std::size_t at; (at = text.find("e+")) != std::string::npos;) text.erase(at + 1, 1);  // the help's 1e12
          throw InvalidArgument(flag, text);
        }
        set(static_cast<long>(v));
      },
      help);
}

void add_max_steps_flag(CLI::App* cmd, std::function<void(long)> set) {
  add_whole_number_flag(
      cmd, "--max-steps", 1, 1e12,
      "step budget of a run, an integer in [1, 1e12] (default 2e7): a cut estimated to need more is refused "
      "before it starts, one that runs out of it stops with an error (with --out its last state is kept, for "
      "--restart)",
      std::move(set));
}

std::string run_fields_to_flags(const std::string& message) {
  return fields_to_flags(message, {"speed_m_per_s", "velocity_scale", "mass_scale", "cut_length_mm",
                                   "max_steps", "tool_thermal"});
}

std::set<std::string> solver_flag_keys(const std::string& solver_text) {
  std::set<std::string> keys;
  if (solver_text.empty()) return keys;
  for (const auto& [key, value] : parse_key_values("--solver", solver_text, kSolverKeys, kSolverSwitches))
    keys.insert(key);
  return keys;
}

std::string solver_flag_help() {
  return "solver options key=value,...; numbers: h_over_dx, cfl, av_alpha, av_beta, renormalise_min_det, "
         "artificial_stress_eps, artificial_stress_n (an integer in [1, 8]), xsph_eps, "
         "neighbour_skin (cell sort only when a particle moved half this fraction of 2h, in [0, 0.5]), "
         "tension_cutoff_mpa (spall: EOS pressure held >= -this, MPa; 0 = no limit); "
         "switches, each 0 or 1 (or true/false, on/off, yes/no): av_heating, renormalise, "
         "renormalise_momentum (corrected stress term too), kernel_wendland, heat_conduction, "
         "thermal_softening, rate_hardening, "
         "tool_stress_from_material, tool_shear_from_material (sticking tool wall), "
         "artificial_stress_closing (closing-pairs form), second_order_gradient (quadratic-exact, half dt), "
         "stress_estimate_from_actual_rate (no first-order dt force bias), float_pairs (float pair sums), "
         "fused_renormalisation (B inside the force pass, lagged in the momentum term)";
}

sph::OrthogonalSpec apply_solver_flag(sph::OrthogonalSpec spec, const std::string& solver_text) {
  OrthogonalOptions o;  // build_spec reads --solver; the rest of the spec passes through
  o.material = spec.material_name;
  o.spec = std::move(spec);
  o.solver = solver_text;
  return build_spec(o);
}
}  // namespace sphcut::cli
