// CLI contract of `sphcut coefficients oblique|fit` (names and JSON keys are a public contract).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <list>
#include <nlohmann/json.hpp>
#include <numbers>
#include <utility>
#include <vector>

#include "tests/unit/cli/cli_runner.hpp"

namespace sphcut::cli_test {
namespace {

TEST(CliCoefficients, ObliqueJsonReproducesReferenceRow) {
  const CliResult r = run_sphcut(
      "coefficients oblique --shear-stress-mpa 375 --shear-angle-deg 33.7 --friction-angle-deg 38.7 "
      "--rake-deg 0 --helix-deg 30 --format json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_NEAR(j.at("ktc_n_per_mm2").get<double>(), 1386.4, 1.4);  // shared/reference §3
  EXPECT_NEAR(j.at("krc_n_per_mm2").get<double>(), 902.1, 0.9);
  EXPECT_NEAR(j.at("kac_n_per_mm2").get<double>(), 199.1, 0.2);
  EXPECT_NEAR(j.at("beta_n_deg").get<double>(), 34.75, 0.035);
}

TEST(CliCoefficients, ObliqueRejectsHelixOutOfRange) {
  const CliResult r = run_sphcut(
      "coefficients oblique --shear-stress-mpa 375 --shear-angle-deg 33.7 --friction-angle-deg 38.7 "
      "--rake-deg 0 --helix-deg 95");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("--helix-deg"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("[0, 80]"), std::string::npos) << r.err;
}

std::string write_csv(const std::string& name, const std::string& text) {
  // Kept to the process's end (tests pass the path on inline), then removed.
  static std::list<ScratchFile> files;  // a list: its elements never move
  std::ofstream(files.emplace_back(name).path()) << text;
  return files.back().path();
}

// The three angles break the shear plane's rule together: the message names the three flags (it
// had blamed --shear-angle-deg for a friction angle of 80 and used the core's field names), gives
// the sum it got, and the help states the rule.
TEST(CliCoefficients, ObliqueSumRuleNamesTheThreeFlagsAndIsInTheHelp) {
  const CliResult r = run_sphcut(
      "coefficients oblique --shear-stress-mpa 375 --shear-angle-deg 33.7 --friction-angle-deg 80 "
      "--rake-deg 0 --helix-deg 30");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(
      r.err,
      "error: invalid argument --shear-angle-deg + --friction-angle-deg - --rake-deg: must be < 90 deg (the "
      "shear plane's force goes as 1 / cos of it), got 33.7 + 80 - 0 = 113.7\n");
  const CliResult help = run_sphcut("coefficients oblique --help");
  EXPECT_NE(help.out.find("--shear-angle-deg + --friction-angle-deg - --rake-deg must be < 90"),
            std::string::npos)
      << help.out;
}

// One range a flag takes, whichever side a value falls off, and the help's (--shear-stress-mpa 0
// had said "> 0", 1e30 "[0, 100000]"; --width-mm's help "> 0" against [0.001, 10000]).
TEST(CliCoefficients, OneRangeEitherSideAndTheHelpsOwn) {
  const std::string oblique =
      "coefficients oblique --shear-angle-deg 33.7 --friction-angle-deg 38.7 --rake-deg 0 "
      "--helix-deg 30 --shear-stress-mpa ";
  const std::string oblique_help = run_sphcut("coefficients oblique --help").out;
  for (const char* tau : {"0", "1e30"}) {
    const CliResult r = run_sphcut(oblique + tau);
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("--shear-stress-mpa: must be in (0, 100000], got"), std::string::npos) << r.err;
  }
  EXPECT_NE(oblique_help.find("tau_s, in (0, 100000]"), std::string::npos) << oblique_help;
  const std::string csv =
      write_csv("width_fit.csv", "h_mm,fc_n,ft_n,hc_mm\n0.05,102,99,0.075\n0.2,364,309,0.3\n");
  const std::string fit_help = run_sphcut("coefficients fit --help").out;
  for (const char* width : {"0", "1e5"}) {
    const CliResult r = run_sphcut("coefficients fit --data " + csv + " --rake-deg 0 --width-mm " + width);
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("--width-mm: must be in [0.001, 10000], got"), std::string::npos) << r.err;
  }
  EXPECT_NE(fit_help.find("width of cut b, in [0.001, 10000]"), std::string::npos) << fit_help;
}

// A bad row of the CSV is named by its line as the reader's parse errors count lines (1-based,
// header, comments and blank lines included) and by its column: it had been "--data: --data[0]
// h_mm" (0-based, the prefix twice) and, for h/hc, "--chip-ratio", a flag there is not.
TEST(CliCoefficients, FitNamesTheCsvLineAndColumnOfABadRow) {
  const std::string head = "# orthogonal tests\nh_mm,fc_n,ft_n,hc_mm\n\n0.05,102,99,0.075\n";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {head + "-0.2,364,309,0.3\n", "line 5: column 'h_mm' must be in (0, 100], got -0.2"},
      {head + "0.2,364,309,0\n", "line 5: column 'hc_mm' must be in (0, 1000], got 0"},
      {head + "# a note\n0.2,364,309,0.3\n0.25,451,378,0.0125\n",
       "line 7: the chip ratio h_mm / hc_mm must be in (0, 10), got 20"}};
  for (const auto& [text, message] : cases) {
    const std::string path = write_csv("row_fit.csv", text);
    const CliResult r = run_sphcut("coefficients fit --data " + path + " --width-mm 1 --rake-deg 0");
    EXPECT_EQ(r.exit_code, 2) << text;
    EXPECT_EQ(r.err, "error: invalid argument --data: '" + path + "' " + message + "\n") << text;
  }
  // The parse errors count the same lines.
  const std::string path = write_csv("row_fit.csv", head + "0.2,x,309,0.3\n");
  const CliResult parse = run_sphcut("coefficients fit --data " + path + " --width-mm 1 --rake-deg 0");
  EXPECT_NE(parse.err.find("'" + path + "' line 5: column 'fc_n'"), std::string::npos) << parse.err;
}

TEST(CliCoefficients, FitJsonGivesSeedTable5) {
  // Rows on Fc = 15 + 1744 h, Ft = 29 + 1398 h (N/mm) for b = 1 mm, h/hc = tan(33.7 deg).
  std::string csv = "h_mm,fc_n,ft_n,hc_mm\n";
  const double ratio = std::tan(33.7 * std::numbers::pi / 180);
  for (double h : {0.05, 0.2, 0.25})
    csv += std::to_string(h) + "," + std::to_string(15 + 1744 * h) + "," + std::to_string(29 + 1398 * h) +
           "," + std::to_string(h / ratio) + "\n";
  const CliResult r = run_sphcut("coefficients fit --data " + write_csv("seed_fit.csv", csv) +
                                 " --width-mm 1 --rake-deg 0 --format json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_NEAR(j.at("kte_n_per_mm").get<double>(), 15.0, 1e-3);
  EXPECT_NEAR(j.at("kre_n_per_mm").get<double>(), 29.0, 1e-3);
  EXPECT_NEAR(j.at("ktc_n_per_mm2").get<double>(), 1744.0, 1e-2);
  EXPECT_NEAR(j.at("kfc_n_per_mm2").get<double>(), 1398.0, 1e-2);
  EXPECT_NEAR(j.at("shear_angle_deg").get<double>(), 33.7, 1e-3);
  EXPECT_NEAR(j.at("shear_stress_mpa").get<double>(), 375.0, 0.5);
  EXPECT_NEAR(j.at("friction_angle_deg").get<double>(), 38.7, 0.05);
  EXPECT_EQ(j.at("rows").size(), 3u);
}

TEST(CliCoefficients, FitRejectsMalformedCsvNamingTheLine) {
  const CliResult r =
      run_sphcut("coefficients fit --data " +
                 write_csv("bad_fit.csv", "h_mm,fc_n,ft_n,hc_mm\n0.05,102,99,0.07\n0.2,abc,308,0.3\n") +
                 " --width-mm 1 --rake-deg 0");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("--data"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("line 3"), std::string::npos) << r.err;
  const CliResult missing = run_sphcut(
      "coefficients fit --data " + write_csv("bad_header.csv", "h,fc\n1,2\n") + " --width-mm 1 --rake-deg 0");
  EXPECT_NE(missing.exit_code, 0);
  EXPECT_NE(missing.err.find("h_mm"), std::string::npos) << missing.err;
}

TEST(CliCoefficients, FitReadsTheCsvASpreadsheetWrites) {
  // Excel's "CSV UTF-8": a byte-order mark, ';' separators, quoted names, CRLF; the seed's lines.
  const std::string csv =
      "\xEF\xBB\xBF\"h_mm\";\"fc_n\";\"ft_n\";\"hc_mm\"\r\n"
      "0.05;102.2;98.9;0.075\r\n0.2;363.8;308.6;0.3\r\n0.25;451;378.5;0.375\r\n";
  const CliResult r = run_sphcut("coefficients fit --data " + write_csv("excel_fit.csv", csv) +
                                 " --width-mm 1 --rake-deg 0 --format json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_NEAR(j.at("ktc_n_per_mm2").get<double>(), 1744.0, 1.0);
  EXPECT_NEAR(j.at("shear_angle_deg").get<double>(), 33.69, 0.01);  // atan(0.05 / 0.075)
  EXPECT_EQ(j.at("rows").size(), 3u);
  const CliResult hex = run_sphcut("coefficients fit --data " +
                                   write_csv("hex_fit.csv", "h_mm,fc_n,ft_n,hc_mm\n0x1,102,99,0.07\n") +
                                   " --width-mm 1 --rake-deg 0");
  EXPECT_EQ(hex.exit_code, 2);
  EXPECT_NE(hex.err.find("--data"), std::string::npos) << hex.err;
  EXPECT_NE(hex.err.find("line 2"), std::string::npos) << hex.err;
  // Columns beside the four (a run label, a note) and trailing separators, as the old reader took.
  const CliResult labelled =
      run_sphcut("coefficients fit --data " +
                 write_csv("labelled_fit.csv",
                           "run,h_mm,fc_n,ft_n,hc_mm,note\nA,0.05,102.2,98.9,0.075,x,\n"
                           "B,0.2,363.8,308.6,0.3,,\nC,0.25,451,378.5,0.375,y z,\n") +
                 " --width-mm 1 --rake-deg 0 --format json");
  ASSERT_EQ(labelled.exit_code, 0) << labelled.err;
  EXPECT_NEAR(nlohmann::json::parse(labelled.out).at("ktc_n_per_mm2").get<double>(), 1744.0, 1.0);
  const CliResult one = run_sphcut("coefficients fit --data " +
                                   write_csv("one_fit.csv", "h_mm,fc_n,ft_n,hc_mm\n0.05,102,99,0.07\n") +
                                   " --width-mm 1 --rake-deg 0");
  EXPECT_EQ(one.exit_code, 2);
  EXPECT_EQ(one.err.find("--data: --data"), std::string::npos) << one.err;
  const CliResult dir = run_sphcut("coefficients fit --data " + std::string(::testing::TempDir()) +
                                   " --width-mm 1 --rake-deg 0");
  EXPECT_EQ(dir.exit_code, 2);
  EXPECT_NE(dir.err.find("is a directory"), std::string::npos) << dir.err;
  const CliResult empty =
      run_sphcut("coefficients fit --data " + write_csv("empty_fit.csv", "h_mm,fc_n,ft_n,hc_mm\n") +
                 " --width-mm 1 --rake-deg 0");
  EXPECT_EQ(empty.exit_code, 2);
  EXPECT_NE(empty.err.find("no rows"), std::string::npos) << empty.err;
}

// Width and height from a PNG's IHDR chunk (0, 0 when the file is no PNG).
std::pair<int, int> png_size(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  unsigned char b[24] = {};
  in.read(reinterpret_cast<char*>(b), sizeof b);
  if (!in || b[1] != 'P' || b[2] != 'N' || b[3] != 'G') return {0, 0};
  auto be32 = [&](int i) { return (b[i] << 24) | (b[i + 1] << 16) | (b[i + 2] << 8) | b[i + 3]; };
  return {be32(16), be32(20)};
}

TEST(CliCoefficients, FitPlotDrawsTheForcesAndLines) {
  std::string csv =
      "h_mm,fc_n,ft_n,hc_mm\n0.05,102.2,98.9,0.075\n0.2,363.8,308.6,0.3\n0.25,451,378.5,0.375\n";
  const ScratchFile png_file("fit.png");
  const std::string& png = png_file.path();
  const CliResult r = run_sphcut("coefficients fit --data " + write_csv("plot_fit.csv", csv) +
                                 " --width-mm 1 --rake-deg 0 --plot " + png);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("plot     " + png), std::string::npos) << r.out;
  EXPECT_EQ(png_size(png), std::make_pair(1000, 600));
  // An unwritable picture is refused before the fit, naming the flag.
  const CliResult bad = run_sphcut("coefficients fit --data " + write_csv("plot_fit2.csv", csv) +
                                   " --width-mm 1 --rake-deg 0 --plot /nonexistent-dir/fit.png");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("--plot"), std::string::npos) << bad.err;
  EXPECT_EQ(bad.out.find("orthogonal fit"), std::string::npos) << bad.out;
}

}  // namespace
}  // namespace sphcut::cli_test
