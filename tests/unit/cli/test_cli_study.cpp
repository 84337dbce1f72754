// CLI contract of `sphcut study stability --solver`: the keys reach every case (the defaults-only
// subset takes them all; in the matrix the case's own CFL axis wins), an unknown key is refused;
// --travel-feeds sets the length of each case; `study characterisation --plot` draws its fit.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <string>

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
  EXPECT_NE(bad.err.find("travel_feeds: must be in"), std::string::npos) << bad.err;
}

TEST(CliStudyStability, UnknownSolverKeyIsRefusedByName) {
  const CliResult r = run_sphcut(kOneCase + "--defaults-only --solver flot_pairs=1");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("flot_pairs"), std::string::npos) << r.err;
}

TEST(CliStudyCharacterisation, PlotDrawsTheLinesThroughTheFeedMeans) {
  const std::string png = std::string(::testing::TempDir()) + std::to_string(::getpid()) + "_study_fit.png";
  std::remove(png.c_str());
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
