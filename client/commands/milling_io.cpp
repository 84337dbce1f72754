#include "client/commands/milling_io.hpp"

#include <cmath>
#include <cstdio>

#include "client/commands/milling_flag_errors.hpp"
#include "core/common/error.hpp"
#include "core/io/plot.hpp"

namespace sphcut::cli {

void add_milling_options(CLI::App* cmd, MillingOptions& o) {
  cmd->add_option("--cutter", o.cutter, "ball | flat | bull")->required();
  cmd->add_option("--diameter-mm", o.diameter_mm, "cutter diameter D = 2 R0, in [0.001, 1000]")->required();
  cmd->add_option("--flutes", o.flutes, "number of flutes, in [1, 16]")->required();
  cmd->add_option("--helix-deg", o.helix_deg, "helix angle i0, in [0, 70]")->required();
  cmd->add_option("--corner-radius-mm", o.corner_radius_mm, "bull nose corner radius, in (0, D/2)");
  cmd->add_option("--flute-length-mm", o.flute_length_mm,
                  "cutting length from the tip, in [0.001, 100 D]; 0 (the default) = D");
  cmd->add_option("--feed-per-tooth-mm", o.feed_per_tooth_mm, "feed per tooth c, in [1e-06, D/4]")
      ->required();
  cmd->add_option("--axial-depth-mm", o.axial_depth_mm,
                  "axial depth ap, in [1e-06, flute length]; with the slope, ap + |tan(slope)| D/2 "
                  "must be <= the flute length (and <= D/2 with --model zmap)")
      ->required();
  cmd->add_option("--radial-depth-mm", o.radial_depth_mm, "radial depth AE, in [0, D]; 0 = full slot")
      ->capture_default_str();
  cmd->add_option("--milling", o.milling, "up | down (side of the stock when AE < D)")->capture_default_str();
  cmd->add_option("--spindle-rpm", o.spindle_rpm, "spindle speed (for power), in (0, 1000000]")
      ->capture_default_str();
  cmd->add_option("--slope-deg", o.slope_deg,
                  "surface and path inclination, in (-45, 45): > 0 up-hill, < 0 down-hill")
      ->capture_default_str();
  auto* k =
      cmd->add_option("--coefficients", o.coefficients,
                      "constant \"ktc=..,krc=..,kac=..,kte=..,kre=..,kae=..\": ktc in [0, 1000000], "
                      "krc, kac in [-1000000, 1000000] (N/mm^2); kte, kre, kae in [-100000, 100000] (N/mm)");
  auto* orth = cmd->add_option(
      "--orthogonal", o.orthogonal,
      "\"shear_stress_mpa=..,shear_angle_deg=..,friction_angle_deg=..,rake_deg=..,kte=..,kre=..,kae=..\": "
      "shear_stress_mpa in (0, 100000], shear_angle_deg in (0, 90), friction_angle_deg in [0, 89], rake_deg "
      "in "
      "(-45, 45), shear_angle_deg + friction_angle_deg - rake_deg < 90; kte, kre, kae (N/mm) in [-100000, "
      "100000]; kae may be left out: 0 (orthogonal tests measure no axial edge force)");
  k->excludes(orth);
  cmd->add_option("--model", o.model, "analytic | zmap")->capture_default_str();
  cmd->add_option("--angle-step-deg", o.angle_step_deg, "rotation step, in [0.05, 10]")
      ->capture_default_str();
  cmd->add_option("--zmap-cell-mm", o.zmap_cell_mm,
                  "Z-map cell size, in [0.002, 1]; 0 = R0/200 (--model zmap only)");
  cmd->add_option("--edge-element-mm", o.edge_element_mm,
                  "edge element length, in [0.001, 1]; 0 = model default");
  cmd->add_option("--format", o.format, "table | json | csv")->capture_default_str();
  cmd->add_option("--plot", o.plot, "write Fx, Fy, Fz against angle to this PNG");
}

milling::MillingRequest to_milling_request(const MillingOptions& o) {
  return with_flag_names(
      [&] {
        milling::MillingRequest r;
        r.cutter.type = milling::parse_cutter_type(o.cutter);
        r.cutter.diameter_mm = o.diameter_mm;
        r.cutter.flutes = o.flutes;
        r.cutter.helix_deg = o.helix_deg;
        if (o.corner_radius_mm != 0 && r.cutter.type != milling::CutterType::kBullNose)
          throw InvalidArgument("--corner-radius-mm",
                                "applies to --cutter bull only (a ball's corner is its radius, a "
                                "flat end mill has none)");
        r.cutter.corner_radius_mm = o.corner_radius_mm;
        r.cutter.flute_length_mm = o.flute_length_mm;
        r.feed_per_tooth_mm = o.feed_per_tooth_mm;
        r.axial_depth_mm = o.axial_depth_mm;
        r.radial_depth_mm = o.radial_depth_mm;
        if (o.milling != "up" && o.milling != "down")
          throw InvalidArgument("--milling", "must be up or down, got '" + o.milling + "'");
        r.up_milling = o.milling == "up";
        r.spindle_rpm = o.spindle_rpm;
        r.slope_deg = o.slope_deg;
        r.model = milling::parse_model(o.model);
        // The only Z-map-only flag (--edge-element-mm sets both models' edge elements).
        if (r.model == milling::MillingModel::kAnalytic && o.zmap_cell_mm != 0)
          throw InvalidArgument("--zmap-cell-mm",
                                "applies to --model zmap only (the analytic prediction has no Z-map)");
        r.angle_step_deg = o.angle_step_deg;
        r.zmap_cell_mm = o.zmap_cell_mm;
        r.edge_element_mm = o.edge_element_mm;
        if (o.coefficients.empty() == o.orthogonal.empty())
          throw InvalidArgument("--coefficients", "give exactly one of --coefficients or --orthogonal");
        if (!o.coefficients.empty()) {
          const std::string f = "--coefficients";
          const auto kv = parse_key_values(f, o.coefficients, "ktc,krc,kac,kte,kre,kae");
          r.coefficients = coeff::CoefficientModel::constant(
              {require_key(kv, f, "ktc"), require_key(kv, f, "krc"), require_key(kv, f, "kac"),
               require_key(kv, f, "kte"), require_key(kv, f, "kre"), require_key(kv, f, "kae")});
        } else {
          const std::string f = "--orthogonal";
          const auto kv = parse_key_values(
              f, o.orthogonal, "shear_stress_mpa,shear_angle_deg,friction_angle_deg,rake_deg,kte,kre,kae");
          const auto get_or_zero = [&](const char* key) { return kv.count(key) ? kv.at(key) : 0.0; };
          r.coefficients = coeff::CoefficientModel::from_orthogonal(
              {require_key(kv, f, "shear_stress_mpa"), require_key(kv, f, "shear_angle_deg"),
               require_key(kv, f, "friction_angle_deg"), require_key(kv, f, "rake_deg")},
              {require_key(kv, f, "kte"), require_key(kv, f, "kre"), get_or_zero("kae")});
        }
        milling::validate(r);
        return r;
      },
      kMillingFields);
}

nlohmann::json prediction_to_json(const milling::MillingPrediction& p) {
  auto summary = [](const milling::SeriesSummary& s) {
    return nlohmann::json{{"min", s.min}, {"max", s.max}, {"mean", s.mean}};
  };
  return {{"angle_deg", p.angle_deg},
          {"fx_n", p.fx_n},
          {"fy_n", p.fy_n},
          {"fz_n", p.fz_n},
          {"torque_nm", p.torque_nm},
          {"power_w", p.power_w},
          {"summary",
           {{"fx_n", summary(p.fx)},
            {"fy_n", summary(p.fy)},
            {"fz_n", summary(p.fz)},
            {"torque_nm", summary(p.torque)},
            {"power_w", summary(p.power)}}},
          {"model", p.model},
          {"edge_elements_per_flute", p.edge_elements},
          {"zmap_cell_mm", p.zmap_cell_mm},
          {"elapsed_ms", p.elapsed_ms}};
}

void print_prediction(const milling::MillingPrediction& p, const milling::MillingRequest& r,
                      OutputFormat format, std::ostream& out) {
  char line[256];
  if (format == OutputFormat::kJson) {
    out << prediction_to_json(p).dump() << "\n";
    return;
  }
  if (format == OutputFormat::kCsv) {
    out << "angle_deg,fx_n,fy_n,fz_n,torque_nm,power_w\n";
    for (size_t k = 0; k < p.angle_deg.size(); ++k) {
      std::snprintf(line, sizeof line, "%.6g,%.8g,%.8g,%.8g,%.8g,%.8g\n", p.angle_deg[k], p.fx_n[k],
                    p.fy_n[k], p.fz_n[k], p.torque_nm[k], p.power_w[k]);
      out << line;
    }
    return;
  }
  const auto& c = r.cutter;
  std::snprintf(line, sizeof line, "milling forces on the tool, %s model, %ld edge elements per flute",
                p.model.c_str(), p.edge_elements);
  out << line;
  if (p.model == "zmap") {
    std::snprintf(line, sizeof line, ", Z-map cell %.4g mm", p.zmap_cell_mm);
    out << line;
  }
  out << "\n";
  std::snprintf(line, sizeof line, "  cutter   %s D %.4g mm, %d flutes, helix %.4g deg",
                milling::to_string(c.type).c_str(), c.diameter_mm, c.flutes, c.helix_deg);
  out << line
      << (c.type == milling::CutterType::kBullNose
              ? ", corner radius " + format_number(c.corner_radius_mm) + " mm"
              : "")
      << "\n";
  const bool slot = r.radial_depth_mm <= 0 || r.radial_depth_mm >= c.diameter_mm;
  std::snprintf(
      line, sizeof line, "  cut      c %.4g mm/tooth, ap %.4g mm, %s, slope %.4g deg (%s), %.6g rpm\n",
      r.feed_per_tooth_mm, r.axial_depth_mm,
      slot ? "full slot"
           : (std::string("AE ") + std::to_string(r.radial_depth_mm) + " mm " +
              (r.up_milling ? "up" : "down") + " milling")
                 .c_str(),
      r.slope_deg, r.slope_deg > 0 ? "up-hill" : (r.slope_deg < 0 ? "down-hill" : "flat"), r.spindle_rpm);
  out << line;
  out << "  coeffs   " << r.coefficients.describe() << "\n";
  std::snprintf(line, sizeof line, "  %-12s %12s %12s %12s %14s\n", "series", "min", "max", "mean",
                "at max (deg)");
  out << line;
  auto row = [&](const char* name, const std::vector<double>& v, const milling::SeriesSummary& s) {
    size_t at = 0;
    for (size_t k = 0; k < v.size(); ++k)
      if (v[k] > v[at]) at = k;
    std::snprintf(line, sizeof line, "  %-12s %12.3f %12.3f %12.3f %14.1f\n", name, s.min, s.max, s.mean,
                  v.empty() ? 0.0 : p.angle_deg[at]);
    out << line;
  };
  row("Fx (N)", p.fx_n, p.fx);
  row("Fy (N)", p.fy_n, p.fy);
  row("Fz (N)", p.fz_n, p.fz);
  row("torque (N m)", p.torque_nm, p.torque);
  row("power (W)", p.power_w, p.power);
  double peak = 0;
  for (size_t k = 0; k < p.fx_n.size(); ++k)
    peak = std::max(peak, std::hypot(p.fx_n[k], p.fy_n[k], p.fz_n[k]));
  std::snprintf(line, sizeof line, "  peak |F| %.3f N over %zu angles of %.4g deg; computed in %.3f ms\n",
                peak, p.angle_deg.size(), p.angle_deg.size() > 1 ? p.angle_deg[1] - p.angle_deg[0] : 360.0,
                p.elapsed_ms);
  out << line;
}

void write_prediction_plot(const std::string& path, const milling::MillingPrediction& p,
                           const milling::MillingRequest& r) {
  std::vector<io::PlotSeries> series(3);
  const char* names[] = {"Fx", "Fy", "Fz"};
  const std::vector<double>* values[] = {&p.fx_n, &p.fy_n, &p.fz_n};
  for (int k = 0; k < 3; ++k) {
    series[k].label = names[k];
    series[k].x = p.angle_deg;
    series[k].y = *values[k];
  }
  io::LinePlotOptions options;
  char title[200];
  std::snprintf(title, sizeof title, "%s D%.3g z%d i%.3g°, c %.3g, ap %.3g mm, slope %.3g° (%s)",
                milling::to_string(r.cutter.type).c_str(), r.cutter.diameter_mm, r.cutter.flutes,
                r.cutter.helix_deg, r.feed_per_tooth_mm, r.axial_depth_mm, r.slope_deg, p.model.c_str());
  options.title = title;
  options.x_label = "rotation angle of flute 1 (°)";
  options.x_min = 0;  // one revolution, ticks every quarter turn
  options.x_max = 360;
  options.x_tick_step = 90;
  options.y_label = "force on the tool (N)";
  io::write_line_plot_png(path, series, options);
}

}  // namespace sphcut::cli
