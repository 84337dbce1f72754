// Each core error keeps its meaning across the RPC boundary (status_mapping.hpp), and a job's
// error carries the same code and message as the status.
#include <gtest/gtest.h>

#include "core/common/error.hpp"
#include "server/status_mapping.hpp"

namespace sphcut::server {
namespace {

template <class E>
grpc::Status status_of(const E& e) {
  return to_status(std::make_exception_ptr(e));
}

TEST(StatusMapping, CoreErrorsKeepTheirMeaning) {
  EXPECT_EQ(status_of(InvalidArgument("feed_um", "must be in [1, 5000], got 0")).error_code(),
            grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_EQ(status_of(InvalidArgument("feed_um", "x")).error_message(), "feed_um: x");
  EXPECT_EQ(status_of(NotFound("material X")).error_code(), grpc::StatusCode::NOT_FOUND);
  EXPECT_EQ(status_of(FailedPrecondition("no set")).error_code(), grpc::StatusCode::FAILED_PRECONDITION);
  EXPECT_EQ(status_of(Cancelled("by owner")).error_code(), grpc::StatusCode::CANCELLED);
  EXPECT_EQ(status_of(QueueFull("64 queued")).error_code(), grpc::StatusCode::RESOURCE_EXHAUSTED);
  const grpc::Status budget = status_of(BudgetExhausted("max_steps: the run used its budget of 10 steps"));
  EXPECT_EQ(budget.error_code(), grpc::StatusCode::RESOURCE_EXHAUSTED);
  EXPECT_EQ(budget.error_message().rfind("max_steps: ", 0), 0u);  // what the CLI tells from a full queue
  const grpc::Status numerical = status_of(NumericalFailure("non-finite velocity"));
  EXPECT_EQ(numerical.error_code(), grpc::StatusCode::INTERNAL);
  EXPECT_EQ(numerical.error_message(), "numerical failure: non-finite velocity");
  EXPECT_EQ(status_of(std::runtime_error("odd")).error_code(), grpc::StatusCode::INTERNAL);
  const v1::JobError job = to_job_error(std::make_exception_ptr(BudgetExhausted("max_steps: spent")));
  EXPECT_EQ(job.code(), int(grpc::StatusCode::RESOURCE_EXHAUSTED));
  EXPECT_EQ(job.message(), "max_steps: spent");
}

}  // namespace
}  // namespace sphcut::server
