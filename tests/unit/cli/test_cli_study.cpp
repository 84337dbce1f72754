// CLI contract of `sphcut study stability --solver`: the keys reach every case (the defaults-only
// subset takes them all; in the matrix the case's own CFL axis wins), an unknown key is refused;
// --travel-feeds sets the length of each case; `study characterisation --plot` draws its fit.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include "tests/unit/cli/cli_runner.hpp"

namespace sphcut::cli_test {
namespace {

const std::string kOneCase = "study stability --cases 1 --max-steps 10 --format json ";

TEST(CliStudyStability, SolverKeysReachTheDefaultsOnlyCase) {
  const CliResult plain = run_sphcut(kOneCase + "--defaults-only");
  ASSERT_EQ(plain.exit_code, 0) << plain.err;
  EXPECT_EQ(plain.err.find("cfl=0.17"), std::string::npos) << plain.err;
  const CliResult flagged = run_sphcut(kOneCase + "--defaults-only --solver cfl=0.17,float_pairs=1");
  ASSERT_EQ(flagged.exit_code, 0) << flagged.err;
  EXPECT_NE(flagged.err.find("cfl=0.17"), std::string::npos) << flagged.err;
}

TEST(CliStudyStability, MatrixCaseKeepsItsOwnCfl) {
  const CliResult plain = run_sphcut(kOneCase);
  ASSERT_EQ(plain.exit_code, 0) << plain.err;
  const CliResult flagged = run_sphcut(kOneCase + "--solver cfl=0.17");
  ASSERT_EQ(flagged.exit_code, 0) << flagged.err;
  const auto cfl_of = [](const std::string& err) {
    const auto at = err.find("cfl=");
    return at == std::string::npos ? std::string() : err.substr(at, 8);
  };
  EXPECT_FALSE(cfl_of(plain.err).empty()) << plain.err;
  EXPECT_EQ(cfl_of(flagged.err), cfl_of(plain.err));
}

// --travel-feeds sets how far each case cuts (the step cap still applies); out of range is refused.
TEST(CliStudyStability, TravelFeedsSetsTheCaseLength) {
  const CliResult r = run_sphcut("study stability --cases 1 --max-steps 100000 --defaults-only --travel-feeds 0.05 "
                                 "--format json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("ppf=4"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(", 0.20 dx,"), std::string::npos) << r.err;  // 0.05 feeds at 4 particles per feed
  const CliResult bad = run_sphcut("study stability --cases 1 --defaults-only --travel-feeds 0");
  EXPECT_NE(bad.exit_code, 0);
  EXPECT_NE(bad.err.find("--travel-feeds: must be in (0, 100], got 0"), std::string::npos) << bad.err;
}

TEST(CliStudyStability, UnknownSolverKeyIsRefusedByName) {
  const CliResult r = run_sphcut(kOneCase + "--defaults-only --solver flot_pairs=1");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("flot_pairs"), std::string::npos) << r.err;
}

// Every study refuses bad input by the flag the user typed (not the core's field name) before
// any run: exit 2, no progress line, no table.
TEST(CliStudy, BadInputIsRefusedByTheTypedFlagBeforeAnyRun) {
  const std::string cut = "--material AA7075-T6 --feed-um 50 --rake-deg 0 --edge-radius-um 20 --speed-m-per-s 10 ";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"study stability --max-steps 0", "--max-steps: must be an integer in [10, 10000000], got 0"},
      {"study stability --max-steps 2.5", "--max-steps: must be an integer in [10, 10000000], got 2.5"},
      {"study stability --cases 0", "--cases: must be in [1, 100000], got 0"},
      {"study stability --tool-backstop-dx -1", "--tool-backstop-dx: must be in [0, 1], got -1"},
      {"study stability --solver cfl=5",
       "--solver cfl: must be in [1e-06, 1], got 5"},  // the matrix overrides it
      {"study stability --format csv", "--format: must be table or json, got 'csv'"},
      {"study stability --cases 99999999999", "--cases: must be in [1, 100000], got 99999999999"},
      {"study stability --cases 99999999999999999999",
       "--cases: must be in [1, 100000], got 99999999999999999999"},
      {"study convergence --material AA7075-T6 --feed-um -1 --rake-deg 0 --edge-radius-um 20 --speed-m-per-s "
       "10",
       "--feed-um: must be in [1, 5000], got -1"},
      {"study convergence " + cut + "--cfl 5", "--cfl: must be in [1e-06, 1], got 5"},
      {"study convergence " + cut + "--solver cfl=5", "--solver cfl: must be in [1e-06, 1], got 5"},
      {"study convergence " + cut + "--cfl 0.3 --solver cfl=0.2",
       "--solver cfl: sets what --cfl sets: give one"},
      {"study characterisation --feeds-um 50,200,", "--feeds-um: has an empty item"},
      {"study convergence " + cut + "--tolerance-pct 0", "--tolerance-pct: must be in (0, 100), got 0"},
      {"study convergence " + cut + "--particles-per-feed 4,4",
       "--particles-per-feed: lists a value twice in '4,4'"},
      {"study convergence " + cut + "--max-steps 10", "--max-steps: the cut needs at least"},
      {"study skips " + cut + "--contact bogus", "--contact: must be 'particles' or 'penalty', got 'bogus'"},
      {"study characterisation --feeds-um 50,0", "--feeds-um: must be in [1, 5000], got 0"},
      {"study characterisation --feeds-um 50,50", "--feeds-um: lists a value twice in '50,50'"},
      {"study characterisation --fit-forces bogus", "--fit-forces: must be total or chip, got bogus"},
      {"study characterisation --feed-um 50", "The following arguments were not expected: 50 --feed-um"},
      {"study milling-convergence --cells-mm 0", "--cells-mm: must be in"},
      {"study milling-convergence --cells-mm 0.1,0.1", "--cells-mm: lists a value twice in '0.1,0.1'"},
      {"study convergence " + cut + "--particles-per-feed 4,6,",
       "--particles-per-feed: has an empty item in '4,6,'"},
      {"study stability --defaults-only --seed 5", "--seed excludes --defaults-only"},
      {"study milling-convergence --slope-deg 44", "--slope-deg: with model zmap must be <= R0 = 4 mm"},
  };
  for (const auto& [command, message] : cases) {
    const CliResult r = run_sphcut(command);
    EXPECT_EQ(r.exit_code, 2) << command << "\n" << r.err;
    EXPECT_NE(r.err.find(message), std::string::npos) << command << "\n" << r.err;
    EXPECT_EQ(r.err.find("run 1/"), std::string::npos) << command << ": a run started\n" << r.err;
    EXPECT_EQ(r.err.find("ppf "), std::string::npos) << command << ": a level ran\n" << r.err;
    EXPECT_TRUE(r.out.empty()) << command << "\n" << r.out;
  }
  // A number, as every other --max-steps: 2e1 is twenty steps.
  const CliResult sci =
      run_sphcut("study stability --cases 1 --format json --defaults-only --travel-feeds 0.05 --max-steps 2e1");
  EXPECT_EQ(sci.exit_code, 0) << sci.err;
}

TEST(CliStudyCharacterisation, PlotDrawsTheLinesThroughTheFeedMeans) {
  const ScratchFile png_file("study_fit.png");
  const std::string& png = png_file.path();
  const CliResult r = run_sphcut(
      "study characterisation --particles-per-feed 3 --velocity-scale 20 --cut-length-mm 0.5 --feeds-um "
      "50,100 "
      "--realisations 1 --threads 1 --format json --plot " +
      png);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream in(png, std::ios::binary);
  char sig[8] = {};
  in.read(sig, 8);
  EXPECT_EQ(std::string(sig + 1, 3), "PNG");
  const CliResult bad =
      run_sphcut("study characterisation --feeds-um 50,100 --plot /nonexistent-dir/fit.png");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("--plot"), std::string::npos) << bad.err;
}

}  // namespace
}  // namespace sphcut::cli_test
