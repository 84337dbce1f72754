// `sphcut characterize`: SPH orthogonal runs over several feeds, then the coefficient fit; the
// set is cached by a hash of everything that determines it, so a repeat answers at once.
//   sphcut characterize --material AA7075-T6 --rake-deg 0 --edge-radius-um 20 --feeds-um 50,200,250
//   sphcut characterize ... --server localhost:50051 --detach
#ifdef SPHCUT_HAVE_REMOTE
#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <memory>

#include "client/cli_support.hpp"
#include "client/command_registry.hpp"
#include "client/commands/cut_flags.hpp"
#include "client/fit_plot.hpp"
#include "client/remote/printing.hpp"
#include "client/remote/session.hpp"
#include "core/common/error.hpp"
#include "core/io/output_path.hpp"
#include "core/study/characterisation.hpp"

namespace sphcut::cli {
namespace {

struct CharacterizeOptions {
  SessionOptions session;
  CutFlags cut;
  std::string feeds_um = "50,200,250", request_id, format = "table", plot;
  bool detach = false;
  int realisations = study::kCharacterisationRealisations;  // one run per feed is one chaotic sample
};

void run_characterize(const CharacterizeOptions& o) {
  const auto start = std::chrono::steady_clock::now();
  const bool json = parse_table_or_json(o.format) == OutputFormat::kJson;
  require_in_range("--realisations", o.realisations, 1, 1000);  // the API's 0 (= 1) is not a CLI value
  if (o.detach && !o.plot.empty())
    throw InvalidArgument("--plot", "needs the fitted set: not with --detach (the job is still running)");
  io::require_writable_output("--plot", o.plot);
  v1::CharacterizeRequest req;  // the flags read before a store is opened or a server asked
  *req.mutable_spec() = to_characterize_spec(o.cut, parse_distinct_number_list("--feeds-um", o.feeds_um));
  req.mutable_spec()->set_realisations(o.realisations);
  req.set_request_id(o.request_id);
  Session session(o.session);
  v1::Job job;
  with_cut_flag_names([&] { check(session.coefficients().Characterize(make_context().get(), req, &job)); },
                      /*feeds_list=*/true);
  if (!o.detach && job.state() != v1::JOB_STATE_SUCCEEDED) job = watch_job(session, job.name());
  print_job(job, json);
  if (!o.plot.empty() && job.has_coefficient_set()) {
    const v1::CoefficientSet& set = job.coefficient_set();
    FitPlotData d;
    char title[200];
    std::snprintf(title, sizeof title, "%s, rake %.3g°, edge radius %.3g µm, %.3g m/s",
                  set.material_name().c_str(), set.edge().rake_deg(), set.edge().edge_radius_um(),
                  set.speed_m_per_s());
    d.title = title;
    for (const auto& run : set.samples()) {
      d.feed_um.push_back(run.feed_um());
      d.fc_n_per_mm.push_back(run.fc_n_per_mm());
      d.ft_n_per_mm.push_back(run.ft_n_per_mm());
    }
    d.kte_n_per_mm = set.kte_n_per_mm(), d.ktc_n_per_mm2 = set.ktc_n_per_mm2();
    d.kre_n_per_mm = set.kre_n_per_mm(), d.kfc_n_per_mm2 = set.kfc_n_per_mm2();
    write_fit_plot_png(o.plot, d);
    if (!json) std::printf("  plot     %s\n", o.plot.c_str());
  }
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!json) std::printf("characterisation: %.1f s wall\n", wall_s);
}

void setup_characterize(CLI::App& app) {
  auto o = std::make_shared<CharacterizeOptions>();
  auto* cmd = app.add_subcommand("characterize", "SPH sweep over feeds + fit -> cached cutting coefficients");
  add_session_options(cmd, o->session);
  add_cut_flags(cmd, o->cut);
  cmd->get_option("--particles-per-feed")
      ->description("SPH resolution across the feed, [2, 40] (0 = 9, a characterisation's default)");
  cmd->add_option("--feeds-um", o->feeds_um,
                  "uncut chip thicknesses, um, each in [1, 5000], at least two distinct")
      ->capture_default_str();
  cmd->add_option("--realisations", o->realisations,
                  "runs per feed (seeded lattice jitter); the fit is on the mean forces, with the "
                  "coefficients' standard error over the realisations, [1, 1000]")
      ->capture_default_str();
  cmd->add_option("--request-id", o->request_id, "idempotency key");
  cmd->add_flag("--detach", o->detach, "return the job at once instead of following it");
  cmd->add_option("--format", o->format, "table | json")->capture_default_str();
  cmd->add_option("--plot", o->plot,
                  "PNG of the runs' forces against h with the fitted lines (seed Fig. 13)");
  cmd->callback([o] { run_characterize(*o); });
}

const CommandRegistrar reg{"characterize", setup_characterize};

}  // namespace
}  // namespace sphcut::cli
#endif  // SPHCUT_HAVE_REMOTE
