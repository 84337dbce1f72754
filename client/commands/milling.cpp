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

namespace sphcut::cli {
namespace {

void run_milling_predict(const MillingOptions& o) {
  const OutputFormat format = parse_format(o.format);
  const milling::MillingRequest request = to_milling_request(o);
  const milling::MillingPrediction prediction = milling::predict_milling_forces(request);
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
  predict->callback([options] { run_milling_predict(*options); });
}

const CommandRegistrar reg{"milling", setup_milling};

}  // namespace
}  // namespace sphcut::cli
