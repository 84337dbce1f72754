// kill -9 of sphcutd with jobs queued and running, then a restart: none is lost.
#include <gtest/gtest.h>

#include "server_process.hpp"

namespace sphcut::testing {
namespace {

TEST(Restart, KillNineThenRestartFinishesEveryAcknowledgedJob) {
  const std::string dir = fresh_data_dir("restart");
  const std::vector<std::string> args = {"--runner", "synthetic", "--synthetic-run-ms", "400", "--workers", "2"};
  std::vector<std::string> names;
  {
    ServerProcess server(dir, args);
    for (int i = 0; i < 6; ++i) {
      grpc::ClientContext ctx;
      v1::CreateJobRequest req;
      *req.mutable_job()->mutable_orthogonal() = orthogonal_spec(50 + 10 * i);
      v1::Job job;
      ASSERT_TRUE(server.jobs().CreateJob(&ctx, req, &job).ok());
      names.push_back(job.name());
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(150));  // 2 running, 4 queued
    server.kill9();
  }
  ServerProcess server(dir, args);
  for (const auto& name : names) {
    const v1::Job job = wait_terminal(server.jobs(), name);
    EXPECT_EQ(job.state(), v1::JOB_STATE_SUCCEEDED) << name << " " << job.error().message();
    EXPECT_GT(job.orthogonal_result().fc_n_per_mm(), 0) << name;
  }
  // The two interrupted runs show a second attempt.
  int rerun = 0;
  for (const auto& name : names) rerun += wait_terminal(server.jobs(), name).attempts() > 1;
  EXPECT_EQ(rerun, 2);
}

TEST(Restart, SigtermRequeuesRunningJobsWithoutCountingAnAttempt) {
  const std::string dir = fresh_data_dir("sigterm");
  const std::vector<std::string> args = {"--runner", "synthetic", "--synthetic-run-ms", "2000"};
  std::string name;
  {
    ServerProcess server(dir, args);
    grpc::ClientContext ctx;
    v1::CreateJobRequest req;
    *req.mutable_job()->mutable_orthogonal() = orthogonal_spec(80);
    v1::Job job;
    ASSERT_TRUE(server.jobs().CreateJob(&ctx, req, &job).ok());
    name = job.name();
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    const int status = server.terminate();
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  }
  ServerProcess server(dir, args);
  const v1::Job job = wait_terminal(server.jobs(), name);
  EXPECT_EQ(job.state(), v1::JOB_STATE_SUCCEEDED);
  EXPECT_EQ(job.attempts(), 1);
}

}  // namespace
}  // namespace sphcut::testing
