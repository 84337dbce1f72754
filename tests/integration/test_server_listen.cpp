// sphcutd serves one port alone: a second server on a port in use, a port out of range or no
// address at all is refused at start-up (gRPC's default SO_REUSEPORT had let two servers share a
// port, each answering from its own store).
#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <sys/wait.h>

#include "server_process.hpp"

namespace sphcut::testing {
namespace {

struct Exit {
  int code = -1;
  std::string output;
};

// Runs sphcutd with `args` (killed after 10 s: a server that starts would otherwise wait forever).
Exit run_sphcutd(const std::string& args) {
  const std::string cmd = "timeout 10 " SPHCUT_BINARY_DIR "/bin/sphcutd " + args + " 2>&1";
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
  EXPECT_NE(empty.output.find("--listen must be HOST:PORT"), std::string::npos) << empty.output;

  // The first server still answers.
  grpc::ClientContext ctx;
  v1::ListJobsRequest req;
  v1::ListJobsResponse resp;
  EXPECT_TRUE(first.jobs().ListJobs(&ctx, req, &resp).ok());
}

TEST(ServerListen, OptionsReadAsTypedOrRefusedByName) {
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
