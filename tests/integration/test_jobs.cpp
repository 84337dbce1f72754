// JobService against a real sphcutd (synthetic runner: each run takes a fixed, short time).
#include <gtest/gtest.h>

#include "server_process.hpp"

namespace sphcut::testing {
namespace {

class JobsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::string name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    server_ = std::make_unique<ServerProcess>(fresh_data_dir(name),
        std::vector<std::string>{"--runner", "synthetic", "--synthetic-run-ms", "300", "--workers", "1",
                                 "--max-queued", "3"});
  }
  v1::Job create(double feed_um, const std::string& request_id = "", grpc::Status* status = nullptr) {
    grpc::ClientContext ctx;
    v1::CreateJobRequest req;
    *req.mutable_job()->mutable_orthogonal() = orthogonal_spec(feed_um);
    req.set_request_id(request_id);
    v1::Job job;
    grpc::Status s = server_->jobs().CreateJob(&ctx, req, &job);
    if (status) *status = s;
    else EXPECT_TRUE(s.ok()) << s.error_message();
    return job;
  }
  std::unique_ptr<ServerProcess> server_;
};

TEST_F(JobsTest, SubmitAndWatchToDoneGivesTheRunsForces) {
  const v1::Job job = create(100);
  EXPECT_EQ(job.name(), "jobs/1");
  EXPECT_EQ(job.state(), v1::JOB_STATE_QUEUED);
  grpc::ClientContext ctx;
  v1::WatchJobRequest req;
  req.set_name(job.name());
  auto stream = server_->jobs().WatchJob(&ctx, req);
  v1::Job seen;
  std::vector<v1::JobState> states;
  double last_progress = -1;
  bool progress_monotonic = true;
  while (stream->Read(&seen)) {
    states.push_back(seen.state());
    if (seen.progress() < last_progress) progress_monotonic = false;
    last_progress = seen.progress();
  }
  ASSERT_TRUE(stream->Finish().ok());
  EXPECT_EQ(seen.state(), v1::JOB_STATE_SUCCEEDED);
  EXPECT_TRUE(progress_monotonic);
  EXPECT_GT(states.size(), 2u);  // queued/running updates then done
  EXPECT_DOUBLE_EQ(seen.progress(), 1.0);
  // Synthetic line Fc = 15 + 1744 h: h = 0.1 mm -> 189.4 N/mm.
  EXPECT_NEAR(seen.orthogonal_result().fc_n_per_mm(), 189.4, 1e-9);
  EXPECT_GE(seen.end_time_unix_ms(), seen.start_time_unix_ms());
  EXPECT_EQ(seen.attempts(), 1);
}

TEST_F(JobsTest, ListPagesAndFiltersByState) {
  for (double f : {60.0, 70.0, 80.0}) create(f);
  const v1::Job last = wait_terminal(server_->jobs(), "jobs/3");
  ASSERT_EQ(last.state(), v1::JOB_STATE_SUCCEEDED);
  grpc::ClientContext c1;
  v1::ListJobsRequest req;
  req.set_page_size(2);
  v1::ListJobsResponse page1, page2;
  ASSERT_TRUE(server_->jobs().ListJobs(&c1, req, &page1).ok());
  ASSERT_EQ(page1.jobs_size(), 2);
  ASSERT_FALSE(page1.next_page_token().empty());
  req.set_page_token(page1.next_page_token());
  grpc::ClientContext c2;
  ASSERT_TRUE(server_->jobs().ListJobs(&c2, req, &page2).ok());
  ASSERT_EQ(page2.jobs_size(), 1);
  EXPECT_EQ(page2.jobs(0).name(), "jobs/3");
  EXPECT_TRUE(page2.next_page_token().empty());
  grpc::ClientContext c3;
  v1::ListJobsRequest failed;
  failed.set_state(v1::JOB_STATE_FAILED);
  v1::ListJobsResponse none;
  ASSERT_TRUE(server_->jobs().ListJobs(&c3, failed, &none).ok());
  EXPECT_EQ(none.jobs_size(), 0);
}

TEST_F(JobsTest, CancelQueuedAndRunning) {
  const v1::Job running = create(100);
  const v1::Job queued = create(110);
  // Wait until the first is running.
  for (int i = 0; i < 200; ++i) {
    grpc::ClientContext ctx;
    v1::GetJobRequest g;
    g.set_name(running.name());
    v1::Job j;
    server_->jobs().GetJob(&ctx, g, &j);
    if (j.state() == v1::JOB_STATE_RUNNING) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  for (const auto& job : {queued, running}) {
    grpc::ClientContext ctx;
    v1::CancelJobRequest c;
    c.set_name(job.name());
    v1::Job out;
    ASSERT_TRUE(server_->jobs().CancelJob(&ctx, c, &out).ok());
  }
  EXPECT_EQ(wait_terminal(server_->jobs(), queued.name()).state(), v1::JOB_STATE_CANCELLED);
  const v1::Job r = wait_terminal(server_->jobs(), running.name());
  EXPECT_EQ(r.state(), v1::JOB_STATE_CANCELLED);
  EXPECT_EQ(r.error().code(), static_cast<int>(grpc::StatusCode::CANCELLED));
  EXPECT_FALSE(r.has_orthogonal_result());
}

TEST_F(JobsTest, SameRequestIdReturnsTheSameJobAndRunsOnce) {
  const v1::Job a = create(100, "req-42");
  const v1::Job b = create(100, "req-42");
  EXPECT_EQ(a.name(), b.name());
  const v1::Job other = create(100, "req-43");
  EXPECT_NE(other.name(), a.name());
  wait_terminal(server_->jobs(), other.name());
  grpc::ClientContext ctx;
  v1::ListJobsResponse all;
  ASSERT_TRUE(server_->jobs().ListJobs(&ctx, v1::ListJobsRequest{}, &all).ok());
  EXPECT_EQ(all.jobs_size(), 2);
}

TEST_F(JobsTest, FullQueueAnswersResourceExhausted) {
  // 1 running + 3 queued fill a --max-queued 3 server; the 5th is refused.
  std::vector<grpc::Status> statuses(6);
  for (int i = 0; i < 6; ++i) create(100 + i, "", &statuses[i]);
  int exhausted = 0;
  for (const auto& s : statuses) {
    if (s.error_code() == grpc::StatusCode::RESOURCE_EXHAUSTED) ++exhausted;
    else EXPECT_TRUE(s.ok()) << s.error_message();
  }
  EXPECT_GE(exhausted, 2);
  EXPECT_TRUE(statuses[0].ok());
  EXPECT_EQ(statuses[5].error_code(), grpc::StatusCode::RESOURCE_EXHAUSTED);
}

TEST_F(JobsTest, InvalidArgumentNamesTheField) {
  grpc::Status s;
  create(-5, "", &s);
  EXPECT_EQ(s.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_EQ(s.error_message().rfind("feed_um", 0), 0u) << s.error_message();
  grpc::ClientContext ctx;
  v1::GetJobRequest g;
  g.set_name("jobs/abc");
  v1::Job j;
  s = server_->jobs().GetJob(&ctx, g, &j);
  EXPECT_EQ(s.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_EQ(s.error_message().rfind("name", 0), 0u) << s.error_message();
  grpc::ClientContext ctx2;
  g.set_name("jobs/999");
  EXPECT_EQ(server_->jobs().GetJob(&ctx2, g, &j).error_code(), grpc::StatusCode::NOT_FOUND);
  // A name is an identity: only the canonical spelling of job 1 names it.
  create(100);
  for (const char* other : {"jobs/01", "jobs/+1", "jobs/ 1", "jobs/1 ", "jobs/0x1", "jobs/1e0", "jobs/0"}) {
    grpc::ClientContext c;
    g.set_name(other);
    const grpc::Status got = server_->jobs().GetJob(&c, g, &j);
    EXPECT_EQ(got.error_code(), grpc::StatusCode::INVALID_ARGUMENT) << other;
    EXPECT_EQ(got.error_message().rfind("name", 0), 0u) << got.error_message();
  }
  grpc::ClientContext ctx3;
  g.set_name("jobs/1");
  EXPECT_TRUE(server_->jobs().GetJob(&ctx3, g, &j).ok());
}

TEST_F(JobsTest, AnUnknownMaterialOrAForeignPageTokenIsRefusedAtTheCall) {
  // The job used to be queued and fail when it ran.
  grpc::ClientContext ctx;
  v1::CreateJobRequest req;
  *req.mutable_job()->mutable_orthogonal() = orthogonal_spec(100);
  req.mutable_job()->mutable_orthogonal()->set_material_name("AA7075-T7");
  v1::Job job;
  const grpc::Status s = server_->jobs().CreateJob(&ctx, req, &job);
  EXPECT_EQ(s.error_code(), grpc::StatusCode::NOT_FOUND) << s.error_message();
  EXPECT_NE(s.error_message().find("AA7075-T6"), std::string::npos) << s.error_message();  // lists the library
  grpc::ClientContext list_ctx;
  v1::ListJobsRequest list;
  v1::ListJobsResponse page;
  ASSERT_TRUE(server_->jobs().ListJobs(&list_ctx, list, &page).ok());
  EXPECT_EQ(page.jobs_size(), 0);
  for (const char* token : {"+1", " 1", "01", "-1", "1x", "0x1"}) {
    grpc::ClientContext c;
    list.set_page_token(token);
    const grpc::Status got = server_->jobs().ListJobs(&c, list, &page);
    EXPECT_EQ(got.error_code(), grpc::StatusCode::INVALID_ARGUMENT) << token;
    EXPECT_EQ(got.error_message().rfind("page_token", 0), 0u) << got.error_message();
  }
}

}  // namespace
}  // namespace sphcut::testing
