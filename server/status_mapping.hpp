#pragma once
// The one place where errors become grpc::Status (and back into job errors). Core errors keep
// their meaning: InvalidArgument -> INVALID_ARGUMENT (message starts with the field name),
// NotFound, FailedPrecondition, Cancelled, NumericalFailure -> INTERNAL; QueueFull (server)
// and BudgetExhausted (a run's max_steps; its message starts "max_steps: ") -> RESOURCE_EXHAUSTED.
// No exception crosses the RPC boundary.
#include <grpcpp/grpcpp.h>

#include <exception>
#include <stdexcept>
#include <utility>

#include "sphcut/v1/jobs.pb.h"

namespace sphcut::server {

/// The job queue is at --max-queued.
class QueueFull : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Status for the exception `e` (also logs unexpected ones).
grpc::Status to_status(std::exception_ptr e);

/// The same status as a job error (code number and message).
v1::JobError to_job_error(std::exception_ptr e);

/// Runs `body` (returning grpc::Status or void) and converts any exception into a status.
template <class Body>
grpc::Status guarded(Body&& body) {
  try {
    if constexpr (std::is_same_v<decltype(body()), void>) {
      body();
      return grpc::Status::OK;
    } else {
      return body();
    }
  } catch (...) {
    return to_status(std::current_exception());
  }
}

}  // namespace sphcut::server
