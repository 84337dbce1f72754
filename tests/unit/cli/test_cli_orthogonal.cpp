// CLI contract of `sphcut orthogonal run --solver`: the remedy, gradient and estimate options reach the run
// and its reported settings, and an unknown key is refused by name.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <string>
#include <tuple>
#include <vector>

#include "tests/unit/cli/cli_runner.hpp"

namespace sphcut::cli_test {
namespace {

const std::string kTinyCut =
    "orthogonal run --material AA7075-T6 --feed-um 100 --rake-deg 0 --clearance-deg 7 --edge-radius-um 10 "
    "--speed-m-per-s 10 --velocity-scale 10 --particles-per-feed 3 --cut-length-mm 0.06 --threads 1 ";

// The run's settings.spec.solver of kTinyCut with `extra` flags.
nlohmann::json solver_settings(const std::string& extra) {
  const CliResult r = run_sphcut(kTinyCut + extra + " --format json");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return r.exit_code == 0 ? nlohmann::json::parse(r.out)["settings"]["spec"]["solver"] : nlohmann::json{};
}

TEST(CliOrthogonal, SolverKeysForTheClosingPairsRemedyAndQuadraticGradientAreReported) {
  // setting key -> (value with the --solver keys on, default value)
  const std::vector<std::tuple<std::string, nlohmann::json, nlohmann::json>> expected = {
      {"artificial_stress_form", "closing_pairs", "gray_monaghan"},
      {"second_order_gradient", true, false},
      {"stress_estimate_from_actual_rate", true, false},
      {"tool_shear_from_material", false, true},
      {"renormalise_momentum", false, true},
      {"pair_precision", "double", "float"},
      {"fused_renormalisation", false, true}};
  const nlohmann::json on = solver_settings(
      "--solver artificial_stress_closing=1,second_order_gradient=1,stress_estimate_from_actual_rate=1,"
      "tool_shear_from_material=0,renormalise_momentum=0,float_pairs=0,fused_renormalisation=0");
  const nlohmann::json off = solver_settings("");
  for (const auto& [key, with_keys, by_default] : expected) {
    EXPECT_EQ(on[key], with_keys) << key;
    EXPECT_EQ(off[key], by_default) << key;
  }
}

TEST(CliOrthogonal, RealisationSeedReachesTheSettingsAndIsValidated) {
  const CliResult r = run_sphcut(kTinyCut + "--realisation-seed 5 --format json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["settings"]["spec"]["realisation_seed"], 5);
  const CliResult bad = run_sphcut(kTinyCut + "--realisation-seed -1");
  EXPECT_NE(bad.exit_code, 0);
  EXPECT_NE(bad.err.find("--realisation-seed: must be in [0, 2147483647]"), std::string::npos) << bad.err;
}

// The characterisation refuses a bad ensemble size by name before any run starts.
TEST(CliStudy, CharacterisationRefusesZeroRealisationsByName) {
  const CliResult r = run_sphcut("study characterisation --realisations 0");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("realisations"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("[1, 1000]"), std::string::npos) << r.err;
}

TEST(CliOrthogonal, UnknownSolverKeyIsRefusedByName) {
  const CliResult r = run_sphcut(kTinyCut + "--solver artificial_stress_closed=1");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("artificial_stress_closed"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace sphcut::cli_test
