// The CLI's --server paths send what the in-process flags describe: `orthogonal run --server`,
// `jobs submit` and `characterize` pass heat, scene-economy and --solver options to a real
// sphcutd (synthetic runner), and they come back in the run's settings and the cache key.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "server_process.hpp"
#include "tests/unit/cli/cli_runner.hpp"

namespace sphcut::testing {
namespace {

using cli_test::run_sphcut;

class CliRemoteSettingsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::string name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    server_ = std::make_unique<ServerProcess>(
        fresh_data_dir(name), std::vector<std::string>{"--runner", "synthetic", "--synthetic-run-ms", "50"});
  }
  // The job JSON a command printed (--format json), or null with the failure reported.
  nlohmann::json job_json(const std::string& args) {
    const auto r = run_sphcut(args + " --server " + server_->address() + " --format json");
    EXPECT_EQ(r.exit_code, 0) << args << "\n" << r.err;
    return r.exit_code == 0 ? nlohmann::json::parse(r.out) : nlohmann::json();
  }
  static nlohmann::json settings_spec(const nlohmann::json& job) {
    return nlohmann::json::parse(job["orthogonal_result"]["settings_json"].get<std::string>())["spec"];
  }
  std::unique_ptr<ServerProcess> server_;
};

const std::string kCut = "--material AA7075-T6 --rake-deg 0 --edge-radius-um 20 --speed-m-per-s 10";

TEST_F(CliRemoteSettingsTest, OrthogonalRunAndJobsSubmitPassEveryKindOfOption) {
  const auto run = job_json("orthogonal run " + kCut +
                            " --clearance-deg 7 --feed-um 100 --threads 1"
                            " --velocity-scale-thermal none --conduction on --steady-stop-tol 0.05"
                            " --active-zone-feeds 5 --solver cfl=0.2,artificial_stress_closing=1,av_beta=0");
  ASSERT_FALSE(run.is_null());
  const auto spec = settings_spec(run);
  EXPECT_EQ(spec["velocity_scale_thermal"], "none");
  EXPECT_EQ(spec["conduction"], "on");
  EXPECT_EQ(spec["steady_stop_tol"], 0.05);
  EXPECT_EQ(spec["active_zone_feeds"], 5.0);
  EXPECT_EQ(spec["solver"]["cfl"], 0.2);
  EXPECT_EQ(spec["solver"]["av_beta"], 0.0);
  EXPECT_EQ(spec["solver"]["artificial_stress_form"], "closing_pairs");

  const auto submitted = job_json("jobs submit " + kCut +
                                  " --feed-um 100 --conduction off"
                                  " --solver xsph_eps=0,kernel_wendland=0,heat_conduction=0");
  ASSERT_FALSE(submitted.is_null());
  const auto s2 = settings_spec(submitted);
  EXPECT_EQ(s2["solver"]["xsph_eps"], 0.0);
  EXPECT_EQ(s2["solver"]["kernel"], "cubic");
  EXPECT_EQ(s2["conduction"], "off");
}

TEST_F(CliRemoteSettingsTest, BadOptionsNameTheFlag) {
  // Checked before anything is sent, with the in-process run's messages.
  auto r = run_sphcut("orthogonal run " + kCut + " --clearance-deg 7 --feed-um 100 --solver cfl=2 --server " +
                      server_->address());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("--solver cfl"), std::string::npos) << r.err;
  r = run_sphcut("orthogonal run " + kCut + " --clearance-deg 7 --feed-um 100 --out x.h5 --server " +
                 server_->address());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("--out"), std::string::npos) << r.err;
  // The service's message names the API field; the CLI names the flag it came from.
  const std::vector<std::pair<std::string, std::string>> refused = {
      {"characterize " + kCut + " --feeds-um 50,200 --conduction sometimes", "--conduction: must be"},
      {"characterize " + kCut + " --feeds-um 50,200 --particles-per-feed 1",
       "--particles-per-feed: must be in [2, 40]"},
      {"characterize " + kCut + " --feeds-um 50,200 --solver cfl=2", "--solver cfl: must be in"},
      {"characterize " + kCut + " --feeds-um 50,0", "--feeds-um: must be in [1, 5000]"},
      // one request cannot queue days of runs: at most 50 feeds and 2000 runs
      {"characterize " + kCut + " --feeds-um " +
           [] {
             std::string feeds = "10";
             for (int f = 11; f <= 60; ++f) feeds += "," + std::to_string(f);
             return feeds;
           }(),
       "--feeds-um: at most 50 feeds, got 51"},
      {"characterize " + kCut + " --feeds-um 50,100,150 --realisations 1000",
       "--realisations: feeds x realisations must be at most 2000 runs, got 3 x 1000"},
      {"characterize --material AA7075-T6 --rake-deg 60 --feeds-um 50,200", "--rake-deg: must be in"},
      {"jobs submit " + kCut + " --feed-um 100 --max-steps 10", "--max-steps: the cut needs at least"},
      // the step count a tiny speed makes names the speed, in the flags' words
      {"jobs submit --material AA7075-T6 --feed-um 100 --speed-m-per-s 1e-30",
       "steps at --speed-m-per-s 1e-30 ("},
      {"characterize --material AA7075-T6 --feeds-um 50,200 --speed-m-per-s 1e-30",
       "over the --max-steps budget of 20000000: raise --speed-m-per-s, --velocity-scale or --mass-scale"},
      // the API's 0 means its default speed; typed, it is refused
      {"jobs submit --material AA7075-T6 --feed-um 100 --speed-m-per-s 0",
       "--speed-m-per-s: must be in (0, "},
      {"characterize --material AA7075-T6 --feeds-um 50,200 --speed-m-per-s 0",
       "--speed-m-per-s: must be in (0, "}};
  for (const auto& [args, message] : refused) {
    r = run_sphcut(args + " --server " + server_->address());
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.err;
    EXPECT_NE(r.err.find(message), std::string::npos) << args << "\n" << r.err;
  }
  r = run_sphcut("jobs submit " + kCut + " --solver cfl_typo=1 --server " + server_->address());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("cfl_typo"), std::string::npos) << r.err;
}

TEST_F(CliRemoteSettingsTest, CharacterizeKeysTheCacheBySolverOptions) {
  const auto plain = job_json("characterize " + kCut + " --feeds-um 50,200");
  const auto finer = job_json("characterize " + kCut + " --feeds-um 50,200 --solver cfl=0.2");
  ASSERT_FALSE(plain.is_null());
  ASSERT_FALSE(finer.is_null());
  EXPECT_FALSE(finer.value("cache_hit", false));
  const std::string a = plain["coefficient_set"]["name"], b = finer["coefficient_set"]["name"];
  EXPECT_NE(a, b);
  const auto again = job_json("characterize " + kCut + " --feeds-um 50,200 --solver cfl=0.2 --threads 1");
  ASSERT_FALSE(again.is_null());
  EXPECT_TRUE(again.value("cache_hit", false));
  EXPECT_EQ(again["coefficient_set"]["name"], b);
}

const std::string kTable6Cut =
    "milling predict --cutter ball --diameter-mm 8 --flutes 2 --helix-deg 30 --feed-per-tooth-mm 0.15 "
    "--axial-depth-mm 2";

// milling predict --material: the service's fields are named as the flags typed (edge.rake_deg had
// been printed), a missing set says which sphcut command makes it (not the API's
// characterize_if_missing), and a material the library lacks is the library's refusal, not a
// missing set.
TEST_F(CliRemoteSettingsTest, MillingFromTheCacheNamesItsFlagsAndTheCommandThatMakesTheSet) {
  const std::string server = " --server " + server_->address();
  const std::vector<std::pair<std::string, std::string>> refused = {
      {" --material AA7075-T6 --rake-deg 1e30",
       "error: invalid argument --rake-deg: must be in (-45, 45), got 1e+30\n"},
      {" --material AA7075-T6 --edge-radius-um -1",
       "error: invalid argument --edge-radius-um: must be in [0, 1000], got -1\n"}};
  for (const auto& [args, message] : refused) {
    const auto r = run_sphcut(kTable6Cut + args + server);
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.err;
    EXPECT_EQ(r.err, message) << args;
  }
  const auto bogus = run_sphcut(kTable6Cut + " --material Bogus" + server);
  EXPECT_EQ(bogus.exit_code, 3) << bogus.err;
  EXPECT_NE(bogus.err.find("material 'Bogus' is not in the library; known: "), std::string::npos)
      << bogus.err;

  const auto missing = run_sphcut(kTable6Cut + " --material AA7075-T6 --edge-radius-um 20" + server);
  EXPECT_EQ(missing.exit_code, 4) << missing.err;
  EXPECT_EQ(missing.err.find("characterize_if_missing"), std::string::npos) << missing.err;
  const std::string hint =
      "sphcut characterize --material AA7075-T6 --rake-deg 0 --edge-radius-um 20" + server;
  EXPECT_NE(missing.err.find("characterise it first with `" + hint + "`"), std::string::npos) << missing.err;
  // The command it names makes the set the prediction then uses.
  ASSERT_EQ(run_sphcut(hint.substr(std::string("sphcut ").size()) + " --format json").exit_code, 0);
  const auto predicted =
      run_sphcut(kTable6Cut + " --material AA7075-T6 --edge-radius-um 20 --format json" + server);
  ASSERT_EQ(predicted.exit_code, 0) << predicted.err;
  EXPECT_EQ(nlohmann::json::parse(predicted.out).at("fx_n").size(), 360u);
}

// A material the library lacks is not found (it had listed nothing, exit 0), as milling predict's.
TEST_F(CliRemoteSettingsTest, CoefficientsListOfAMaterialTheLibraryLacksIsNotFound) {
  const auto bogus = run_sphcut("coefficients list --material Bogus --server " + server_->address());
  EXPECT_EQ(bogus.exit_code, 3) << bogus.err;
  EXPECT_EQ(bogus.err.rfind("error: not found: material 'Bogus' is not in the library; known: ", 0), 0u)
      << bogus.err;
  EXPECT_EQ(bogus.out, "");
  const auto known = run_sphcut("coefficients list --material Ti6Al4V --server " + server_->address());
  EXPECT_EQ(known.exit_code, 0) << known.err;
  EXPECT_NE(known.out.find("no coefficient sets cached"), std::string::npos) << known.out;
}

// Watching a job that is not there is its error alone (a "0.0% failed" progress line had come first).
TEST_F(CliRemoteSettingsTest, WatchingAJobThatIsNotThereDrawsNoProgress) {
  const auto malformed = run_sphcut("jobs watch jobs/0 --server " + server_->address());
  EXPECT_EQ(malformed.exit_code, 2) << malformed.err;
  EXPECT_EQ(malformed.err.rfind("error: invalid argument name: must be 'jobs/{id}'", 0), 0u) << malformed.err;
  const auto unknown = run_sphcut("jobs watch jobs/99 --server " + server_->address());
  EXPECT_EQ(unknown.exit_code, 3) << unknown.err;
  EXPECT_EQ(unknown.err, "error: not found: no job jobs/99\n");
}

// Without --material the prediction runs here from the coefficients given: the flags that pick a
// cached set, or the service and store to ask, had been ignored unsaid (rc 0).
TEST(CliMillingLocal, FlagsOfTheCachedSetAreRefusedWithoutMaterial) {
  const std::string coefficients = " --coefficients ktc=1000,krc=400,kac=0,kte=0,kre=0,kae=0";
  for (const char* flag : {"--rake-deg 1e30", "--edge-radius-um -5", "--server bogus:1",
                           "--data-dir /nonexistent", "--rake-deg 0"}) {
    const auto r = run_sphcut(kTable6Cut + coefficients + " " + flag);
    EXPECT_EQ(r.exit_code, 2) << flag << ": " << r.err;
    const std::string name = std::string(flag).substr(0, std::string(flag).find(' '));
    EXPECT_EQ(r.err.rfind("error: invalid argument " + name + ": applies with --material only", 0), 0u)
        << r.err;
  }
  EXPECT_EQ(run_sphcut(kTable6Cut + coefficients).exit_code, 0);
}

// The edge a cached set is looked up by is checked before the store is opened (a store that is
// not there had been reported first, exit 3, for a --rake-deg no cut has).
TEST(CliMillingLocal, TheCachedSetsEdgeIsCheckedBeforeTheStore) {
  for (const auto& [flag, message] : std::vector<std::pair<std::string, std::string>>{
           {"--rake-deg 1e30", "error: invalid argument --rake-deg: must be in (-45, 45), got 1e+30\n"},
           {"--edge-radius-um -1",
            "error: invalid argument --edge-radius-um: must be in [0, 1000], got -1\n"}}) {
    const auto r = run_sphcut(kTable6Cut + " --material AA7075-T6 --data-dir /nonexistent " + flag);
    EXPECT_EQ(r.exit_code, 2) << flag << ": " << r.err;
    EXPECT_EQ(r.err, message) << flag;
  }
}

// SPHCUT_DATA_DIR set but empty had meant the default store, unsaid: it is refused by name.
TEST(CliLocalStore, AnEmptySphcutDataDirIsRefusedByName) {
  const char* inherited = std::getenv("SPHCUT_DATA_DIR");
  const std::optional<std::string> saved = inherited ? std::optional<std::string>(inherited) : std::nullopt;
  ::setenv("SPHCUT_DATA_DIR", "", 1);
  const auto list = run_sphcut("coefficients list");
  const auto submit = run_sphcut("jobs submit --runner synthetic " + kCut + " --feed-um 100");
  const std::string store = fresh_data_dir("CliEmptyDataDir");
  const auto given =
      run_sphcut("jobs submit --runner synthetic --data-dir " + store + " " + kCut + " --feed-um 100");
  if (saved)  // the test process's own value, back as it was
    ::setenv("SPHCUT_DATA_DIR", saved->c_str(), 1);
  else
    ::unsetenv("SPHCUT_DATA_DIR");
  for (const auto& r : {list, submit}) {
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_EQ(
        r.err,
        "error: invalid argument SPHCUT_DATA_DIR: is set but empty: name a directory, or unset it for the "
        "default ~/.local/share/sphcut\n");
  }
  EXPECT_EQ(given.exit_code, 0) << given.err;  // --data-dir wins: the variable is not read
}

// A coefficient set's name is 'coefficients/' and 16 lowercase hex digits: another is bad input
// named as the argument (as jobs get's), not a set that is missing; --format is read first.
TEST(CliLocalStore, CoefficientsGetRefusesAMalformedNameAndFormatFirst) {
  const std::string store = (std::filesystem::path(fresh_data_dir("CliCoefficientsGet")) / "store").string();
  ASSERT_EQ(run_sphcut("jobs submit --data-dir " + store + " --runner synthetic " + kCut + " --feed-um 100")
                .exit_code,
            0);
  for (const char* name : {"bogus", "jobs/1", "coefficients/0123456789ABCDEF", "coefficients/0123"}) {
    const auto r = run_sphcut(std::string("coefficients get ") + name + " --data-dir " + store);
    EXPECT_EQ(r.exit_code, 2) << name << ": " << r.err;
    EXPECT_EQ(r.err.rfind("error: invalid argument name: must be 'coefficients/{hash}'", 0), 0u) << r.err;
  }
  const auto unknown = run_sphcut("coefficients get coefficients/0123456789abcdef --data-dir " + store);
  EXPECT_EQ(unknown.exit_code, 3) << unknown.err;
  for (const char* format : {"bogus", "csv"}) {  // csv had printed the table
    const auto r =
        run_sphcut(std::string("coefficients get bogus --data-dir /nonexistent --format ") + format);
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_EQ(r.err, std::string("error: invalid argument --format: must be table or json, got '") + format + "'\n");
  }
}

TEST(CliLocalStore, ReadOnlyCommandsLeaveNoStoreBehindAMistypedDataDir) {
  const std::filesystem::path root = fresh_data_dir("CliLocalStore");
  const std::string missing = (root / "typo").string();
  for (const char* cmd :
       {"jobs list", "jobs get jobs/1", "jobs cancel jobs/1", "jobs watch jobs/1", "coefficients list",
        "milling predict --material AA7075-T6 --edge-radius-um 20 --cutter ball --diameter-mm 8 --flutes 2 "
        "--helix-deg 30 --feed-per-tooth-mm 0.15 --axial-depth-mm 2"}) {
    const auto r = run_sphcut(std::string(cmd) + " --data-dir " + missing);
    EXPECT_EQ(r.exit_code, 3) << cmd << ": " << r.err;
    EXPECT_NE(r.err.find("--data-dir: no sphcut store in '" + missing + "'"), std::string::npos) << r.err;
  }
  EXPECT_FALSE(std::filesystem::exists(missing));
  const std::string file = (root / "a_file").string();
  std::ofstream(file) << "x";
  const auto not_dir =
      run_sphcut("jobs submit --data-dir " + file + " --runner synthetic " + kCut + " --feed-um 100");
  EXPECT_EQ(not_dir.exit_code, 2) << not_dir.err;
  EXPECT_NE(not_dir.err.find("--data-dir: '" + file + "' exists and is not a directory"), std::string::npos)
      << not_dir.err;
  // A store made by a run: the read-only commands find it; job names and page sizes as typed.
  const std::string store = (root / "store").string();
  const auto submitted = run_sphcut("jobs submit --data-dir " + store + " --runner synthetic " + kCut +
                                    " --feed-um 100 --format json");
  ASSERT_EQ(submitted.exit_code, 0) << submitted.err;
  EXPECT_EQ(run_sphcut("jobs get jobs/1 --data-dir " + store).exit_code, 0);
  const auto late = run_sphcut("jobs cancel jobs/1 --data-dir " + store);  // idempotent, but said
  EXPECT_EQ(late.exit_code, 0) << late.err;
  EXPECT_NE(late.err.find("note: jobs/1 had already finished (SUCCEEDED): nothing was cancelled"),
            std::string::npos)
      << late.err;
  const auto padded = run_sphcut("jobs get jobs/01 --data-dir " + store);
  EXPECT_EQ(padded.exit_code, 2) << padded.err;
  EXPECT_NE(padded.err.find("jobs/{id}"), std::string::npos) << padded.err;
  const auto page = run_sphcut("jobs list --page-size 0 --data-dir " + store);
  EXPECT_EQ(page.exit_code, 2);
  EXPECT_NE(page.err.find("--page-size: must be in [1, 1000], got 0"), std::string::npos) << page.err;
  EXPECT_EQ(run_sphcut("jobs list --page-size 1 --data-dir " + store).exit_code, 0);
  // A --solver key may not undo the flag typed for the same option; a server keeps its own store.
  for (const auto& [flags, message] : std::vector<std::pair<std::string, std::string>>{
           {"--kernel cubic --solver kernel_wendland=1",
            "--solver kernel_wendland: contradicts --kernel cubic"},
           {"--conduction on --solver heat_conduction=0",
            "--solver heat_conduction: contradicts --conduction on"}}) {
    const auto r = run_sphcut("jobs submit --data-dir " + store + " --runner synthetic " + kCut +
                              " --feed-um 100 " + flags);
    EXPECT_EQ(r.exit_code, 2) << flags << ": " << r.err;
    EXPECT_NE(r.err.find(message), std::string::npos) << r.err;
  }
  const auto both = run_sphcut("jobs list --server 127.0.0.1:1 --data-dir " + store);
  EXPECT_EQ(both.exit_code, 2);
  EXPECT_NE(both.err.find("--server excludes --data-dir"), std::string::npos) << both.err;
  const auto unspecified = run_sphcut("jobs list --state UNSPECIFIED --data-dir " + store);  // the API's "any"
  EXPECT_EQ(unspecified.exit_code, 2);
  EXPECT_NE(unspecified.err.find("--state: must be one of QUEUED"), std::string::npos) << unspecified.err;
  // --format is checked before a job is made: the store still holds one job.
  const auto csv = run_sphcut("jobs submit --data-dir " + store + " --runner synthetic " + kCut +
                              " --feed-um 100 --format csv");
  EXPECT_EQ(csv.exit_code, 2);
  EXPECT_NE(csv.err.find("--format: must be table or json, got 'csv'"), std::string::npos) << csv.err;
  EXPECT_EQ(run_sphcut("jobs get jobs/2 --data-dir " + store).exit_code, 3);
  // A switch takes 0/1 (true/false, on/off, yes/no), nothing CLI11's stoll made of "0x1" or "2".
  for (const char* bad : {"--detach=0x1", "--detach=2", "--detach=1.5"}) {
    const auto r = run_sphcut("jobs submit --data-dir " + store + " --runner synthetic " + kCut +
                              " --feed-um 100 " + bad);
    EXPECT_EQ(r.exit_code, 2) << bad << ": " << r.err;
    EXPECT_NE(r.err.find("error: invalid argument --detach: must be 0 or 1"), std::string::npos) << r.err;
  }
  const auto detached = run_sphcut("jobs submit --data-dir " + store + " --runner synthetic " + kCut +
                                   " --feed-um 100 --detach=yes --format json");
  ASSERT_EQ(detached.exit_code, 0) << detached.err;
  EXPECT_EQ(nlohmann::json::parse(detached.out).at("state").get<std::string>(), "JOB_STATE_QUEUED");
}

// The feed list is read before a server is asked (a duplicate had waited 10 s for an unreachable
// one, then said "cannot connect").
TEST(CliCharacterize, ADuplicateFeedIsRefusedBeforeAServerIsAsked) {
  const auto r = run_sphcut("characterize --server 127.0.0.1:1 " + kCut + " --feeds-um 50,50,200");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(r.err, "error: invalid argument --feeds-um: lists a value twice in '50,50,200'\n");
}

TEST(CliCharacterize, PlotDrawsTheFittedSet) {
  const std::filesystem::path root = fresh_data_dir("CliCharacterizePlot");
  const std::string png = (root / "fit.png").string();
  const auto r = run_sphcut("characterize --data-dir " + (root / "store").string() + " --runner synthetic " +
                            kCut + " --feeds-um 50,200,250 --realisations 1 --plot " + png);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("plot     " + png), std::string::npos) << r.out;
  EXPECT_GT(std::filesystem::file_size(png), 1000u);
  const auto detached =
      run_sphcut("characterize --data-dir " + (root / "store").string() + " --runner synthetic " + kCut +
                 " --feeds-um 50,200 --detach --plot " + png);
  EXPECT_EQ(detached.exit_code, 2);
  EXPECT_NE(detached.err.find("--plot: needs the fitted set: not with --detach"), std::string::npos)
      << detached.err;
}

}  // namespace
}  // namespace sphcut::testing
