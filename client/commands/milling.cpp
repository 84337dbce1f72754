// `sphcut milling predict`: forces on a ball, flat or bull-nose end mill over one revolution,
// from constant coefficients or orthogonal parameters (oblique transform per helix angle).
//   sphcut milling predict --cutter ball --diameter-mm 8 --flutes 2 --helix-deg 30
//     --feed-per-tooth-mm 0.15 --axial-depth-mm 2 --slope-deg 15
//     --orthogonal
//     "shear_stress_mpa=375,shear_angle_deg=33.7,friction_angle_deg=38.7,rake_deg=0,kte=15,kre=29,kae=0"
//     --model zmap --format table --plot milling.png
#include <CLI/CLI.hpp>
#include <algorithm>
#include <iostream>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "client/command_registry.hpp"
#include "client/commands/milling_flag_errors.hpp"
#include "client/commands/milling_io.hpp"
#include "client/flag_name.hpp"
#include "core/common/error.hpp"
#include "core/io/output_path.hpp"
#ifdef SPHCUT_HAVE_REMOTE
#include "client/remote/milling_remote.hpp"
#endif

namespace sphcut::cli {
namespace {

#ifdef SPHCUT_HAVE_REMOTE
// --material: coefficients from the service's cached set (in-process store, or --server).
struct CachedCoefficientFlags {
  SessionOptions session;
  std::string material;
  double rake_deg = 0, edge_radius_um = 20;
  // The flags that act only through --material, with what each does there.
  std::vector<std::pair<const CLI::Option*, std::string>> for_material_only;
};

// Without --material nothing is looked up: the prediction runs here from the numbers given, and a
// flag that selects a cached set or the service to ask would be ignored unsaid.
void refuse_flags_for_material_only(const CachedCoefficientFlags& f) {
  for (const auto& [option, what] : f.for_material_only)
    if (option->count() > 0)
      throw sphcut::InvalidArgument(option->get_name(),
                                    "applies with --material only (" + what +
                                        "); --coefficients and --orthogonal are predicted in this process");
}

// The service's fields as this command's flags: the edge a set is looked up by is --rake-deg and
// --edge-radius-um, the material --material, the cut's fields and rules their own flags. Others
// are left as they came (the session's "--data-dir" or "SPHCUT_DATA_DIR").
std::string service_field_to_flag(const std::string& field) {
  if (field.rfind("edge.", 0) == 0) return dashed_flag(field.substr(5));
  if (field == "material_name") return "--material";
  const bool cut_field =
      std::find(kMillingFields.begin(), kMillingFields.end(), field) != kMillingFields.end();
  if (cut_field || field.find(' ') != std::string::npos) return field_to_flag(field, kMillingFields);
  return field;
}

ServicePrediction predict_from_cache(const CachedCoefficientFlags& f,
                                     const milling::MillingRequest& request) {
  try {
    return predict_with_cached_coefficients(f.session, f.material, f.rake_deg, f.edge_radius_um, request);
  } catch (const sphcut::InvalidArgument& e) {
    throw sphcut::InvalidArgument(service_field_to_flag(e.field()),
                                  fields_to_flags(e.message(), kMillingFields));
  } catch (const FailedPrecondition& e) {
    // PredictForces without characterize_if_missing (which this command never sets) fails its
    // precondition when no set is cached: say what to run here, not which API field to set. Any
    // other precondition a server states is passed on as it is.
    if (std::string(e.what()).rfind("no coefficient set", 0) != 0) throw;
    std::string same;  // the service or store this command asked
    if (!f.session.server.empty()) same += " --server " + f.session.server;
    if (!f.session.data_dir.empty()) same += " --data-dir " + f.session.data_dir;
    throw FailedPrecondition("no coefficient set cached for --material " + f.material + ", --rake-deg " +
                             format_number(f.rake_deg) + ", --edge-radius-um " + format_number(f.edge_radius_um) +
                             ": characterise it first with `sphcut characterize --material " + f.material +
                             " --rake-deg " + format_number(f.rake_deg) + " --edge-radius-um " +
                             format_number(f.edge_radius_um) + same +
                             "` (see sphcut characterize --help for its feeds and speed)");
  }
}
#endif

void run_milling_predict(const MillingOptions& options, const std::shared_ptr<void>& cached_flags) {
  MillingOptions o = options;
  const OutputFormat format = parse_format(o.format);
  io::require_writable_output("--plot", o.plot);
  milling::MillingPrediction prediction;
  milling::MillingRequest request;
#ifdef SPHCUT_HAVE_REMOTE
  const auto& cached = *std::static_pointer_cast<CachedCoefficientFlags>(cached_flags);
  if (cached.material.empty()) refuse_flags_for_material_only(cached);
  if (!cached.material.empty()) {
    if (!o.orthogonal.empty() || !o.coefficients.empty())  // they would be replaced by the cached set unread
      throw sphcut::InvalidArgument(o.orthogonal.empty() ? "--coefficients" : "--orthogonal",
                            "give the coefficients or --material (its cached SPH-derived set), not both");
    // The edge the set is looked up by, checked as the service checks it, before the store is opened.
    require_in_open_range("--rake-deg", cached.rake_deg, -45, 45);
    require_in_range("--edge-radius-um", cached.edge_radius_um, 0, 1000);
    // placeholder: validated cut, set replaced below
    o.orthogonal = "shear_stress_mpa=1,shear_angle_deg=30,friction_angle_deg=30,rake_deg=0,kte=0,kre=0,kae=0";
    request = to_milling_request(o);
    ServicePrediction sp = predict_from_cache(cached, request);
    request.coefficients = sp.coefficients;
    prediction = std::move(sp.prediction);
    if (format == OutputFormat::kTable) std::cout << "  cached   " << sp.coefficient_set << "\n";
  } else
#endif
  {
    request = to_milling_request(o);
    prediction = milling::predict_milling_forces(request);
  }
  print_prediction(prediction, request, format, std::cout);
  if (!o.plot.empty()) {
    write_prediction_plot(o.plot, prediction, request);
    if (format == OutputFormat::kTable) std::cout << "  plot     " << o.plot << "\n";
  }
}

void setup_milling(CLI::App& app) {
  auto* cmd =
      app.add_subcommand("milling", "3D milling force prediction (mechanistic model, analytic or Z-map)");
  cmd->require_subcommand(1);
  auto options = std::make_shared<MillingOptions>();
  auto* predict = cmd->add_subcommand("predict", "forces, torque and power over one revolution");
  add_milling_options(predict, *options);
  std::shared_ptr<void> cached;
#ifdef SPHCUT_HAVE_REMOTE
  auto flags = std::make_shared<CachedCoefficientFlags>();
  add_session_options(predict, flags->session);
  predict->add_option("--material", flags->material,
                      "use the cached SPH-derived coefficients of this material (see sphcut characterize)");
  auto* rake = predict
                   ->add_option("--rake-deg", flags->rake_deg,
                                "rake angle of the cached set, deg, in (-45, 45) (with --material only)")
                   ->capture_default_str();
  auto* edge = predict
                   ->add_option("--edge-radius-um", flags->edge_radius_um,
                                "edge radius of the cached set, um, in [0, 1000] (with --material only)")
                   ->capture_default_str();
  flags->for_material_only = {{rake, "the rake of the cached set to look up; --orthogonal has its rake_deg"},
                              {edge, "the edge radius of the cached set to look up"},
                              {predict->get_option("--server"), "the service whose cached set is used"},
                              {predict->get_option("--data-dir"), "the store whose cached set is used"}};
  cached = flags;
#endif
  predict->callback([options, cached] { run_milling_predict(*options, cached); });
}

const CommandRegistrar reg{"milling", setup_milling};

}  // namespace
}  // namespace sphcut::cli
