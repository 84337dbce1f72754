// sphcutd serves one port alone: a second server on a port in use, a port out of range or no
// address at all is refused at start-up (gRPC's default SO_REUSEPORT had let two servers share a
// port, each answering from its own store).
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "server_process.hpp"
#include "tests/unit/cli/cli_runner.hpp"

namespace sphcut::testing {
namespace {

struct Exit {
  int code = -1;
  std::string output;
};

// Runs sphcutd with `args` (killed after `seconds`: a server that starts would otherwise wait forever).
Exit run_sphcutd(const std::string& args, int seconds = 10) {
  const std::string cmd =
      "timeout " + std::to_string(seconds) + " " SPHCUT_BINARY_DIR "/bin/sphcutd " + args + " 2>&1";
  Exit e;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return e;
  char buf[512];
  while (fgets(buf, sizeof buf, p)) e.output += buf;
  const int status = pclose(p);
  e.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return e;
}

TEST(ServerListen, APortInUseOrOutOfRangeIsRefusedAtStartUp) {
  ServerProcess first(fresh_data_dir("listen-first"), {"--runner", "synthetic"});
  const Exit second = run_sphcutd("--listen " + first.address() + " --data-dir " + fresh_data_dir("listen-second") +
                                  " --runner synthetic");
  EXPECT_EQ(second.code, 1) << second.output;  // 124: it started and shared the port
  EXPECT_NE(second.output.find("cannot listen on " + first.address()), std::string::npos) << second.output;

  const Exit wrapped = run_sphcutd("--listen 127.0.0.1:99999 --data-dir " + fresh_data_dir("listen-range"));
  EXPECT_EQ(wrapped.code, 2) << wrapped.output;
  EXPECT_NE(wrapped.output.find("invalid argument --listen: must be HOST:PORT with PORT in [0, 65535]"),
            std::string::npos)
      << wrapped.output;
  const Exit empty = run_sphcutd("--listen '' --data-dir " + fresh_data_dir("listen-empty"));
  EXPECT_EQ(empty.code, 2) << empty.output;
  EXPECT_NE(empty.output.find("sphcutd: invalid argument --listen: empty value"), std::string::npos)
      << empty.output;

  // The first server still answers.
  grpc::ClientContext ctx;
  v1::ListJobsRequest req;
  v1::ListJobsResponse resp;
  EXPECT_TRUE(first.jobs().ListJobs(&ctx, req, &resp).ok());
}

// A host gRPC cannot parse is refused by name before gRPC starts (it had logged its own
// "unparseable host:port" line, then "cannot listen on ... (address in use ...)"); the address
// message is kept for a port really in use (above).
TEST(ServerListen, AHostThatIsNoAddressIsRefusedByNameBeforeGrpcStarts) {
  const std::vector<std::pair<std::string, std::string>> refused = {
      {":0", "no HOST before the port"},
      {"999.1.1.1:0", "'999.1.1.1' is not an IPv4 address"},
      {"1.2.3:0", "'1.2.3' is not an IPv4 address"},
      {"::1:0", "'::1' is an IPv6 address: put it in brackets"},
      {"a:b:c:0",
       "'a:b:c' is not a host name, an IPv4 address or an IPv6 address"},  // had been "an IPv6 address"
      {"[::1:0", "'[::1' is not an IPv6 address in brackets"},
      {"bad_host:0", "'bad_host' is not a host name"}};
  for (const auto& [listen, why] : refused) {
    const Exit e = run_sphcutd("--listen '" + listen + "' --data-dir " + fresh_data_dir("listen-host"));
    EXPECT_EQ(e.code, 2) << listen << ": " << e.output;
    EXPECT_NE(e.output.find("sphcutd: invalid argument --listen: must be HOST:PORT: " + why),
              std::string::npos)
        << e.output;
    EXPECT_NE(e.output.find("got '" + listen + "'"), std::string::npos) << e.output;
    EXPECT_EQ(e.output.find("cannot listen"), std::string::npos) << e.output;
    EXPECT_EQ(e.output.find("chttp2"), std::string::npos) << e.output;
  }
  // Names, IPv4 and bracketed IPv6 addresses still serve (timeout's 124: it started).
  for (const char* listen : {"localhost:0", "[::1]:0"}) {
    const Exit e =
        run_sphcutd(std::string("--listen ") + listen + " --data-dir " + fresh_data_dir("listen-ok"), 4);
    EXPECT_NE(e.output.find("sphcutd listening on port"), std::string::npos) << listen << ": " << e.output;
  }
}

// A store directory that cannot be made is bad input named as the flag (it had been a C++
// filesystem exception's text, exit 1), for sphcutd and for the CLI's in-process service.
TEST(ServerListen, ADataDirThatCannotBeMadeIsRefusedByName) {
  const std::string file = fresh_data_dir("data-dir-file") + "/a-file";
  std::fclose(std::fopen(file.c_str(), "w"));
  const std::string below = file + "/store";
  const Exit e = run_sphcutd("--listen 127.0.0.1:0 --data-dir " + below);
  EXPECT_EQ(e.code, 2) << e.output;
  EXPECT_NE(e.output.find("sphcutd: invalid argument --data-dir: cannot create directory '" + below + "': "),
            std::string::npos)
      << e.output;
  const auto cli = cli_test::run_sphcut("jobs submit --data-dir " + below +
                                        " --runner synthetic --material AA7075-T6 --feed-um 100");
  EXPECT_EQ(cli.exit_code, 2) << cli.err;
  EXPECT_NE(cli.err.find("error: invalid argument --data-dir: cannot create directory '" + below + "': "),
            std::string::npos)
      << cli.err;
  // The store of a prediction from the cache, named as the user gave it (here the environment).
  const char* inherited = std::getenv("SPHCUT_DATA_DIR");
  const std::optional<std::string> saved = inherited ? std::optional<std::string>(inherited) : std::nullopt;
  ::setenv("SPHCUT_DATA_DIR", below.c_str(), 1);
  const auto cached = cli_test::run_sphcut(
      "milling predict --material AA7075-T6 --cutter ball --diameter-mm 8 --flutes 2 --helix-deg 30 "
      "--feed-per-tooth-mm 0.15 --axial-depth-mm 2");
  if (saved)  // the test process's own value, back as it was
    ::setenv("SPHCUT_DATA_DIR", saved->c_str(), 1);
  else
    ::unsetenv("SPHCUT_DATA_DIR");
  EXPECT_EQ(cached.exit_code, 2) << cached.err;
  EXPECT_NE(
      cached.err.find("error: invalid argument SPHCUT_DATA_DIR: cannot create directory '" + below + "': "),
      std::string::npos)
      << cached.err;
}

// Counts are refused with their flag, their range and the value as typed: an empty value had
// taken the next argument, 99999999999 had been CLI11's bare "Could not convert" (or "1e+11"),
// and a queue of 0 had refused every job unsaid.
TEST(ServerListen, CountsAreRefusedWithTheirRangeAsTyped) {
  const std::vector<std::pair<std::string, std::string>> refused = {
      {"--workers= --listen 127.0.0.1:0", "sphcutd: invalid argument --workers: empty value"},
      {"--listen 127.0.0.1:0 --workers ''", "sphcutd: invalid argument --workers: empty value"},
      {"--workers 2 ''", "sphcutd: invalid argument word 3 of the command line is empty"},
      {"--listen 127.0.0.1:0 --workers 99999999999",
       "sphcutd: invalid argument --workers: must be in [1, 256], got 99999999999"},
      {"--listen 127.0.0.1:0 --threads-per-job 99999999999",
       "sphcutd: invalid argument --threads-per-job: must be in [1, 1024], got 99999999999"},
      {"--listen 127.0.0.1:0 --runner synthetic --synthetic-run-ms 99999999999",
       "sphcutd: invalid argument --synthetic-run-ms: must be in [0, 3600000], got 99999999999"},
      {"--listen 127.0.0.1:0 --max-queued 99999999999",
       "sphcutd: invalid argument --max-queued: must be in [1, 1000000] (0 would refuse every new job), got "
       "99999999999"},
      {"--listen 127.0.0.1:0 --max-queued 0",
       "sphcutd: invalid argument --max-queued: must be in [1, 1000000]"},
      {"--listen 127.0.0.1:0 --workers 99999999999999999999",
       "sphcutd: invalid argument --workers: must be in [1, 256], got 99999999999999999999"}};
  for (const auto& [args, message] : refused) {
    const Exit e = run_sphcutd(args + " --data-dir " + fresh_data_dir("options-count"));
    EXPECT_EQ(e.code, 2) << args << ": " << e.output;
    EXPECT_NE(e.output.find(message), std::string::npos) << args << ": " << e.output;
  }
  const Exit help = run_sphcutd("--help");
  for (const char* range : {"in [1, 256]", "in [1, 1024]", "in [1, 1000000]", "in [0, 3600000]"})
    EXPECT_NE(help.output.find(range), std::string::npos) << range << "\n" << help.output;
}

TEST(ServerListen, OptionsReadAsTypedOrRefusedByName) {
  // A synthetic run's time without the synthetic runner had been ignored.
  for (const char* runner : {"", "--runner sph "}) {
    const Exit e = run_sphcutd(std::string("--listen 127.0.0.1:0 ") + runner +
                               "--synthetic-run-ms 5 --data-dir " + fresh_data_dir("options-synthetic"));
    EXPECT_EQ(e.code, 2) << runner << e.output;
    EXPECT_NE(
        e.output.find("sphcutd: invalid argument --synthetic-run-ms: applies to --runner synthetic only, "
                      "got --runner sph\n"),
        std::string::npos)
        << e.output;
  }
  // Hexadecimal (and, through CLI11's base-0 integers, octal "010") was taken for a count.
  const Exit hex =
      run_sphcutd("--listen 127.0.0.1:0 --workers 0x2 --data-dir " + fresh_data_dir("options-hex"));
  EXPECT_EQ(hex.code, 2) << hex.output;
  EXPECT_NE(hex.output.find("--workers: must be a decimal integer, got '0x2'"), std::string::npos)
      << hex.output;
  const std::string file = fresh_data_dir("options-file") + "/not-a-directory";
  std::fclose(std::fopen(file.c_str(), "w"));
  const Exit not_dir = run_sphcutd("--listen 127.0.0.1:0 --data-dir " + file);
  EXPECT_EQ(not_dir.code, 2) << not_dir.output;
  EXPECT_NE(not_dir.output.find("invalid argument --data-dir: '" + file + "' exists and is not a directory"),
            std::string::npos)
      << not_dir.output;
  // The service's own range checks name the flag as typed, with the exit code of bad input.
  const Exit zero =
      run_sphcutd("--listen 127.0.0.1:0 --threads-per-job 0 --data-dir " + fresh_data_dir("options-0"));
  EXPECT_EQ(zero.code, 2) << zero.output;
  EXPECT_NE(zero.output.find("invalid argument --threads-per-job: must be in [1, 1024], got 0"),
            std::string::npos)
      << zero.output;
}

}  // namespace
}  // namespace sphcut::testing
