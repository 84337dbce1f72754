// CLI contract of `sphcut milling predict`: JSON keys, summary, plot, and bad-input messages.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <tuple>
#include <utility>
#include <vector>

#include "tests/unit/cli/cli_runner.hpp"

namespace sphcut::cli_test {
namespace {

const std::string kTable6 =
    "milling predict --cutter ball --diameter-mm 8 --flutes 2 --helix-deg 30 --feed-per-tooth-mm 0.15 "
    "--axial-depth-mm 2 ";
const std::string kSeedOrthogonal =
    "--orthogonal "
    "\"shear_stress_mpa=375,shear_angle_deg=33.7,friction_angle_deg=38.7,rake_deg=0,kte=15,kre=29,kae=0\" ";

TEST(CliMilling, JsonHasTheContractKeysAndAClosedFormMean) {
  // Cutting terms only: the revolution-mean Fy of a slot is N c ap Ktc / 4 = 2 * 0.15 * 2 * 1000 / 4.
  const CliResult r =
      run_sphcut(kTable6 + "--coefficients \"ktc=1000,krc=400,kac=0,kte=0,kre=0,kae=0\" --format json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* key : {"angle_deg", "fx_n", "fy_n", "fz_n", "torque_nm", "power_w"}) {
    ASSERT_TRUE(j.contains(key)) << key;
    EXPECT_EQ(j.at(key).size(), 360u) << key;
  }
  EXPECT_DOUBLE_EQ(j.at("angle_deg")[90].get<double>(), 90.0);
  EXPECT_NEAR(j.at("summary").at("fy_n").at("mean").get<double>(), 150.0, 0.3);
  EXPECT_TRUE(j.at("summary").at("fx_n").contains("min"));
  EXPECT_GE(j.at("elapsed_ms").get<double>(), 0.0);
}

TEST(CliMilling, ReadmeJobPrintsTableAndWritesPlot) {
  const ScratchFile png_file("milling_cli.png");
  const std::string& png = png_file.path();
  const CliResult r =
      run_sphcut(kTable6 + "--slope-deg 15 " + kSeedOrthogonal + "--model zmap --format table --plot " + png);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("Fx (N)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("up-hill"), std::string::npos) << r.out;
  std::ifstream file(png, std::ios::binary);
  char magic[8] = {};
  file.read(magic, 8);
  EXPECT_EQ(std::string(magic + 1, 3), "PNG");
}

TEST(CliMilling, CsvHasOneRowPerAngle) {
  const CliResult r = run_sphcut(kTable6 + kSeedOrthogonal + "--angle-step-deg 2 --format csv");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out.rfind("angle_deg,fx_n,fy_n,fz_n,torque_nm,power_w\n", 0), 0u);
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 181);
}

struct BadInput {
  std::string flag, value, range;
};

// The Table 6 command with one flag set to `value` (added if the command lacks it).
std::string table6_with(const std::string& flag, const std::string& value) {
  std::string args = kTable6 + kSeedOrthogonal;
  const auto at = args.find(flag + " ");
  if (at == std::string::npos) return args + flag + " " + value;
  const auto end = args.find(' ', at + flag.size() + 1);
  return args.substr(0, at) + flag + " " + value + args.substr(end);
}

TEST(CliMilling, BadInputExitsNonZeroNamingFlagAndRange) {
  const BadInput cases[] = {
      {"--axial-depth-mm", "9", "[1e-06, 8]"},
      {"--axial-depth-mm", "-2", "[1e-06, 8]"},
      {"--helix-deg", "90", "[0, 70]"},
      {"--radial-depth-mm", "9", "[0, 8]"},
      {"--feed-per-tooth-mm", "nan", "must be a decimal number"},
      {"--diameter-mm", "0", "[0.001, 1000]"},
      {"--flutes", "0", "[1, 16]"},
      {"--flutes", "99999999999",
       "--flutes: must be in [1, 16], got 99999999999"},  // past an int: its range too
      {"--model", "fem", "analytic, zmap"},
      {"--milling", "sideways", "up or down"},
  };
  for (const auto& c : cases) {
    const CliResult r = run_sphcut(table6_with(c.flag, c.value));
    SCOPED_TRACE(c.flag + " " + c.value);
    EXPECT_NE(r.exit_code, 0);
    EXPECT_NE(r.err.find(c.flag), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(c.range), std::string::npos) << r.err;
  }
  const CliResult unknown = run_sphcut(kTable6 + kSeedOrthogonal + "--no-such-flag 1");
  EXPECT_NE(unknown.exit_code, 0);
  const CliResult both =
      run_sphcut(kTable6 + kSeedOrthogonal + "--coefficients \"ktc=1,krc=1,kac=1,kte=1,kre=1,kae=1\"");
  EXPECT_NE(both.exit_code, 0);
  const CliResult key = run_sphcut(
      kTable6 +
      "--orthogonal "
      "\"shear_stress_mpa=375,shear_angle_deg=120,friction_angle_deg=38.7,rake_deg=0,kte=15,kre=29\"");
  EXPECT_NE(key.exit_code, 0);
  EXPECT_NE(key.err.find("--orthogonal shear_angle_deg"), std::string::npos) << key.err;
}

// Flags that did nothing are refused: a corner radius on a ball, coefficients beside --material
// (the cached set replaced them unread), a Z-map cell with the analytic model (ignored), a Z-map
// that would not fit in memory, and coefficients
// that overflow the forces (1e308 printed inf and nan) or sum the shear-plane angles past 90 deg.
TEST(CliMilling, FlagsThatDidNothingOrOverflowAreRefused) {
  const std::vector<std::pair<std::string, std::string>> refused = {
      {kTable6 + kSeedOrthogonal + "--corner-radius-mm 1",
       "--corner-radius-mm: applies to --cutter bull only"},
      {kTable6 + kSeedOrthogonal + "--material AA7075-T6",
       "--orthogonal: give the coefficients or --material"},
      {kTable6 + kSeedOrthogonal + "--model analytic --zmap-cell-mm 0.05",
       "--zmap-cell-mm: applies to --model zmap only"},
      {kTable6 + kSeedOrthogonal + "--zmap-cell-mm 0.05", "--zmap-cell-mm: applies to --model zmap only"},
      {"milling predict --cutter ball --diameter-mm 50 --flutes 2 --helix-deg 30 --feed-per-tooth-mm 0.15 "
       "--axial-depth-mm 15 " +
           kSeedOrthogonal + "--model zmap --zmap-cell-mm 0.002",
       "--zmap-cell-mm: a Z-map of ~6.3"},
      {kTable6 +
           "--orthogonal "
           "shear_stress_mpa=1e308,shear_angle_deg=33.7,friction_angle_deg=38.7,rake_deg=0,kte=15,kre=29",
       "--orthogonal shear_stress_mpa: must be in (0, 100000]"},
      {kTable6 + "--orthogonal "
                 "shear_stress_mpa=375,shear_angle_deg=51.3,friction_angle_deg=38.7,rake_deg=0,kte=15,kre=29",
       "--orthogonal shear_angle_deg + friction_angle_deg - rake_deg: must be < 90"},
      {kTable6 + "--coefficients ktc=1e308,krc=1,kac=1,kte=1,kre=1,kae=1", "--coefficients ktc: must be in"},
      {kTable6 + "--coefficients ktc=-2000,krc=800,kac=0,kte=15,kre=7,kae=0",
       "--coefficients ktc: must be in [0,"},
      // on the 15 deg slope the cut climbs 2 + tan(15) 4 = 3.07 mm: short flutes halved the forces unsaid
      {kTable6 + kSeedOrthogonal + "--slope-deg 15 --flute-length-mm 2",
       "--axial-depth-mm + |tan(--slope-deg)| R0: must be <= the flute length 2 mm (--flute-length-mm): past "
       "it "
       "the edge does not cut, got 2 + |tan(15)| 4 = 3.07179677 mm"}};
  for (const auto& [args, message] : refused) {
    const CliResult r = run_sphcut(args);
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.err;
    EXPECT_NE(r.err.find(message), std::string::npos) << args << "\n" << r.err;
  }
}

// A rule over several flags is the field, written with the flags (not the core's field names),
// its numbers as the range checks print them, and what the cut gave; a flag not typed is not
// blamed (the default flute length had been).
TEST(CliMilling, RulesOverSeveralFlagsNameTheFlagsAndTheValues) {
  const std::vector<std::pair<std::string, std::string>> refused = {
      {"milling predict --cutter ball --diameter-mm 8 --flutes 16 --helix-deg 70 --feed-per-tooth-mm 2 "
       "--axial-depth-mm 8 --model zmap " +
           kSeedOrthogonal,
       "error: invalid argument --axial-depth-mm + |tan(--slope-deg)| R0: with --model zmap must be <= R0 = "
       "4 mm "
       "(the Z-map cuts with the ball only), got 8 + |tan(0)| 4 = 8 mm\n"},
      {"milling predict --cutter bull --corner-radius-mm 1 --diameter-mm 8 --flutes 2 --helix-deg 30 "
       "--feed-per-tooth-mm 0.15 --axial-depth-mm 6 --slope-deg 30 " +
           kSeedOrthogonal,
       "error: invalid argument --axial-depth-mm + |tan(--slope-deg)| R0: must be <= the flute length 8 mm "
       "(the "
       "diameter: --flute-length-mm unset): past it the edge does not cut, got 6 + |tan(30)| 4 = 8.309401077 "
       "mm\n"},
      {"milling predict --cutter flat --diameter-mm 8 --flutes 2 --helix-deg 30 --feed-per-tooth-mm 0.15 "
       "--axial-depth-mm 2 --model zmap " +
           kSeedOrthogonal,
       "error: invalid argument --cutter: --model zmap supports ball only (use --model analytic for flat and "
       "bull)\n"}};
  for (const auto& [args, message] : refused) {
    const CliResult r = run_sphcut(args);
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.err;
    EXPECT_EQ(r.err, message) << args;
  }
}

// What the help says a flag takes is what its message says when a value falls outside, on
// either side (diameter 0 had said [0.001, 1000] under a help of (0, 1000]; a shear stress of 0
// "> 0" and of 1e30 "[0, 100000]").
TEST(CliMilling, HelpAndMessagesStateTheSameRange) {
  const CliResult help = run_sphcut("milling predict --help");
  ASSERT_EQ(help.exit_code, 0) << help.err;
  std::string text;  // the help with its line breaks and indents folded to single spaces
  for (const char c : help.out)
    if (!(std::isspace(static_cast<unsigned char>(c)) && !text.empty() && text.back() == ' '))
      text += std::isspace(static_cast<unsigned char>(c)) ? ' ' : c;
  const std::string cut = kTable6 + kSeedOrthogonal;
  const std::vector<std::tuple<std::string, std::string, std::string>> cases = {
      // flag, its help, the value's message
      {table6_with("--diameter-mm", "0"), "D = 2 R0, in [0.001, 1000]",
       "--diameter-mm: must be in [0.001, 1000]"},
      {table6_with("--diameter-mm", "2000"), "D = 2 R0, in [0.001, 1000]",
       "--diameter-mm: must be in [0.001, 1000]"},
      {cut + "--spindle-rpm 0", "in (0, 1000000]", "--spindle-rpm: must be in (0, 1000000]"},
      {cut + "--spindle-rpm 2e6", "in (0, 1000000]", "--spindle-rpm: must be in (0, 1000000]"},
      {table6_with("--feed-per-tooth-mm", "0"), "feed per tooth c, in [1e-06, D/4]",
       "--feed-per-tooth-mm: must be in [1e-06, 2]"},
      {table6_with("--axial-depth-mm", "0"), "axial depth ap, in [1e-06, flute length]",
       "--axial-depth-mm: must be in [1e-06, 8]"},
      {cut + "--model zmap --zmap-cell-mm 5", "Z-map cell size, in [0.002, 1]",
       "--zmap-cell-mm: must be in [0.002, 1]"},
      {cut + "--edge-element-mm 5", "edge element length, in [0.001, 1]",
       "--edge-element-mm: must be in [0.001, 1]"},
      {cut + "--flute-length-mm 1000", "in [0.001, 100 D]", "--flute-length-mm: must be in [0.001, 800]"},
      {kTable6 +
           "--orthogonal shear_stress_mpa=0,shear_angle_deg=33.7,friction_angle_deg=38.7,rake_deg=0,kte=15,"
           "kre=29",
       "shear_stress_mpa in (0, 100000]", "--orthogonal shear_stress_mpa: must be in (0, 100000], got 0"},
      {kTable6 + "--orthogonal shear_stress_mpa=1e30,shear_angle_deg=33.7,friction_angle_deg=38.7,rake_deg=0,"
                 "kte=15,kre=29",
       "shear_stress_mpa in (0, 100000]", "--orthogonal shear_stress_mpa: must be in (0, 100000], got 1e+30"},
      {kTable6 + "--coefficients ktc=1,krc=1,kac=1,kte=1,kre=2e5,kae=1", "kte, kre, kae in [-100000, 100000]",
       "--coefficients kre: must be in [-100000, 100000]"}};
  for (const auto& [args, in_help, message] : cases) {
    const CliResult r = run_sphcut(args);
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.err;
    EXPECT_NE(r.err.find(message), std::string::npos) << args << "\n" << r.err;
    EXPECT_NE(text.find(in_help), std::string::npos) << in_help << " not in\n" << help.out;
  }
  // What 0 or a key left out means is in the help, not a silent default.
  EXPECT_NE(
      text.find(
          "--flute-length-mm FLOAT cutting length from the tip, in [0.001, 100 D]; 0 (the default) = D"),
      std::string::npos)
      << help.out;
  EXPECT_NE(text.find("kae may be left out: 0"), std::string::npos) << help.out;
}

TEST(CliMilling, NumbersAreReadAsDecimal) {
  // "010" flutes are ten (CLI11 had read eight, base 0): the slot's mean Fy = N c ap Ktc / 4.
  const std::string cut =
      "milling predict --cutter ball --diameter-mm 8 --helix-deg 30 --feed-per-tooth-mm 0.15 "
      "--axial-depth-mm 2 --coefficients \"ktc=1000,krc=400,kac=0,kte=0,kre=0,kae=0\" ";
  const CliResult ten = run_sphcut(cut + "--flutes 010 --format json");
  ASSERT_EQ(ten.exit_code, 0) << ten.err;
  EXPECT_NEAR(nlohmann::json::parse(ten.out).at("summary").at("fy_n").at("mean").get<double>(), 750.0, 1.5);
  // Hexadecimal, infinities and fractions of a count are refused by flag (exit 2), not read.
  for (const std::string& bad : {std::string("--flutes 2 --diameter-mm 0x8"), std::string("--flutes 2.5"),
                                 std::string("--flutes 2 --helix-deg inf"), std::string("--flutes 0x2")}) {
    const CliResult r = run_sphcut(cut + bad);
    EXPECT_EQ(r.exit_code, 2) << bad << ": " << r.err;
    const std::string flag = bad.substr(bad.rfind("--"), bad.find(' ', bad.rfind("--")) - bad.rfind("--"));
    EXPECT_NE(r.err.find("error: invalid argument " + flag + ": must be a decimal"), std::string::npos)
        << r.err;
  }
  const CliResult huge = run_sphcut(cut + "--flutes 2 --helix-deg 1e400");
  EXPECT_EQ(huge.exit_code, 2);
  EXPECT_NE(huge.err.find("--helix-deg: is out of the range of a double"), std::string::npos) << huge.err;
  const CliResult key = run_sphcut(
      "milling predict --cutter ball --diameter-mm 8 --flutes 2 --helix-deg 30 "
      "--feed-per-tooth-mm 0.15 --axial-depth-mm 2 --coefficients "
      "\"ktc=0x3e8,krc=400,kac=0,kte=0,kre=0,kae=0\"");
  EXPECT_EQ(key.exit_code, 2);
  EXPECT_NE(key.err.find("--coefficients ktc: must be a decimal number (e.g. 50, -2.5, 1e-3), got '0x3e8'"),
            std::string::npos)
      << key.err;
}

}  // namespace
}  // namespace sphcut::cli_test
