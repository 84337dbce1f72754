// `sphcut study ...`: run time against error, stability under stress and scene economy.
//   sphcut study convergence --material AA7075-T6 --feed-um 50 --rake-deg 0 --edge-radius-um 20
//     --speed-m-per-s 10 --particles-per-feed 4,6,8,12,16 --png err.png
//   sphcut study stability --cases 200 --seed 1 --out failures.json [--solver float_pairs=1]
//   sphcut study milling-convergence --png zmap.png
//   sphcut study skips --material AA7075-T6 --feed-um 50 --rake-deg 0 --edge-radius-um 20 --speed-m-per-s 10
//   sphcut study characterisation --particles-per-feed 4
#include <CLI/CLI.hpp>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <set>

#include "client/cli_support.hpp"
#include "client/command_registry.hpp"
#include "client/commands/solver_flag.hpp"
#include "client/fit_plot.hpp"
#include "client/flag_name.hpp"
#include "core/common/error.hpp"
#include "core/io/output_path.hpp"
#include "core/sph/material.hpp"
#include "core/study/characterisation.hpp"
#include "core/study/convergence_study.hpp"
#include "core/study/milling_convergence.hpp"
#include "core/study/skip_study.hpp"
#include "core/study/stability_matrix.hpp"
#include "core/study/stability_run.hpp"

namespace sphcut::cli {
namespace {

// The orthogonal-run flags the studies share (a subset of `sphcut orthogonal run`: library
// materials only).
void add_cut_flags(CLI::App* cmd, sph::OrthogonalSpec& s, bool required, bool openmp_threads_flag = true,
                   bool feed_flag = true) {
  auto req = [&](CLI::Option* o) { return required ? o->required() : o->capture_default_str(); };
  req(cmd->add_option("--material", s.material_name, "library material (see: sphcut materials list)"));
  if (feed_flag) req(cmd->add_option("--feed-um", s.feed_um, "uncut chip thickness h (um)"));
  req(cmd->add_option("--rake-deg", s.rake_deg, "rake angle (deg)"));
  cmd->add_option("--clearance-deg", s.clearance_deg, "clearance angle (deg)")->capture_default_str();
  req(cmd->add_option("--edge-radius-um", s.edge_radius_um, "cutting-edge radius (um)"));
  req(cmd->add_option("--speed-m-per-s", s.speed_m_per_s, "cutting speed (m/s)"));
  cmd->add_option("--velocity-scale", s.velocity_scale, "simulated speed = speed x K")->capture_default_str();
  cmd->add_option("--mass-scale", s.mass_scale,
                  "mass scaling M: density x M, specific heat / M (rho c_p and the heat of the plastic work "
                  "kept), AV heat / sqrt(M); dt x sqrt(M), [1, 10000]")
      ->capture_default_str();
  cmd->add_option("--cut-length-mm", s.cut_length_mm, "tool travel (mm), 0 = auto")->capture_default_str();
  cmd->add_option("--workpiece-margin-um", s.workpiece_margin_um,
                  "material left ahead of the tool at the end of the cut (um), 0 = auto (3 feeds, >= 15 dx)")
      ->capture_default_str();
  cmd->add_option("--workpiece-depth-um", s.workpiece_depth_um,
                  "material under the machined surface (um), 0 = auto (2 feeds, >= 3 edge radii, >= 10 dx)")
      ->capture_default_str();
  cmd->add_option("--contact", s.contact, "particles | penalty")->capture_default_str();
  cmd->add_option("--friction", s.friction, "Coulomb mu (penalty contact only)")->capture_default_str();
  cmd->add_option("--tool-backstop-dx", s.tool_backstop_dx,
                  "particle contact: a penalty spring pushes out particles deeper than this many dx inside the tool, "
                  "[0, 1] (0 = off)")
      ->capture_default_str();
  add_wall_friction_flags(cmd, s);
  add_eos_and_penetration_flags(cmd, s);
  add_max_steps_flag(cmd, [&s](long n) { s.max_steps = n; });
  cmd->add_option("--velocity-scale-thermal", s.velocity_scale_thermal,
                  "consistent (conductivity x velocity scale: the real Peclet number; AV heat / velocity scale) | none")
      ->capture_default_str();
  cmd->add_option("--conduction", s.conduction, "auto (by the real Peclet number) | on | off")->capture_default_str();
  cmd->add_option("--tool-thermal", s.tool_thermal, kToolThermalHelp)->capture_default_str();
  add_tool_property_flags(cmd, s.tool_conductivity_w_per_m_k, s.tool_density_kg_m3, s.tool_cp_j_per_kg_k);
  cmd->add_option("--av-heating", s.solver.av_heating, "artificial-viscosity dissipation heats the material (0/1)")
      ->capture_default_str();
  cmd->add_option("--cfl", s.solver.cfl, "time-step factor")->capture_default_str();
  if (openmp_threads_flag)
    cmd->add_option("--threads", s.threads, "OpenMP threads, [0, 256] (0 = default)")->capture_default_str();
}

void print_progress(const char* what, const std::string& line) { std::fprintf(stderr, "%s: %s\n", what, line.c_str()); }

// The core's field names as the flags of these commands: "feed_um" -> "--feed-um", "solver.x" ->
// "--solver x"; `renamed` holds a command's own ("solver.cfl" -> "--cfl" where that flag gave it).
// The studies take library materials only, so there are no --jc keys to name.
std::string study_flag_for(const std::string& field, const std::map<std::string, std::string>& renamed) {
  if (const auto it = renamed.find(field); it != renamed.end()) return it->second;
  if (field == "material" || field == "material_name") return "--material";
  if (field == "sticking_wall") return "--wall-friction";  // its word 'sticking'
  if (field.rfind("solver.", 0) == 0) return "--solver " + field.substr(7);
  if (field.rfind("--", 0) == 0) return field;
  return dashed_flag(field);
}

// The studies with --cfl and --av-heating flags of their own refuse the same option given twice
// (as a flag and as a --solver key, whose value had won unsaid), and name its field by the one given.
std::map<std::string, std::string> own_solver_flags(const CLI::App* cmd, const std::string& solver_text) {
  const std::set<std::string> keys = solver_flag_keys(solver_text);
  std::map<std::string, std::string> renamed;
  for (const auto& [flag, key] : {std::pair{"--cfl", "cfl"}, {"--av-heating", "av_heating"}}) {
    if (!keys.count(key)) {
      renamed[std::string("solver.") + key] = flag;
      continue;
    }
    if (cmd->get_option(flag)->count() > 0)
      throw InvalidArgument(std::string("--solver ") + key,
                            std::string("sets what ") + flag + " sets: give one");
  }
  return renamed;
}

/// Runs a study command and rethrows the core's InvalidArgument under the flag the user typed.
template <class Command>
void with_study_flag_names(Command&& command, const std::map<std::string, std::string>& renamed = {}) {
  try {
    command();
  } catch (const InvalidArgument& e) {
    throw InvalidArgument(study_flag_for(e.field(), renamed), run_fields_to_flags(e.message()));
  }
}

// ---- convergence ----
struct ConvergenceOptions {
  sph::OrthogonalSpec spec;
  std::string levels = "4,6,8,12,16", png, format = "table", solver;
  double tolerance_pct = 5;
  int realisations = 1;
};

void run_convergence_command(const ConvergenceOptions& o) {
  const auto format = parse_table_or_json(o.format);
  io::require_writable_output("--png", o.png);  // before the sweep, not after it
  const auto levels = parse_distinct_number_list("--particles-per-feed", o.levels);
  require_in_open_range("--tolerance-pct", o.tolerance_pct, 0, 100);  // the core's is a fraction
  // With realisations, --threads is the number of runs at once (one OpenMP thread each), as in
  // `study characterisation`; one realisation keeps it as the run's OpenMP threads.
  study::ConvergenceEnsemble ensemble;
  ensemble.realisations = o.realisations;
  if (o.realisations > 1) ensemble.threads = o.spec.threads;
  const auto t = study::run_convergence(
      apply_solver_flag(o.spec, o.solver), levels, o.tolerance_pct / 100, {},
      [](const study::ConvergenceRow& r) {
        char buf[200];
        std::snprintf(buf, sizeof buf, "ppf %.1f %s %.1f s Fc %.2f Ft %.2f hc %.2f (%d realisation%s)",
                      r.particles_per_feed, r.ok ? "ok" : "FAILED", r.wall_s, r.fc_n_per_mm, r.ft_n_per_mm,
                      r.chip_thickness_um, r.realisations, r.realisations == 1 ? "" : "s");
        print_progress("convergence", buf);
      },
      ensemble);
  if (!o.png.empty()) study::write_convergence_png(o.png, t);
  std::cout << (format == OutputFormat::kJson ? study::convergence_table_json(t) + "\n"
                                              : study::convergence_table_text(t));
}

// ---- stability ----
struct StabilityOptions {
  int cases = 200, max_steps = 800;
  double travel_feeds = 3, tool_backstop_dx = 0, penetration_stop_dx = 0;
  unsigned long long seed = 1;
  std::string out, format = "table", solver, material, tool_thermal = "sink";
  bool defaults_only = false;
};

// The --solver keys on every case; in the matrix the case's own CFL and correction switch are
// axes of the matrix, so they win over the flag (the defaults-only subset takes every key).
std::vector<sph::OrthogonalSpec> with_solver_flag(std::vector<sph::OrthogonalSpec> specs, const std::string& solver,
                                                  bool keep_matrix_axes) {
  for (auto& s : specs) {
    const auto matrix = s.solver;
    s = apply_solver_flag(s, solver);
    if (!keep_matrix_axes) continue;
    s.solver.cfl = matrix.cfl;
    s.solver.renormalise = matrix.renormalise;
    s.solver.renormalise_momentum = matrix.renormalise_momentum;
  }
  return specs;
}

void run_stability_command(const StabilityOptions& o) {
  const auto format = parse_table_or_json(o.format);
  io::require_writable_output("--out", o.out);
  {  // every --solver value is checked, also those the matrix's own cfl and renormalise override
    auto probe = apply_solver_flag(study::default_settings_cases(1).front(), o.solver);
    probe.max_steps = 1'000'000'000'000L;  // a case stops at its own step cap
    sph::validate(probe);
  }
  study::StabilityRunOptions ro;
  ro.max_steps = o.max_steps;
  ro.travel_feeds = o.travel_feeds;
  auto specs = with_solver_flag(
      o.defaults_only ? study::default_settings_cases(o.cases) : study::stability_matrix(o.cases, o.seed), o.solver,
      !o.defaults_only);
  if (!o.material.empty()) {
    try {
      (void)sph::find_material(o.material);
    } catch (const NotFound& e) {
      throw InvalidArgument("--material", e.what());
    }
    // One law for every case: the matrix's other axes stay as drawn (a law outside shared/reference
    // §1, such as Ti6Al4V-TANH, is not among the matrix's own materials).
    for (auto& s : specs) s.material_name = o.material;
  }
  for (auto& s : specs)
    if (s.contact == "particles") {
      s.tool_backstop_dx = o.tool_backstop_dx, s.penetration_stop_dx = o.penetration_stop_dx;
      s.tool_thermal = o.tool_thermal;
    }
  const auto outcomes = study::run_stability_matrix(specs, ro, [&](int i, const study::StabilityOutcome& c) {
    char buf[256];
    std::snprintf(buf, sizeof buf, "%d/%zu %s %s v=%.3g feed=%.0f ppf=%.0f cfl=%.2f %s: %s, %ld steps, %.2f dx, imb %.3f",
                  i + 1, specs.size(), c.spec.material_name.c_str(), c.spec.contact.c_str(), c.spec.speed_m_per_s,
                  c.spec.feed_um, c.spec.particles_per_feed, c.spec.solver.cfl,
                  c.spec.solver.renormalise ? "corr" : "nocorr", study::to_string(c.verdict).c_str(), c.steps,
                  c.travel_dx, c.energy_imbalance);
    print_progress("stability", buf);
  });
  const std::string failed = study::failed_cases_json(outcomes);
  if (!o.out.empty()) {
    std::ofstream f(o.out);
    if (!(f << failed << "\n")) throw std::runtime_error("cannot write " + o.out);
  }
  if (format == OutputFormat::kJson) {
    const auto s = study::summarize(outcomes);
    std::printf("{\"cases\": %d, \"finished\": %d, \"non_finite\": %d, \"blown_up\": %d, "
                "\"median_energy_imbalance\": %.6g, \"max_energy_imbalance\": %.6g, \"failed\": %s}\n",
                s.cases, s.finished, s.non_finite, s.blown_up, s.median_energy_imbalance, s.max_energy_imbalance,
                failed.c_str());
  } else {
    std::cout << study::stability_summary_text(outcomes);
  }
}

// ---- milling convergence ----
struct MillingConvergenceOptions {
  std::string cells = "0.16,0.08,0.04,0.02,0.01", steps = "4,2,1,0.5", elements = "0.1,0.05,0.02", png, format = "table";
  double slope_deg = 0;
};

void run_milling_convergence_command(const MillingConvergenceOptions& o) {
  const auto format = parse_table_or_json(o.format);
  io::require_writable_output("--png", o.png);
  auto base = study::reference_milling_request();
  base.slope_deg = o.slope_deg;
  const auto cells = parse_distinct_number_list("--cells-mm", o.cells);
  const auto steps = parse_distinct_number_list("--angle-steps-deg", o.steps);
  const auto elements =
      o.elements.empty() ? std::vector<double>{} : parse_distinct_number_list("--elements-mm", o.elements);
  const auto rows = study::run_milling_convergence(base, cells, steps, elements);
  if (!o.png.empty()) study::write_milling_convergence_png(o.png, rows, cells.size(), steps.size());
  std::cout << (format == OutputFormat::kJson ? study::milling_convergence_json(rows) + "\n"
                                              : study::milling_convergence_text(rows));
}

// ---- skips and characterisation ----
struct SkipsOptions {
  sph::OrthogonalSpec spec;
};

struct CharacterisationOptions {
  sph::OrthogonalSpec spec = [] {
    auto s = study::seed_characterisation_spec();
    s.particles_per_feed = study::kCharacterisationParticlesPerFeed;
    return s;
  }();
  std::string feeds = "50,200,250", solver, format = "table", fit_forces = "total", plot;
  int realisations = study::kCharacterisationRealisations, threads = 0;
};

void run_characterisation_command(const CharacterisationOptions& o) {
  const auto format = parse_table_or_json(o.format);
  io::require_writable_output("--plot", o.plot);
  study::CharacterisationOptions co;
  co.realisations = o.realisations;
  co.threads = o.threads;
  co.fit_forces = o.fit_forces;
  // One line per finished run: concurrent runs report only when done, so lines never interleave.
  co.on_run = [](const study::CharacterisationRun& r, std::size_t done, std::size_t total) {
    char buf[200];
    std::snprintf(buf, sizeof buf, "run %zu/%zu: feed %.0f um realisation %d: %.1f CPU s, Fc %.2f Ft %.2f hc %.2f",
                  done, total, r.feed_um, r.realisation, r.cpu_s, r.result.fc_n_per_mm, r.result.ft_n_per_mm,
                  r.result.chip_thickness_um);
    print_progress("characterisation", buf);
  };
  const auto t = study::time_characterisation(apply_solver_flag(o.spec, o.solver),
                                              parse_distinct_number_list("--feeds-um", o.feeds), {}, co);
  std::cout << (format == OutputFormat::kJson ? study::characterisation_json(t) + "\n"
                                              : study::characterisation_text(t));
  if (o.plot.empty()) return;
  FitPlotData d;  // the points the lines were fitted to: each feed's mean over its realisations
  char label[160];
  std::snprintf(label, sizeof label, "%s, ppf %.3g, %d run(s) per feed, %s forces",
                o.spec.material_name.empty() ? "custom law" : o.spec.material_name.c_str(),
                o.spec.particles_per_feed, t.realisations, t.fit_forces.c_str());
  d.title = label;
  d.points = t.realisations > 1 ? "feed means" : "runs";
  for (const auto& f : t.feeds) {
    d.feed_um.push_back(f.feed_um);
    d.fc_n_per_mm.push_back(f.fc_n_per_mm.mean);
    d.ft_n_per_mm.push_back(f.ft_n_per_mm.mean);
  }
  d.kte_n_per_mm = t.fit.kte_n_per_mm, d.ktc_n_per_mm2 = t.fit.ktc_n_per_mm2;
  d.kre_n_per_mm = t.fit.kre_n_per_mm, d.kfc_n_per_mm2 = t.fit.kfc_n_per_mm2;
  write_fit_plot_png(o.plot, d);
  if (format == OutputFormat::kTable) std::printf("  plot     %s\n", o.plot.c_str());
}

void setup_study(CLI::App& app) {
  auto* group = app.add_subcommand("study", "run time against error, stability matrix, scene economy");
  group->require_subcommand(1);

  auto c = std::make_shared<ConvergenceOptions>();
  auto* conv = group->add_subcommand("convergence", "orthogonal run at several resolutions, Richardson error");
  add_cut_flags(conv, c->spec, true);
  conv->add_option("--particles-per-feed", c->levels, "resolutions to run")->capture_default_str();
  conv->add_option("--tolerance-pct", c->tolerance_pct, "error target for the recommendation (%)")->capture_default_str();
  conv->add_option("--realisations", c->realisations,
                   "runs per level, [1, 1000] (seeded lattice jitter): mean +- standard error; with >= 2, "
                   "--threads is the "
                   "number of runs at once, one OpenMP thread each")
      ->capture_default_str();
  conv->add_option("--realisation-seed", c->spec.realisation_seed, "seed of the first realisation, [0, 2147483647] (0 = unperturbed)")
      ->capture_default_str();
  conv->add_option("--solver", c->solver, "as in `sphcut orthogonal run`: " + solver_flag_help());
  conv->add_option("--png", c->png, "PNG of error against run time");
  conv->add_option("--format", c->format, "table | json")->capture_default_str();
  conv->callback([c, conv]() {
    with_study_flag_names([&] { run_convergence_command(*c); }, own_solver_flags(conv, c->solver));
  });

  auto s = std::make_shared<StabilityOptions>();
  auto* stab = group->add_subcommand("stability", "matrix of short stress cases: finished / non-finite / blown-up");
  stab->add_option("--cases", s->cases, "number of cases, [1, 100000] ([1, 1000] with --defaults-only)")
      ->capture_default_str();
  auto* seed =
      stab->add_option("--seed", s->seed,
                       "matrix seed, an integer in [0, 18446744073709551615] (the same seed draws the "
                       "same cases)")
          ->capture_default_str();
  add_whole_number_flag(stab, "--max-steps", 10, 1e7, "step cap per case, an integer in [10, 1e7] (default 800)",
                        [s](long n) { s->max_steps = int(n); });
  stab->add_option("--tool-backstop-dx", s->tool_backstop_dx,
                   "on every particle-contact case: push out particles deeper than this many dx inside the tool "
                   "(0 = off)")
      ->capture_default_str();
  stab->add_option("--penetration-stop-dx", s->penetration_stop_dx,
                   "on every particle-contact case: particles deeper than this many dx inside the tool cannot move "
                   "further in (0 = off)")
      ->capture_default_str();
  stab->add_option("--tool-thermal", s->tool_thermal,
                   std::string("on every particle-contact case: ") + kToolThermalHelp)
      ->capture_default_str();
  stab->add_option("--travel-feeds", s->travel_feeds,
                   "tool travel per case, in feeds (0, 100] (the step cap still applies)")
      ->capture_default_str();
  stab->add_flag("--defaults-only", s->defaults_only,
                 "cases at default solver settings only (a fixed list: no --seed)")
      ->excludes(seed);
  stab->add_option("--material", s->material,
                   "run every case on this library law instead of the matrix's reference laws (e.g. Ti6Al4V-TANH)");
  stab->add_option("--solver", s->solver,
                   solver_flag_help() + "; applied to every case (in the matrix, the case's cfl and renormalise win)");
  stab->add_option("--out", s->out, "JSON file of the failed cases with their full spec");
  stab->add_option("--format", s->format, "table | json")->capture_default_str();
  stab->callback([s]() { with_study_flag_names([&] { run_stability_command(*s); }); });

  auto m = std::make_shared<MillingConvergenceOptions>();
  auto* mc = group->add_subcommand("milling-convergence", "Z-map cell size and angle step vs the analytic model");
  mc->add_option("--cells-mm", m->cells, "Z-map cell sizes (mm)")->capture_default_str();
  mc->add_option("--angle-steps-deg", m->steps, "rotation steps (deg)")->capture_default_str();
  mc->add_option("--elements-mm", m->elements, "edge element lengths (mm), same in both models")->capture_default_str();
  mc->add_option("--slope-deg", m->slope_deg, "surface inclination (deg)")->capture_default_str();
  mc->add_option("--png", m->png, "PNG of error against time per revolution");
  mc->add_option("--format", m->format, "table | json")->capture_default_str();
  mc->callback([m]() {
    // The study's request is the reference one: of the climb rule's depth and slope, only the
    // slope is a flag here.
    with_study_flag_names([&] { run_milling_convergence_command(*m); },
                          {{"zmap_cell_mm", "--cells-mm"},
                           {"angle_step_deg", "--angle-steps-deg"},
                           {"edge_element_mm", "--elements-mm"},
                           {"axial_depth_mm + |tan(slope_deg)| R0", "--slope-deg"}});
  });

  auto k = std::make_shared<SkipsOptions>();
  k->spec.particles_per_feed = 4;
  auto* sk = group->add_subcommand("skips", "saving and effect of each scene economy option");
  add_cut_flags(sk, k->spec, true);
  sk->add_option("--particles-per-feed", k->spec.particles_per_feed, "resolution")->capture_default_str();
  sk->callback([k, sk]() {
    with_study_flag_names(
        [&] {
          auto variants = study::run_skip_study(study::default_skip_variants(k->spec));
          std::cout << study::skip_study_text(variants);
        },
        own_solver_flags(sk, ""));
  });

  auto h = std::make_shared<CharacterisationOptions>();
  auto* ch = group->add_subcommand("characterisation", "time a full orthogonal characterisation (runs + fit)");
  add_cut_flags(ch, h->spec, false, false, /*feed_flag=*/false);  // --feeds-um instead
  ch->add_option("--particles-per-feed", h->spec.particles_per_feed, "resolution")->capture_default_str();
  ch->add_option("--feeds-um", h->feeds, "feeds to run (um), each in [1, 5000], at least two distinct")
      ->capture_default_str();
  ch->add_option("--realisations", h->realisations,
                 "runs per feed, [1, 1000] (seeded lattice jitter; mean +- standard error across them)")
      ->capture_default_str();
  ch->add_option("--realisation-seed", h->spec.realisation_seed, "seed of the first realisation, [0, 2147483647] (0 = unperturbed)")
      ->capture_default_str();
  ch->add_option("--threads", h->threads,
                 "runs at once, one OpenMP thread each, [0, 256] (0 = the core count)")
      ->capture_default_str();
  ch->add_option("--solver", h->solver, "as in `sphcut orthogonal run`: " + solver_flag_help());
  ch->add_option("--fit-forces", h->fit_forces,
                 "total | chip: fit the tool's forces, or the chip's (rake face + cutting edge, the flank's "
                 "rubbing left out)")
      ->capture_default_str();
  ch->add_option("--format", h->format, "table | json")->capture_default_str();
  ch->add_option("--plot", h->plot, "PNG of the forces against h with the fitted lines (seed Fig. 13)");
  ch->callback([h, ch]() {
    auto renamed = own_solver_flags(ch, h->solver);
    renamed["feed_um"] = renamed["feeds_um"] = "--feeds-um";
    with_study_flag_names([&] { run_characterisation_command(*h); }, renamed);
  });
}

CommandRegistrar reg{"study", setup_study};

}  // namespace
}  // namespace sphcut::cli
