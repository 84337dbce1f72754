// CLI contract of `sphcut orthogonal run --solver`: the remedy, gradient and estimate options reach the run
// and its reported settings, and an unknown key is refused by name.
#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <tuple>
#include <utility>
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

// kTinyCut with `flags` fails, and its error names the flag: `message` is in stderr.
void expect_refused_by_name(const std::string& flags, const std::string& message) {
  const CliResult bad = run_sphcut(kTinyCut + flags);
  EXPECT_NE(bad.exit_code, 0) << flags;
  EXPECT_NE(bad.err.find(message), std::string::npos) << bad.err;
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

// Every --solver switch takes what a switch flag takes, 0/1, true/false, on/off, yes/no in any case
// ("av_heating=true" had been refused as not a number under a help that said 0/1), and the help
// says so once for all of them.
TEST(CliOrthogonal, EverySolverSwitchTakesTheWordsOfASwitchFlag) {
  const nlohmann::json words = solver_settings(
      "--solver artificial_stress_closing=true,second_order_gradient=on,stress_estimate_from_actual_rate=YES,"
      "tool_shear_from_material=false,renormalise_momentum=Off,float_pairs=no,fused_renormalisation=0");
  EXPECT_EQ(words["artificial_stress_form"], "closing_pairs");
  EXPECT_EQ(words["second_order_gradient"], true);
  EXPECT_EQ(words["stress_estimate_from_actual_rate"], true);
  EXPECT_EQ(words["tool_shear_from_material"], false);
  EXPECT_EQ(words["renormalise_momentum"], false);
  EXPECT_EQ(words["pair_precision"], "double");
  EXPECT_EQ(words["fused_renormalisation"], false);
  for (const char* key :
       {"kernel_wendland", "renormalise", "renormalise_momentum", "av_heating", "artificial_stress_closing",
        "second_order_gradient", "heat_conduction", "thermal_softening", "rate_hardening",
        "tool_stress_from_material", "tool_shear_from_material", "stress_estimate_from_actual_rate",
        "float_pairs", "fused_renormalisation"}) {
    const CliResult r = run_sphcut(kTinyCut + "--solver " + key + "=maybe");
    EXPECT_EQ(r.exit_code, 2) << key << "\n" << r.err;
    EXPECT_EQ(r.err, std::string("error: invalid argument --solver ") + key +
                         ": must be 0 or 1 (or true/false, on/off, yes/no), got 'maybe'\n");
  }
  const CliResult number = run_sphcut(kTinyCut + "--solver cfl=true");  // a number key takes a number
  EXPECT_EQ(number.exit_code, 2) << number.err;
  EXPECT_NE(number.err.find("--solver cfl: must be a decimal number"), std::string::npos) << number.err;
  const CliResult help = run_sphcut("orthogonal run --help");
  std::string text;  // the help with its line breaks and indents folded to single spaces
  for (const char c : help.out)
    if (!(std::isspace(static_cast<unsigned char>(c)) && !text.empty() && text.back() == ' '))
      text += std::isspace(static_cast<unsigned char>(c)) ? ' ' : c;
  EXPECT_NE(text.find("switches, each 0 or 1 (or true/false, on/off, yes/no): av_heating, renormalise,"),
            std::string::npos)
      << help.out;
}

TEST(CliOrthogonal, RealisationSeedReachesTheSettingsAndIsValidated) {
  const CliResult r = run_sphcut(kTinyCut + "--realisation-seed 5 --format json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["settings"]["spec"]["realisation_seed"], 5);
  expect_refused_by_name("--realisation-seed -1", "--realisation-seed: must be in [0, 2147483647]");
}

// Run-control flags, law flags and --solver integers are checked by the flag before the progress
// bar is drawn; nothing is truncated, nothing typed is ignored.
TEST(CliOrthogonal, RunControlAndLawFlagsAreRefusedByNameBeforeAnyProgress) {
  const std::string not_h5 = ::testing::TempDir() + "sphcut_not_a_run_file.h5";
  std::ofstream(not_h5) << "root:x:0:0\n";
  std::istringstream tiny_cut(kTinyCut);  // the empty word comes right after its words
  const auto words =
      std::distance(std::istream_iterator<std::string>(tiny_cut), std::istream_iterator<std::string>());
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"--snapshots 0", "--snapshots: must be in [1, 1000], got 0"},
      {"--snapshots 99999999999", "--snapshots: must be in [1, 1000], got 99999999999"},
      {"--png-field bogus", "--png-field: must be von_mises, eps_p or temperature, got 'bogus'"},
      {"--png-field eps_p", "--png-field: colours the --png picture: give --png too"},
      {"--wear-angle-deg 5", "--wear-angle-deg: is the angle of a wear land: give the land's length too"},
      {"--wall-friction sticking --wall-friction-faces all",
       "--wall-friction-faces: needs a Coulomb bound on the wall"},
      {"--wall-friction 0.5x",
       "--wall-friction: must be a Coulomb coefficient in [0, 2] or 'sticking', got '0.5x'"},
      {"--conduction off --solver heat_conduction=1",
       "--solver heat_conduction: contradicts --conduction off"},
      {"--server localhost:99999",
       "--server: must be HOST:PORT with PORT in [1, 65535], got 'localhost:99999'"},
      {"--server a:b:c:1",  // had waited for gRPC's connect timeout
       "--server: must be HOST:PORT: 'a:b:c' is not a host name, an IPv4 address or an IPv6 address"},
      {"--server ::1:50051", "--server: must be HOST:PORT: '::1' is an IPv6 address: put it in brackets"},
      {"--server :50051",
       "--server: must be HOST:PORT: no HOST before the port (the server's machine, e.g. localhost:50051"},
      {"--restart " + not_h5,
       "--restart: not a run file of sphcut ('" + not_h5 + "' cannot be read as HDF5)\n"},
      {"--request-id x", "--request-id requires --server"},
      {"--wear-land-um 50 --wear-angle-deg 7",
       "--wear-angle-deg: must be in [-10, 7) (below the clearance angle), got 7"},
      {"--solver artificial_stress_n=2.5",
       "--solver artificial_stress_n: must be an integer in [1, 8], got 2.5"},
      {"--youngs-gpa 0", "--youngs-gpa: applies to a --jc law"},
      {"--poisson 0", "--poisson: applies to a --jc law"},
      {"''", "word " + std::to_string(words + 1) + " of the command line is empty"},
  };
  for (const auto& [flags, message] : cases) {
    const CliResult bad = run_sphcut(kTinyCut + flags);
    EXPECT_EQ(bad.exit_code, 2) << flags << "\n" << bad.err;
    EXPECT_NE(bad.err.find(message), std::string::npos) << flags << "\n" << bad.err;
    EXPECT_EQ(bad.err.find("orthogonal:"), std::string::npos) << flags << ": progress was drawn\n" << bad.err;
  }
  const CliResult missing =
      run_sphcut(kTinyCut + "--restart " + not_h5 + ".missing");  // not found, as before
  EXPECT_EQ(missing.exit_code, 3) << missing.err;
  EXPECT_NE(missing.err.find("error: not found: result file"), std::string::npos) << missing.err;
  const std::string law =
      "orthogonal run --jc a_mpa=496,b_mpa=310,n=0.3,c=0,m=1.2,tm_k=908,tr_k=293 --feed-um 100 --rake-deg 0 "
      "--clearance-deg 7 --edge-radius-um 10 --speed-m-per-s 10 ";
  const std::vector<std::pair<std::string, std::string>> law_cases = {
      {"--poisson 0.33 --density-kg-m3 2810", "--youngs-gpa: is required with --jc"},
      {"--youngs-gpa 0 --poisson 0.33 --density-kg-m3 2810", "--youngs-gpa: must be in (0, 2000], got 0"},
      {"--youngs-gpa 70 --poisson 0.33 --density-kg-m3 2810 --cp 0", "--cp: must be in (0, 100000], got 0"},
  };
  for (const auto& [flags, message] : law_cases) {
    const CliResult bad = run_sphcut(law + flags);
    EXPECT_EQ(bad.exit_code, 2) << flags << "\n" << bad.err;
    EXPECT_NE(bad.err.find(message), std::string::npos) << flags << "\n" << bad.err;
  }
  const std::string typed = "--youngs-gpa 70 --poisson 0.33 --density-kg-m3 2810";
  for (const auto& [jc, message] : std::vector<std::pair<std::string, std::string>>{
           {"m=1e30,tm_k=908,tr_k=293", "--jc m: must be in (0, 10], got 1e+30"},
           {"m=1.2,tm_k=1e30,tr_k=293", "--jc tm_k: must be in (0, 10000], got 1e+30"}}) {
    const CliResult bad = run_sphcut("orthogonal run --jc a_mpa=496,b_mpa=310,n=0.3,c=0," + jc +
                                     " --feed-um 100 --rake-deg 0 --clearance-deg 7 --edge-radius-um 10 "
                                     "--speed-m-per-s 10 " +
                                     typed);
    EXPECT_EQ(bad.exit_code, 2) << jc << "\n" << bad.err;
    EXPECT_NE(bad.err.find(message), std::string::npos) << jc << "\n" << bad.err;
  }
  const CliResult cold = run_sphcut(
      "orthogonal run --jc a_mpa=496,b_mpa=310,n=0.3,c=0,m=1.2,tm_k=908,tr_k=1000 --feed-um 100 --rake-deg 0 "
      "--clearance-deg 7 --edge-radius-um 10 --speed-m-per-s 10 --youngs-gpa 70 --poisson 0.33 --density-kg-m3 2810");
  EXPECT_NE(cold.err.find("--jc tm_k: must be above the room temperature tr_k, got 908 K <= 1000 K"),
            std::string::npos)
      << cold.err;
}

// The workpiece's margin and depth override the automatic sizing (whole lattice cells), leave the
// canonical spec alone when unset, and are refused by flag name out of range.
TEST(CliOrthogonal, WorkpieceMarginAndDepthSizeTheScene) {
  const CliResult r = run_sphcut(kTinyCut + "--workpiece-margin-um 700 --workpiece-depth-um 500 --format json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out)["settings"];
  const double dx_mm = 0.1 / 3;
  EXPECT_EQ(j["spec"]["workpiece_margin_um"], 700.0);
  EXPECT_EQ(j["spec"]["workpiece_depth_um"], 500.0);
  // length: cut 0.06 + margin 0.7 mm; height: feed 0.1 + depth 0.5 + 3 fixed rows; each rounded up
  // to whole cells (the automatic ones here: margin 15 dx = 0.5 mm, depth 10 dx = 0.33 mm)
  const double length_mm = j["derived"]["workpiece_length_mm"], height_mm = j["derived"]["workpiece_height_mm"];
  EXPECT_GE(length_mm, 0.76 - 1e-9);
  EXPECT_LT(length_mm, 0.76 + dx_mm);
  EXPECT_GE(height_mm, 0.6 + 3 * dx_mm - 1e-9);
  EXPECT_LT(height_mm, 0.6 + 4 * dx_mm);
  const CliResult plain = run_sphcut(kTinyCut + "--format json");
  ASSERT_EQ(plain.exit_code, 0) << plain.err;
  const auto p = nlohmann::json::parse(plain.out)["settings"];
  EXPECT_FALSE(p["spec"].contains("workpiece_margin_um"));
  EXPECT_LT(p["derived"]["workpiece_length_mm"].get<double>(), length_mm);
  EXPECT_LT(p["derived"]["workpiece_height_mm"].get<double>(), height_mm);
  expect_refused_by_name("--workpiece-margin-um -5", "--workpiece-margin-um: must be in [0, 50000]");
}

// The tool-wall backstop reaches the run's spec, and is refused by flag name with the analytic tool.
TEST(CliOrthogonal, ToolBackstopReachesTheSpecAndNeedsParticleContact) {
  const CliResult r = run_sphcut(kTinyCut + "--tool-backstop-dx 0.25 --format json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["settings"]["spec"]["tool_backstop_dx"], 0.25);
  expect_refused_by_name("--contact penalty --tool-backstop-dx 0.25",
                         "--tool-backstop-dx: applies only to --contact particles");
}

// The Mie-Grueneisen EOS runs a cut and is the run's law; a bad name is refused by flag.
TEST(CliOrthogonal, EosChoiceReachesTheRunsLaw) {
  const CliResult r = run_sphcut(kTinyCut + "--eos mie_gruneisen --format json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["settings"]["spec"]["material"]["eos"], "mie_gruneisen");
  EXPECT_GT(j["fc_n_per_mm"].get<double>(), 0);
  expect_refused_by_name("--eos ideal_gas", "--eos: must be 'linear' or 'mie_gruneisen'");
}

// The step budget reaches the run (reported beside the estimate, not in the spec's identity); a
// cut that cannot finish in it, or a budget out of range, is refused by flag before any step.
TEST(CliOrthogonal, MaxStepsReachesTheRunAndRefusesACutThatCannotFinish) {
  const CliResult r = run_sphcut(kTinyCut + "--max-steps 100000 --format json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["settings"]["derived"]["max_steps"], 100000);
  EXPECT_FALSE(j["settings"]["spec"].contains("max_steps"));
  EXPECT_GE(j["steps"].get<double>(), j["settings"]["derived"]["minimum_steps"].get<double>());
  expect_refused_by_name("--max-steps 10", "--max-steps: the cut needs at least");
  expect_refused_by_name("--max-steps 25000.5", "--max-steps: must be an integer in [1, 1e12], got 25000.5");
  const CliResult sci = run_sphcut(kTinyCut + "--max-steps 2e7 --format json");  // e-notation, as the help writes it
  ASSERT_EQ(sci.exit_code, 0) << sci.err;
  EXPECT_EQ(nlohmann::json::parse(sci.out)["settings"]["derived"]["max_steps"], 20000000);
  expect_refused_by_name("--max-steps 0", "--max-steps: must be an integer in [1, 1e12], got 0");
  const CliResult slow = run_sphcut(
      "orthogonal run --material AA7075-T6 --feed-um 50 --rake-deg 0 --clearance-deg 7 --edge-radius-um 20 "
      "--speed-m-per-s 0.001");
  EXPECT_EQ(slow.exit_code, 2) << slow.err;
  EXPECT_NE(slow.err.find("--max-steps: the cut needs at least 9.5"), std::string::npos) << slow.err;
  EXPECT_EQ(slow.err.find("orthogonal:"), std::string::npos) << slow.err;  // no progress bar: refused first
  // A speed that makes the count is named with the budget, as flags (it had read as --max-steps alone).
  const CliResult tiny = run_sphcut(
      "orthogonal run --material AA7075-T6 --feed-um 50 --rake-deg 0 --clearance-deg 7 --edge-radius-um 20 "
      "--speed-m-per-s 1e-30");
  EXPECT_EQ(tiny.exit_code, 2) << tiny.err;
  for (const char* part :
       {"error: invalid argument --max-steps: the cut needs at least ", " steps at --speed-m-per-s 1e-30 (",
        "with --velocity-scale 1,",
        "over the --max-steps budget of 20000000: raise --speed-m-per-s, "
        "--velocity-scale or --mass-scale, shorten the cut (--cut-length-mm), or raise --max-steps"})
    EXPECT_NE(tiny.err.find(part), std::string::npos) << part << "\n" << tiny.err;
}

// Outputs that cannot be written are refused by flag before the work, not after it.
TEST(CliOrthogonal, UnwritableOutputsAreRefusedBeforeTheWork) {
  const CliResult png = run_sphcut(kTinyCut + "--png /nonexistent-sphcut-dir/chip.png");
  EXPECT_EQ(png.exit_code, 2) << png.err;
  EXPECT_NE(png.err.find("--png: cannot write '/nonexistent-sphcut-dir/chip.png'"), std::string::npos) << png.err;
  EXPECT_EQ(png.err.find("orthogonal:"), std::string::npos) << png.err;  // no step was run
  const CliResult study = run_sphcut("study milling-convergence --cells-mm 0.16 --angle-steps-deg 4 --elements-mm 0.1 "
                                     "--png /nonexistent-sphcut-dir/z.png");
  EXPECT_EQ(study.exit_code, 2) << study.err;
  EXPECT_NE(study.err.find("--png: cannot write"), std::string::npos) << study.err;
  const CliResult stab = run_sphcut("study stability --cases 1 --out /nonexistent-sphcut-dir/f.json");
  EXPECT_EQ(stab.exit_code, 2) << stab.err;
  EXPECT_NE(stab.err.find("--out: cannot write"), std::string::npos) << stab.err;
}

// A --jc law runs the Mie-Grueneisen EOS with the Hugoniot constants it gives: AA7075-T6's law
// typed out with the library entry's s and gamma0 is the same cut, to the bit, as the library
// entry; without them, with one of the two, out of range or on a library material it is refused.
TEST(CliOrthogonal, ACustomLawRunsMieGruneisenWithTheHugoniotConstantsItGives) {
  const std::string typed =
      "orthogonal run --jc a_mpa=496,b_mpa=310,n=0.3,c=0,m=1.2,tm_k=908,tr_k=293 --youngs-gpa 71.7 --poisson 0.33 "
      "--density-kg-m3 2810 --cp 960 --conductivity 130 --feed-um 100 --rake-deg 0 --clearance-deg 7 "
      "--edge-radius-um 10 --speed-m-per-s 10 --velocity-scale 10 --particles-per-feed 3 --cut-length-mm 0.06 "
      "--threads 1 --eos mie_gruneisen ";
  const CliResult custom = run_sphcut(typed + "--hugoniot-s 1.34 --gruneisen-gamma0 2 --format json");
  const CliResult library = run_sphcut(kTinyCut + "--eos mie_gruneisen --format json");
  ASSERT_EQ(custom.exit_code, 0) << custom.err;
  ASSERT_EQ(library.exit_code, 0) << library.err;
  const auto c = nlohmann::json::parse(custom.out), l = nlohmann::json::parse(library.out);
  EXPECT_EQ(c["settings"]["spec"]["material"]["mg_s"], 1.34);
  EXPECT_EQ(c["settings"]["spec"]["material"]["eos"], "mie_gruneisen");
  EXPECT_EQ(c["fc_n_per_mm"].get<double>(), l["fc_n_per_mm"].get<double>());
  EXPECT_EQ(c["ft_n_per_mm"].get<double>(), l["ft_n_per_mm"].get<double>());
  auto refused = [](const std::string& args, const std::string& message) {
    const CliResult bad = run_sphcut(args);
    EXPECT_EQ(bad.exit_code, 2) << args;
    EXPECT_NE(bad.err.find(message), std::string::npos) << bad.err;
  };
  refused(typed, "--eos: mie_gruneisen needs the law's Hugoniot slope s and Grueneisen gamma0");
  refused(typed + "--hugoniot-s 1.34", "--gruneisen-gamma0: is required");
  refused(typed + "--hugoniot-s 7 --gruneisen-gamma0 2", "--hugoniot-s: must be in [0, 5], got 7");
  refused(kTinyCut + "--gruneisen-gamma0 2", "--gruneisen-gamma0: applies to a --jc law");
}

// Input the CLI used to take silently: an empty value (read as 0), a key given twice (the last
// won), a --solver switch that is not 0 or 1, law constants beside a library material (ignored),
// an empty item in a number list (skipped), and API defaults typed as 0 (clearance 0 ran at 7 deg,
// --max-steps 0 at the default budget). Each is refused by flag before any work.
TEST(CliOrthogonal, InputOnceTakenSilentlyIsRefusedByFlag) {
  const std::vector<std::pair<std::string, std::string>> refused = {
      {kTinyCut + "--velocity-scale ''", "--velocity-scale: empty value"},
      {kTinyCut + "--velocity-scale=", "--velocity-scale: empty value"},
      {kTinyCut + "--solver cfl=0.2,cfl=0.3", "--solver cfl: is given twice"},
      {kTinyCut + "--solver av_heating=2",
       "--solver av_heating: must be 0 or 1 (or true/false, on/off, yes/no), got '2'"},
      {kTinyCut + "--poisson 0.6", "--poisson: applies to a --jc law"},
      {kTinyCut + "--cp 900", "--cp: applies to a --jc law"},
      {"study convergence --material AA7075-T6 --feed-um 50 --rake-deg 0 --edge-radius-um 20 --speed-m-per-s "
       "10 "
       "--particles-per-feed 4,,6",
       "--particles-per-feed: has an empty item"},
      {"jobs submit --material AA7075-T6 --feed-um 100 --clearance-deg 0",
       "--clearance-deg: must be in (0, 45)"},
      {"jobs submit --material AA7075-T6 --feed-um 100 --max-steps 0",
       "--max-steps: must be an integer in [1, 1e12], got 0"}};
  for (const auto& [args, message] : refused) {
    const CliResult r = run_sphcut(args);
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.err;
    EXPECT_NE(r.err.find(message), std::string::npos) << args << "\n" << r.err;
  }
}

// The penetration floor reaches the run's spec and reports its count, and is refused by flag name
// out of range or with the analytic tool.
TEST(CliOrthogonal, PenetrationStopReachesTheSpecAndNeedsParticleContact) {
  const CliResult r = run_sphcut(kTinyCut + "--penetration-stop-dx 0.25 --format json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["settings"]["spec"]["penetration_stop_dx"], 0.25);
  EXPECT_GE(j["penetration_stops"].get<long>(), 0);
  expect_refused_by_name("--penetration-stop-dx 1.5", "--penetration-stop-dx: must be in [0, 1]");
  expect_refused_by_name("--contact penalty --penetration-stop-dx 0.25",
                         "--penetration-stop-dx: applies only to --contact particles");
}

// Wall friction reaches the run's spec, reports what it bounded, and is refused by flag name.
TEST(CliOrthogonal, WallFrictionReachesTheSpecAndReportsItsWall) {
  const CliResult r = run_sphcut(kTinyCut + "--wall-friction 0.4 --format json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["settings"]["spec"]["wall_friction"], 0.4);
  EXPECT_EQ(j["settings"]["spec"]["wall_friction_faces"], "flank");
  ASSERT_TRUE(j.contains("wall_friction"));
  EXPECT_GT(j["wall_friction"]["bounded_particles"].get<double>(), 0);
  EXPECT_GE(j["wall_friction"]["slipping_per_step"].get<double>(), j["wall_friction"]["released_per_step"].get<double>());
  // the default: 0.5 on the flank, reported as such
  const CliResult plain = run_sphcut(kTinyCut + "--format json");
  ASSERT_EQ(plain.exit_code, 0) << plain.err;
  const auto p = nlohmann::json::parse(plain.out);
  EXPECT_EQ(p["settings"]["spec"]["wall_friction"], 0.5);
  EXPECT_EQ(p["settings"]["derived"]["tool_wall"], "coulomb mu 0.5 on the flank, sticking elsewhere");
  EXPECT_GT(p["wall_friction"]["bounded_particles"].get<double>(), 0);
  // the sticking wall: no bound, none reported
  const CliResult stick = run_sphcut(kTinyCut + "--wall-friction sticking --format json");
  ASSERT_EQ(stick.exit_code, 0) << stick.err;
  const auto s = nlohmann::json::parse(stick.out);
  EXPECT_FALSE(s.contains("wall_friction"));
  EXPECT_FALSE(s["settings"]["spec"].contains("wall_friction"));
  EXPECT_EQ(s["settings"]["derived"]["tool_wall"], "sticking");
  expect_refused_by_name("--wall-friction 3", "--wall-friction: must be in [0, 2]");
  expect_refused_by_name("--contact penalty --wall-friction sticking",
                         "--wall-friction: the sticking wall is the tool particles'");
  expect_refused_by_name("--contact penalty --wall-friction 0.4", "--wall-friction: bounds the tool particles' wall");
  expect_refused_by_name("--wall-friction 0.4 --wall-friction-faces rake",
                         "--wall-friction-faces: must be 'flank', 'all', 'no_adhesion' or 'release'");
}

// The tool's thermal boundary reaches the settings (in the spec only when not the sink: the key stays)
// and the run's tool temperature; a bad mode and the penalty contact are refused by the flag's name.
TEST(CliOrthogonal, ToolThermalReachesTheSettingsAndIsValidated) {
  const CliResult carbide = run_sphcut(kTinyCut + "--tool-thermal carbide --conduction on --format json");
  ASSERT_EQ(carbide.exit_code, 0) << carbide.err;
  const auto c = nlohmann::json::parse(carbide.out);
  EXPECT_EQ(c["settings"]["spec"]["tool_thermal"], "carbide");
  EXPECT_EQ(c["settings"]["economy"]["tool_thermal"], "carbide");
  EXPECT_GE(c["settings"]["derived"]["tool_layers"].get<int>(), 3);
  EXPECT_GT(c["tool_max_temperature_k"].get<double>(), 293.0);
  const CliResult sink = run_sphcut(kTinyCut + "--format json");
  ASSERT_EQ(sink.exit_code, 0) << sink.err;
  const auto s = nlohmann::json::parse(sink.out);
  EXPECT_FALSE(s["settings"]["spec"].contains("tool_thermal"));
  EXPECT_EQ(s["tool_heat_fraction"], 0.0);
  expect_refused_by_name("--tool-thermal copper",
                         "--tool-thermal: must be 'sink', 'carbide', 'insulated' or 'custom'");
  expect_refused_by_name("--contact penalty --tool-thermal carbide",
                         "--tool-thermal: needs --contact particles");
  // a tool of the user's own: its three properties, each checked by its flag
  const CliResult hss =
      run_sphcut(kTinyCut +
                 "--tool-thermal custom --tool-conductivity-w-per-m-k 25 --tool-density-kg-m3 8100 "
                 "--tool-cp-j-per-kg-k 420 --conduction on --format json");
  ASSERT_EQ(hss.exit_code, 0) << hss.err;
  const auto h = nlohmann::json::parse(hss.out);
  EXPECT_EQ(h["settings"]["spec"]["tool"]["conductivity_w_per_m_k"], 25.0);
  EXPECT_GT(h["tool_max_temperature_k"].get<double>(), 293.0);
  expect_refused_by_name("--tool-density-kg-m3 8100",
                         "--tool-density-kg-m3: is a property of the --tool-thermal 'custom' tool");
  expect_refused_by_name("--tool-thermal custom --tool-conductivity-w-per-m-k 25 --tool-density-kg-m3 8100",
                         "--tool-cp-j-per-kg-k: must be in (0, 100000]");
}

// The spall limit reaches the run's solver settings in MPa (absent when off: the cache key stays),
// and a negative one is refused by its key.
TEST(CliOrthogonal, TensionCutoffReachesTheSettingsAndIsValidated) {
  EXPECT_EQ(solver_settings("--solver tension_cutoff_mpa=1500")["tension_cutoff_mpa"], 1500.0);
  EXPECT_FALSE(solver_settings("").contains("tension_cutoff_mpa"));
  expect_refused_by_name("--solver tension_cutoff_mpa=-5", "--solver tension_cutoff_mpa: must be in [0, 100000]");
}

// The energy ledger in the JSON closes to the reported imbalance: the terms are the solver's own.
TEST(CliOrthogonal, EnergyLedgerTermsCloseToTheReportedImbalance) {
  const CliResult r = run_sphcut(kTinyCut + "--format json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  const auto& e = j["energy_ledger_mj_per_mm"];
  const double work = e["tool_work"];
  ASSERT_GT(work, 0);  // the tool does work on the material
  EXPECT_GT(e["plastic_dissipation"].get<double>(), 0.2 * work);  // a cut: most of it is plastic
  const double change = e["kinetic_change"].get<double>() + e["elastic_change"].get<double>() +
                        e["plastic_dissipation"].get<double>() + e["return_mapping"].get<double>() -
                        e["trial_estimate"].get<double>() + e["artificial_dissipation"].get<double>() +
                        e["contact_dissipation"].get<double>() + e["void_opening"].get<double>();
  EXPECT_NEAR(std::abs(work - change) / work, j["energy_imbalance"].get<double>(), 1e-9);
}

// The force split by tool face is in the JSON (one object per face, summing to Fc and Ft) and in
// the CSV (one row per face and component).
TEST(CliOrthogonal, ToolFaceForcesAreReportedInJsonAndCsv) {
  const CliResult r = run_sphcut(kTinyCut + "--format json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  const auto& faces = j["tool_faces"];
  ASSERT_EQ(faces.size(), 3u);
  double fc = 0, ft = 0;
  for (const char* face : {"rake_face", "cutting_edge", "clearance_face"}) {
    ASSERT_TRUE(faces.contains(face)) << face;
    fc += faces[face]["fc_n_per_mm"].get<double>();
    ft += faces[face]["ft_n_per_mm"].get<double>();
  }
  EXPECT_NEAR(fc, j["fc_n_per_mm"].get<double>(), 1e-9 * std::abs(j["fc_n_per_mm"].get<double>()));
  EXPECT_NEAR(ft, j["ft_n_per_mm"].get<double>(), 1e-9 * std::abs(j["ft_n_per_mm"].get<double>()));
  const CliResult csv = run_sphcut(kTinyCut + "--format csv");
  ASSERT_EQ(csv.exit_code, 0) << csv.err;
  EXPECT_NE(csv.out.find("\ntool_faces.clearance_face.fc_n_per_mm,"), std::string::npos) << csv.out;
  EXPECT_EQ(csv.out.find("\ntool_faces,"), std::string::npos);
}

// A particle tool's edge meets the material as a radius of at least half a spacing (its particles
// sit half a spacing inside the surface, the material's half a spacing outside). kTinyCut's 10 um
// edge at dx 33.3 um is one: the run says so. The penalty tool keeps its radius.
TEST(CliOrthogonal, AnEdgeUnderHalfASpacingIsReportedAsBlunted) {
  const CliResult j = run_sphcut(kTinyCut + "--format json");
  ASSERT_EQ(j.exit_code, 0) << j.err;
  const auto js = nlohmann::json::parse(j.out);
  EXPECT_NEAR(js["effective_edge_radius_um"].get<double>(), 50.0 / 3, 1e-9);
  EXPECT_NEAR(js["settings"]["derived"]["edge_radius_over_dx"].get<double>(), 0.3, 1e-12);
  const CliResult table = run_sphcut(kTinyCut);
  ASSERT_EQ(table.exit_code, 0) << table.err;
  EXPECT_NE(table.out.find("note: the edge radius is 0.30 particle spacings, so the particle tool's edge meets the "
                           "material as a 16.7 um radius"),
            std::string::npos)
      << table.out;
  const CliResult penalty = run_sphcut(kTinyCut + "--contact penalty --friction 0.3");
  ASSERT_EQ(penalty.exit_code, 0) << penalty.err;
  EXPECT_EQ(penalty.out.find("note: the edge radius"), std::string::npos) << penalty.out;
  std::string fine_cut = kTinyCut;
  fine_cut.replace(fine_cut.find("--particles-per-feed 3"), 22, "--particles-per-feed 6");  // dx 16.7 um
  const CliResult fine = run_sphcut(fine_cut + "--format json");
  ASSERT_EQ(fine.exit_code, 0) << fine.err;
  EXPECT_DOUBLE_EQ(nlohmann::json::parse(fine.out)["effective_edge_radius_um"].get<double>(), 10.0);
}

// The characterisation refuses a bad ensemble size by name before any run starts.
TEST(CliStudy, CharacterisationRefusesZeroRealisationsByName) {
  const CliResult r = run_sphcut("study characterisation --realisations 0");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("realisations"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("[1, 1000]"), std::string::npos) << r.err;
}

// A custom law with the TANH softening: its four constants reach the run's settings, a partial set
// and an out-of-range constant are refused by key, and a plain --jc law carries no "tanh" (its key).
TEST(CliOrthogonal, TanhSofteningConstantsReachTheLawAndAreValidatedByKey) {
  const std::string jc =
      "orthogonal run --jc a_mpa=862,b_mpa=331,n=0.34,c=0.012,m=0.8,tm_k=1836,tr_k=298";
  const std::string rest =
      " --youngs-gpa 110 --poisson 0.35 --density-kg-m3 4430 --cp 553 --conductivity 7.1 --feed-um 100 --rake-deg 0 "
      "--clearance-deg 7 --edge-radius-um 10 --speed-m-per-s 10 --velocity-scale 10 --particles-per-feed 3 "
      "--cut-length-mm 0.06 --threads 1 --format json";
  const CliResult soft = run_sphcut(jc + ",tanh_a=1.1,tanh_b=0.4,tanh_c=12,tanh_d=1" + rest);
  ASSERT_EQ(soft.exit_code, 0) << soft.err;
  const auto law = nlohmann::json::parse(soft.out)["settings"]["spec"]["material"]["jc"];
  EXPECT_EQ(law["tanh"], (nlohmann::json{{"a", 1.1}, {"b", 0.4}, {"c", 12.0}, {"d", 1.0}}));
  const CliResult plain = run_sphcut(jc + rest);
  ASSERT_EQ(plain.exit_code, 0) << plain.err;
  EXPECT_FALSE(nlohmann::json::parse(plain.out)["settings"]["spec"]["material"]["jc"].contains("tanh"));
  const CliResult partial = run_sphcut(jc + ",tanh_a=1.1,tanh_b=0.4,tanh_d=1" + rest);
  EXPECT_NE(partial.exit_code, 0);
  EXPECT_NE(partial.err.find("--jc tanh_c: is required"), std::string::npos) << partial.err;
  const CliResult zero = run_sphcut(jc + ",tanh_a=1.1,tanh_b=0.4,tanh_c=0,tanh_d=1" + rest);
  EXPECT_NE(zero.exit_code, 0);
  EXPECT_NE(zero.err.find("--jc tanh_c: must be in [1e-06, 50]"), std::string::npos) << zero.err;
  // The library lists the softening law with its constants.
  const CliResult lib = run_sphcut("materials list --format json");
  ASSERT_EQ(lib.exit_code, 0) << lib.err;
  bool listed = false;
  for (const auto& m : nlohmann::json::parse(lib.out))
    if (m["name"] == "Ti6Al4V-TANH") listed = m["jc"]["tanh"]["c"] == 12.0;
  EXPECT_TRUE(listed);
}

TEST(CliOrthogonal, UnknownSolverKeyIsRefusedByName) {
  const CliResult r = run_sphcut(kTinyCut + "--solver artificial_stress_closed=1");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("artificial_stress_closed"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace sphcut::cli_test
