// CLI contract of `sphcut orthogonal run --solver`: the remedy, gradient and estimate options reach the run
// and its reported settings, and an unknown key is refused by name.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "tests/unit/cli/cli_runner.hpp"

namespace sphcut::cli_test {
namespace {

const std::string kTinyCut =
    "orthogonal run --material AA7075-T6 --feed-um 100 --rake-deg 0 --clearance-deg 7 --edge-radius-um 10 "
    "--speed-m-per-s 10 --velocity-scale 10 --particles-per-feed 3 --cut-length-mm 0.06 --threads 1 ";

TEST(CliOrthogonal, SolverKeysForTheClosingPairsRemedyAndQuadraticGradientAreReported) {
  const CliResult r =
      run_sphcut(kTinyCut + "--solver artificial_stress_closing=1,second_order_gradient=1,stress_estimate_from_actual_rate=1,"
                 "tool_shear_from_material=1,float_pairs=1 --format json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["settings"]["spec"]["solver"]["artificial_stress_form"], "closing_pairs");
  EXPECT_EQ(j["settings"]["spec"]["solver"]["second_order_gradient"], true);
  EXPECT_EQ(j["settings"]["spec"]["solver"]["stress_estimate_from_actual_rate"], true);
  EXPECT_EQ(j["settings"]["spec"]["solver"]["tool_shear_from_material"], true);
  EXPECT_EQ(j["settings"]["spec"]["solver"]["pair_precision"], "float");
  const CliResult d = run_sphcut(kTinyCut + "--format json");
  ASSERT_EQ(d.exit_code, 0) << d.err;
  const auto jd = nlohmann::json::parse(d.out);
  EXPECT_EQ(jd["settings"]["spec"]["solver"]["artificial_stress_form"], "gray_monaghan");
  EXPECT_EQ(jd["settings"]["spec"]["solver"]["second_order_gradient"], false);
  EXPECT_EQ(jd["settings"]["spec"]["solver"]["stress_estimate_from_actual_rate"], false);
  EXPECT_EQ(jd["settings"]["spec"]["solver"]["tool_shear_from_material"], false);
  EXPECT_EQ(jd["settings"]["spec"]["solver"]["pair_precision"], "double");
}

TEST(CliOrthogonal, UnknownSolverKeyIsRefusedByName) {
  const CliResult r = run_sphcut(kTinyCut + "--solver artificial_stress_closed=1");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("artificial_stress_closed"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace sphcut::cli_test
