// `sphcut coefficients oblique|fit`: the orthogonal-to-oblique transform for one helix angle, and
// the cutting-coefficient fit of orthogonal test data (CSV columns h_mm,fc_n,ft_n,hc_mm).
//   sphcut coefficients oblique --shear-stress-mpa 375 --shear-angle-deg 33.7
//     --friction-angle-deg 38.7 --rake-deg 0 --helix-deg 30 --format json
//   sphcut coefficients fit --data tests.csv --width-mm 1 --rake-deg 0 --format json
#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "client/cli_support.hpp"
#include "client/command_registry.hpp"
#include "client/commands/milling_flag_errors.hpp"
#include "client/fit_plot.hpp"
#include "core/coeff/oblique.hpp"
#include "core/coeff/orthogonal_fit.hpp"
#include "core/common/error.hpp"
#include "core/io/csv.hpp"
#include "core/io/json_number.hpp"
#include "core/io/output_path.hpp"

namespace sphcut::cli {
namespace {

struct ObliqueOptions {
  coeff::OrthogonalParameters p{375, 33.7, 38.7, 0};
  double helix_deg = 0;
  std::string format = "table";
};

struct FitOptions {
  std::string data, format = "table", plot;
  double width_mm = 1, rake_deg = 0;
};

void run_oblique(const ObliqueOptions& o) {
  const OutputFormat format = parse_format(o.format);
  const coeff::ObliqueCoefficients k =
      with_flag_names([&] { return coeff::oblique_coefficients(o.p, o.helix_deg); },
                      {"shear_stress_mpa", "shear_angle_deg", "friction_angle_deg", "rake_deg", "helix_deg"});
  if (format == OutputFormat::kJson) {
    nlohmann::json j = {{"ktc_n_per_mm2", k.ktc_n_per_mm2},
                        {"krc_n_per_mm2", k.krc_n_per_mm2},
                        {"kac_n_per_mm2", k.kac_n_per_mm2},
                        {"beta_n_deg", k.beta_n_deg}};
    std::cout << j.dump(2) << "\n";
  } else if (format == OutputFormat::kCsv) {
    std::printf(
        "helix_deg,ktc_n_per_mm2,krc_n_per_mm2,kac_n_per_mm2,beta_n_deg\n%.10g,%.10g,%.10g,%.10g,%.10g\n",
        o.helix_deg, k.ktc_n_per_mm2, k.krc_n_per_mm2, k.kac_n_per_mm2, k.beta_n_deg);
  } else {
    std::printf(
        "oblique coefficients at helix %.4g deg (tau_s %.4g MPa, phi_c %.4g deg, beta_a %.4g deg, rake %.4g "
        "deg)\n",
        o.helix_deg, o.p.shear_stress_mpa, o.p.shear_angle_deg, o.p.friction_angle_deg, o.p.rake_deg);
    std::printf(
        "  Ktc     %10.2f N/mm^2\n  Krc     %10.2f N/mm^2\n  Kac     %10.2f N/mm^2\n  beta_n  %10.3f deg\n",
        k.ktc_n_per_mm2, k.krc_n_per_mm2, k.kac_n_per_mm2, k.beta_n_deg);
  }
}

struct CsvSamples {
  std::vector<coeff::OrthogonalSample> rows;
  std::vector<std::size_t> lines;  ///< each row's line in the file
};

// CSV with a header naming h_mm, fc_n, ft_n, hc_mm (any order, other columns ignored), read by
// the core's CSV reader (quotes, ';' or tab separators, comments, a byte-order mark).
CsvSamples read_samples(const std::string& path) {
  io::CsvTable table;
  try {
    table = io::read_csv(path, {"h_mm", "fc_n", "ft_n", "hc_mm"}, io::OtherColumns::kIgnored);
  } catch (const InvalidArgument& e) {  // its field is the path: the flag's name instead
    throw InvalidArgument("--data", "'" + path + "' " + e.message());
  } catch (const NotFound& e) {
    throw NotFound(std::string("--data: ") + e.what());
  }
  if (table.rows() == 0) throw InvalidArgument("--data", "'" + path + "' has a header but no rows");
  CsvSamples out;
  for (std::size_t r = 0; r < table.rows(); ++r)
    out.rows.push_back({table.column("h_mm")[r], table.column("fc_n")[r], table.column("ft_n")[r],
                        table.column("hc_mm")[r]});
  out.lines = table.row_lines;
  return out;
}

// A row's field of the fit ("data[2].hc_mm", rows from 0) as the CSV it came from: "--data: 'f.csv'
// line 4: column 'hc_mm' must be ...", lines counted as the CSV reader's messages count them.
InvalidArgument csv_row_error(const std::string& path, const std::vector<std::size_t>& lines,
                              const InvalidArgument& e) {
  const std::string& field = e.field();
  const auto close = field.find("].");
  const std::size_t row = std::stoul(field.substr(5, close - 5));
  const std::string column = field.substr(close + 2);
  const std::string where =
      row < lines.size() ? "line " + std::to_string(lines[row]) : "row " + std::to_string(row + 1);
  const std::string what = column == "chip_ratio" ? "the chip ratio h_mm / hc_mm" : "column '" + column + "'";
  return InvalidArgument("--data", "'" + path + "' " + where + ": " + what + " " + e.message());
}

void run_fit(const FitOptions& o) {
  const OutputFormat format = parse_format(o.format);
  io::require_writable_output("--plot", o.plot);
  const auto [samples, lines] = read_samples(o.data);
  coeff::OrthogonalFit f;
  try {
    f = coeff::fit_orthogonal(samples, o.width_mm, o.rake_deg);
  } catch (const InvalidArgument& e) {
    if (e.field().rfind("data[", 0) == 0) throw csv_row_error(o.data, lines, e);  // a row of the CSV
    throw InvalidArgument(field_to_flag(e.field()), e.message());          // "width_mm", "data", ...
  }
  if (format == OutputFormat::kJson) {
    nlohmann::json rows = nlohmann::json::array();
    for (const auto& r : f.rows)
      rows.push_back({{"h_mm", r.h_mm},
                      {"chip_ratio", r.chip_ratio},
                      {"shear_angle_deg", r.shear_angle_deg},
                      {"shear_stress_mpa", r.shear_stress_mpa},
                      {"friction_angle_deg", r.friction_angle_deg}});
    nlohmann::json j = {{"kte_n_per_mm", f.kte_n_per_mm},
                        {"kre_n_per_mm", f.kre_n_per_mm},
                        {"ktc_n_per_mm2", f.ktc_n_per_mm2},
                        {"kfc_n_per_mm2", f.kfc_n_per_mm2},
                        {"kte_stderr", io::finite_or_null(f.kte_stderr)},
                        {"kre_stderr", io::finite_or_null(f.kre_stderr)},
                        {"ktc_stderr", io::finite_or_null(f.ktc_stderr)},
                        {"kfc_stderr", io::finite_or_null(f.kfc_stderr)},
                        {"r2_cutting", f.r2_cutting},
                        {"r2_thrust", f.r2_thrust},
                        {"shear_angle_deg", f.shear_angle_deg},
                        {"shear_stress_mpa", f.shear_stress_mpa},
                        {"friction_angle_deg", f.friction_angle_deg},
                        {"rake_deg", f.rake_deg},
                        {"width_mm", f.width_mm},
                        {"mean_chip_ratio", f.mean_chip_ratio},
                        {"chip_line",
                         {{"intercept_mm", io::finite_or_null(f.chip_line_intercept_mm)},
                          {"chip_ratio", io::finite_or_null(f.chip_line_ratio)},
                          {"shear_angle_deg", io::finite_or_null(f.shear_angle_from_chip_line_deg)},
                          {"shear_stress_mpa", io::finite_or_null(f.shear_stress_from_chip_line_mpa)}}},
                        {"rows", rows}};
    std::cout << j.dump(2) << "\n";
  } else if (format == OutputFormat::kCsv) {
    std::printf("h_mm,chip_ratio,shear_angle_deg,shear_stress_mpa,friction_angle_deg\n");
    for (const auto& r : f.rows)
      std::printf("%.10g,%.10g,%.10g,%.10g,%.10g\n", r.h_mm, r.chip_ratio, r.shear_angle_deg,
                  r.shear_stress_mpa, r.friction_angle_deg);
  } else {
    std::printf("orthogonal fit of %zu rows (width %.4g mm, rake %.4g deg)\n", f.rows.size(), f.width_mm,
                f.rake_deg);
    std::printf("  Fc/b = %.3f + %.2f h   (N/mm, h in mm)  R^2 %.5f\n", f.kte_n_per_mm, f.ktc_n_per_mm2,
                f.r2_cutting);
    std::printf("  Ft/b = %.3f + %.2f h   (N/mm, h in mm)  R^2 %.5f\n", f.kre_n_per_mm, f.kfc_n_per_mm2,
                f.r2_thrust);
    if (std::isfinite(f.ktc_stderr))
      std::printf("  stderr: Kte %.3g  Ktc %.3g  Kre %.3g  Kfc %.3g\n", f.kte_stderr, f.ktc_stderr,
                  f.kre_stderr, f.kfc_stderr);
    else  // a line through two points leaves no degree of freedom for its scatter
      std::printf("  stderr: n/a with %zu rows (a line through two feeds has no scatter left; give 3 or more)\n",
                  f.rows.size());
    std::printf("  shear angle %.3f deg, shear stress %.2f MPa, friction angle %.3f deg (mean h/hc %.4f)\n",
                f.shear_angle_deg, f.shear_stress_mpa, f.friction_angle_deg, f.mean_chip_ratio);
    std::printf("  chip line %s (diagnostic)\n", coeff::chip_line_text(f).c_str());
    std::printf("  %10s %10s %12s %12s %12s\n", "h_mm", "h/hc", "phi_c_deg", "tau_s_mpa", "beta_a_deg");
    for (const auto& r : f.rows)
      std::printf("  %10.4f %10.4f %12.3f %12.2f %12.3f\n", r.h_mm, r.chip_ratio, r.shear_angle_deg,
                  r.shear_stress_mpa, r.friction_angle_deg);
  }
  if (!o.plot.empty()) {
    FitPlotData d;
    char title[160];
    std::snprintf(title, sizeof title, "orthogonal fit, width %.3g mm, rake %.3g°", f.width_mm, f.rake_deg);
    d.title = title;
    for (const auto& row : samples) {
      d.feed_um.push_back(row.h_mm * 1e3);
      d.fc_n_per_mm.push_back(row.fc_n / f.width_mm);
      d.ft_n_per_mm.push_back(row.ft_n / f.width_mm);
    }
    d.kte_n_per_mm = f.kte_n_per_mm, d.ktc_n_per_mm2 = f.ktc_n_per_mm2;
    d.kre_n_per_mm = f.kre_n_per_mm, d.kfc_n_per_mm2 = f.kfc_n_per_mm2;
    write_fit_plot_png(o.plot, d);
    if (format == OutputFormat::kTable) std::printf("  plot     %s\n", o.plot.c_str());
  }
}

void setup_coefficients(CLI::App& app) {
  auto* cmd = app.add_subcommand("coefficients", "cutting coefficients: oblique transform, orthogonal fit");
  cmd->require_subcommand(1);

  auto oo = std::make_shared<ObliqueOptions>();
  auto* ob = cmd->add_subcommand("oblique",
                                 "Ktc, Krc, Kac of an oblique edge from orthogonal parameters (seed eq. 9)");
  ob->add_option("--shear-stress-mpa", oo->p.shear_stress_mpa, "tau_s, in (0, 100000]")->required();
  ob->add_option("--shear-angle-deg", oo->p.shear_angle_deg,
                 "phi_c, in (0, 90); --shear-angle-deg + --friction-angle-deg - --rake-deg must be < 90 (the "
                 "shear plane's force goes as 1 / cos of it)")
      ->required();
  ob->add_option("--friction-angle-deg", oo->p.friction_angle_deg,
                 "beta_a, in [0, 89]; and the sum rule of --shear-angle-deg")
      ->required();
  ob->add_option("--rake-deg", oo->p.rake_deg, "normal rake alpha_n, in (-45, 45)")->required();
  ob->add_option("--helix-deg", oo->helix_deg, "local helix (inclination) angle i, in [0, 80]")->required();
  ob->add_option("--format", oo->format, "table | json | csv")->capture_default_str();
  ob->callback([oo] { run_oblique(*oo); });

  auto fo = std::make_shared<FitOptions>();
  auto* fit = cmd->add_subcommand(
      "fit", "Kte, Kre, Ktc, Kfc, phi_c, tau_s, beta_a from orthogonal data (seed eq. 5-8)");
  fit->add_option("--data", fo->data,
                  "CSV with header h_mm,fc_n,ft_n,hc_mm (forces for the width), >= 2 rows with >= 2 distinct "
                  "h_mm; each row h_mm in (0, 100], fc_n in (0, 1000000000], "
                  "ft_n in [-1000000000, 1000000000], hc_mm in (0, 1000], "
                  "h_mm / hc_mm in (0, 10)")
      ->required();
  fit->add_option("--width-mm", fo->width_mm, "width of cut b, in [0.001, 10000]")->required();
  fit->add_option("--rake-deg", fo->rake_deg, "rake angle, in (-45, 45)")->required();
  fit->add_option("--format", fo->format, "table | json | csv")->capture_default_str();
  fit->add_option("--plot", fo->plot, "PNG of the forces against h with the fitted lines (seed Fig. 13)");
  fit->callback([fo] { run_fit(*fo); });
}

const CommandRegistrar reg{"coefficients", setup_coefficients};

}  // namespace
}  // namespace sphcut::cli
