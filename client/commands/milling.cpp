// `sphcut milling predict`: forces on a ball, flat or bull-nose end mill over one revolution,
// from constant coefficients or orthogonal parameters (oblique transform per helix angle).
//   sphcut milling predict --cutter ball --diameter-mm 8 --flutes 2 --helix-deg 30
//     --feed-per-tooth-mm 0.15 --axial-depth-mm 2 --slope-deg 15
//     --orthogonal
//     "shear_stress_mpa=375,shear_angle_deg=33.7,friction_angle_deg=38.7,rake_deg=0,kte=15,kre=29,kae=0"
//     --model zmap --format table --plot milling.png
#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>

#include "client/command_registry.hpp"
#include "client/commands/milling_io.hpp"
#include "core/common/error.hpp"
#include "core/io/output_path.hpp"
#ifdef SPHCUT_HAVE_REMOTE
#include "client/remote/milling_remote.hpp"
#endif

namespace sphcut::cli {
namespace {

#ifdef SPHCUT_HAVE_REMOTE
// --material: coefficients from the service's cache (in-process store, or --server).
struct CachedCoefficientFlags {
  SessionOptions session;
  std::string material;
  double rake_deg = 0, edge_radius_um = 20;
};
#endif

void run_milling_predict(const MillingOptions& options, const std::shared_ptr<void>& cached_flags) {
  MillingOptions o = options;
  const OutputFormat format = parse_format(o.format);
  io::require_writable_output("--plot", o.plot);
  milling::MillingPrediction prediction;
  milling::MillingRequest request;
#ifdef SPHCUT_HAVE_REMOTE
  const auto& cached = *std::static_pointer_cast<CachedCoefficientFlags>(cached_flags);
  if (!cached.material.empty()) {
    if (!o.orthogonal.empty() || !o.coefficients.empty())  // they would be replaced by the cached set unread
      throw sphcut::InvalidArgument(o.orthogonal.empty() ? "--coefficients" : "--orthogonal",
                            "give the coefficients or --material (its cached SPH-derived set), not both");
    // placeholder: validated cut, set replaced below
    o.orthogonal = "shear_stress_mpa=1,shear_angle_deg=30,friction_angle_deg=30,rake_deg=0,kte=0,kre=0,kae=0";
    request = to_milling_request(o);
    ServicePrediction sp = predict_with_cached_coefficients(cached.session, cached.material, cached.rake_deg,
                                                            cached.edge_radius_um, request);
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
  predict->add_option("--rake-deg", flags->rake_deg, "rake angle of the cached set, deg")->capture_default_str();
  predict->add_option("--edge-radius-um", flags->edge_radius_um, "edge radius of the cached set, um")
      ->capture_default_str();
  cached = flags;
#endif
  predict->callback([options, cached] { run_milling_predict(*options, cached); });
}

const CommandRegistrar reg{"milling", setup_milling};

}  // namespace
}  // namespace sphcut::cli
