// One real (very coarse) SPH orthogonal run through sphcutd: the job runs the core solver,
// reports progress, and writes its HDF5 result (+ XDMF sidecar) under the data dir.
#include <gtest/gtest.h>

#include <filesystem>

#include "server_process.hpp"

namespace sphcut::testing {
namespace {

TEST(SphJob, CoarseOrthogonalRunGivesSeedOrderForcesAndAResultFile) {
  const std::string dir = fresh_data_dir("sph");
  ServerProcess server(dir, {"--runner", "sph", "--threads-per-job", "2"});
  v1::OrthogonalSpec spec = orthogonal_spec(100);
  spec.mutable_solver()->set_particles_per_feed(3);  // ~500 particles: seconds, not minutes
  spec.mutable_solver()->set_velocity_scale(20);
  spec.mutable_solver()->set_cut_length_mm(0.4);
  grpc::ClientContext ctx;
  v1::CreateJobRequest req;
  *req.mutable_job()->mutable_orthogonal() = spec;
  v1::Job job;
  ASSERT_TRUE(server.jobs().CreateJob(&ctx, req, &job).ok());
  const v1::Job done = wait_terminal(server.jobs(), job.name(), std::chrono::seconds(240));
  ASSERT_EQ(done.state(), v1::JOB_STATE_SUCCEEDED) << done.error().message();
  const v1::OrthogonalResult& r = done.orthogonal_result();
  // Seed line for AA7075-T6 at h = 0.1 mm: Fc ~ 15 + 1744 h = 189 N/mm, Ft ~ 29 + 1398 h = 169.
  // A 3-particles-per-feed run is crude: accept a factor of two.
  EXPECT_GT(r.fc_n_per_mm(), 189.0 / 2);
  EXPECT_LT(r.fc_n_per_mm(), 189.0 * 2);
  EXPECT_GT(r.ft_n_per_mm(), 0.0);
  EXPECT_GT(r.particles(), 100);
  EXPECT_GT(r.steps(), 100);
  ASSERT_FALSE(r.result_file().empty());
  EXPECT_TRUE(std::filesystem::exists(r.result_file())) << r.result_file();
  EXPECT_EQ(r.result_file().rfind(dir, 0), 0u);  // under the data dir
}

}  // namespace
}  // namespace sphcut::testing
