// One job-running service per data directory: a second one would re-queue the first one's
// running jobs as interrupted and run them twice.
#include <gtest/gtest.h>

#include "core/common/error.hpp"
#include "server/service_host.hpp"
#include "server_process.hpp"

namespace sphcut::testing {
namespace {

server::ServerOptions in_process(const std::string& dir, bool run_jobs) {
  server::ServerOptions o;
  o.listen = "";
  o.data_dir = dir;
  o.runner = "synthetic";
  o.run_jobs = run_jobs;
  return o;
}

TEST(DataDirLock, SecondJobRunnerOnADirInUseIsRefusedWithTheHoldersPid) {
  const std::string dir = fresh_data_dir("dirlock");
  ServerProcess server(dir, {"--runner", "synthetic"});
  try {
    server::ServiceHost second(in_process(dir, true));
    FAIL() << "a second job-running service opened a data dir in use";
  } catch (const FailedPrecondition& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("data_dir"), std::string::npos) << msg;
    EXPECT_NE(msg.find("in use"), std::string::npos) << msg;
    EXPECT_NE(msg.find("--server"), std::string::npos) << msg;
    EXPECT_EQ(msg.find("pid unknown"), std::string::npos) << msg;
  }
  // A read-only host (no job running) may share the directory, e.g. `sphcut jobs list`.
  EXPECT_NO_THROW(server::ServiceHost reader(in_process(dir, false)));
}

TEST(DataDirLock, KilledHolderLeavesNoStaleLock) {
  const std::string dir = fresh_data_dir("dirlock-kill");
  {
    ServerProcess server(dir, {"--runner", "synthetic"});
    server.kill9();
  }
  EXPECT_NO_THROW(server::ServiceHost next(in_process(dir, true)));
}

}  // namespace
}  // namespace sphcut::testing
